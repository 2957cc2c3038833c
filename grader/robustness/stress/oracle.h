// The stress suite's oracle: the exact answer for the rounded inputs,
// computed in Wide (see wide.h) with formulas chosen for accuracy, written
// independently of the kernels under test.
#pragma once

#include <cfloat>

#include "grader/robustness/stress/vec.h"
#include "grader/robustness/stress/wide.h"
#include "core/vec3.h"

namespace rt::stress::oracle {

using W3 = V3<Wide>;

inline W3 wide(const Vec3& a) { return as<Wide>(a); }

// What the oracle knows about one intersection.
struct Hit {
    bool hit = false;
    Wide t = 0;          // the entry parameter, if hit
    Wide incidence = 0;  // |cos| of the angle between the ray and the normal there
    Wide gap = 1;        // how far the ray is from the hit/miss boundary (relative, >= 0)
};

// Only hits at a t a double can hold count (beyond DBL_MAX a double says inf).
inline bool representable(Wide t) { return t > 0 && t <= Wide(DBL_MAX); }

inline Hit sphere(const Vec3& v_, const Vec3& w_, const Vec3& m_, double r_) {
    const W3 v = wide(v_), w = wide(w_), m = wide(m_);
    const Wide r = r_;
    const W3 f = v - m;
    const Wide a = dot(w, w), b = -dot(f, w), c = dot(f, f) - r * r;
    const W3 foot = f + (b / a) * w;               // centre -> nearest point of the line
    const Wide disc_far = a * (r * r - dot(foot, foot));
    const Wide disc = dot(f, f) >= 4 * r * r ? disc_far : b * b - a * c;
    Hit h;
    const Wide l = wsqrt(wabs(r * r - disc / a));   // distance of the line from the centre
    h.gap = wabs(r - l) / r;
    if (!(disc > 0) || !(b > 0)) return h;
    const Wide t = c / (b + wsqrt(disc));
    if (!representable(t)) return h;
    h.hit = true;
    h.t = t;
    h.incidence = wsqrt(disc / a) / r;
    return h;
}

inline Hit plane(const Vec3& v_, const Vec3& w_, const Vec3& n_, double d) {
    const W3 v = wide(v_), w = wide(w_), n = wide(n_);
    const Wide nw = dot(n, w);
    Hit h;
    h.gap = wabs(nw) / wsqrt(dot(n, n) * dot(w, w));
    if (!(nw < 0)) return h;
    const Wide s = -(Wide(d) + dot(n, v)) / nw;
    if (!representable(s)) return h;
    h.hit = true;
    h.t = s;
    h.incidence = h.gap;
    return h;
}

// The slab test in Wide, with the entry face and the hit point's distance
// from the nearest edge of that face (relative to the box size).
struct BoxHit : Hit {
    int axis = -1;  // the entry slab
    int side = 0;   // -1: the face at lower, +1: at upper
    Wide edge_margin = 0;
};

inline BoxHit box(const Vec3& v_, const Vec3& w_, const Vec3& lower_, const Vec3& upper_) {
    const W3 v = wide(v_), w = wide(w_), lo = wide(lower_), up = wide(upper_);
    Wide tmin = -Wide(INFINITY), tmax = Wide(INFINITY);
    int axis = -1, side = 0;
    BoxHit h;
    for (int i = 0; i < 3; ++i) {
        if (w[i] == 0) {
            if (!(lo[i] < v[i] && v[i] < up[i])) return h;
            continue;
        }
        const Wide tp = (lo[i] - v[i]) / w[i], tq = (up[i] - v[i]) / w[i];
        const Wide near = tp < tq ? tp : tq, far = tp < tq ? tq : tp;
        if (near > tmin) tmin = near, axis = i, side = (tp < tq) ? -1 : 1;
        if (far < tmax) tmax = far;
    }
    // Near an edge tmin and tmax nearly agree: that is the hit/miss boundary.
    if (tmin > -Wide(INFINITY) && tmax < Wide(INFINITY))
        h.gap = wabs(tmax - tmin) / (wabs(tmin) > wabs(tmax) ? wabs(tmin) : wabs(tmax));
    if (!(tmin <= tmax && 0 < tmin) || !representable(tmin)) return h;
    h.hit = true;
    h.t = tmin;
    h.axis = axis;
    h.side = side;
    h.incidence = wabs(w[axis]) / wsqrt(dot(w, w));
    const W3 p = v + tmin * w;
    Wide margin = Wide(INFINITY);
    for (int j = 0; j < 3; ++j) {
        if (j == axis) continue;
        const Wide m = (p[j] - lo[j] < up[j] - p[j]) ? p[j] - lo[j] : up[j] - p[j];
        if (m < margin) margin = m;
    }
    h.edge_margin = margin;
    return h;
}

}  // namespace rt::stress::oracle
