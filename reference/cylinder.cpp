// Reference solution of exercises 12 and 13: the cylinder with lids, written
// to stay exact at every scale (sheet 10 has the plain version).
#include <algorithm>
#include <cmath>

#include "core/cylinder.h"

namespace rt {

// Exercise 12. Split every vector into its part along the axis and the part
// across it: with d = v - c, the point v + t*w has the height
// (d·a) + t (w·a) and the offset from the axis d⊥ + t w⊥. The ray can enter
//  - through the side, where |d⊥ + t w⊥| = r: A t² + 2 B t + C = 0 with
//    A = w⊥·w⊥, B = d⊥·w⊥, C = d⊥·d⊥ - r², at the smaller root and only
//    if that point's height lies between h0 and h1;
//  - through the bottom lid (height h0) if it moves up (w·a > 0), or through
//    the top lid (height h1) if it moves down, where that point lies within
//    r of the axis.
// The cylinder is convex, so a line enters it at most once: the entry found
// is the answer. Every test asks for an entry from outside, so a ray that
// starts inside or on the surface and leaves finds none.
double Cylinder::intersect(const Vec3& v, const Vec3& w) const {
    const Vec3 d = v - c;
    const double dh = dot(d, a), wh = dot(w, a);
    const Vec3 d_across = d - dh * a, w_across = w - wh * a;
    double best = inf;

    // The side: it is entered only from outside the infinite cylinder
    // (C > 0) by a ray moving towards the axis (B < 0).
    const double A = dot(w_across, w_across);
    const double B = dot(d_across, w_across);
    const double C = dot(d_across, d_across) - r * r;
    if (A > 0.0 && B < 0.0 && C > 0.0) {
        // B² - A C as A (r² - distance² of the axis from the line): no
        // cancellation when the ray starts far from a thin cylinder.
        const Vec3 nearest = d_across - (B / A) * w_across;
        const double discriminant = A * (r * r - dot(nearest, nearest));
        if (discriminant > 0.0) {
            const double t = C / (-B + std::sqrt(discriminant));  // the smaller root, without cancellation
            const double h = dh + t * wh;
            if (t > 0.0 && h0 <= h && h <= h1) best = t;
        }
    }

    // The lids: the ray enters the bottom one moving up, the top one moving down.
    if (wh != 0.0) {
        const double lid = wh > 0.0 ? h0 : h1;
        const double t = (lid - dh) / wh;
        if (t > 0.0 && t < best) {
            const Vec3 q = d_across + t * w_across;
            if (dot(q, q) <= r * r) best = t;
        }
    }
    return std::isnan(best) ? inf : best;
}

// Exercise 13. p lies on the part of the surface it is nearest to: the side
// (distance from the axis r) or one of the lids (height h0 or h1). Measured
// directly, so that near the rim a rounded hit point picks the right part.
Vec3 Cylinder::get_normal(const Vec3& p) const {
    const Vec3 d = p - c;
    const double h = dot(d, a);
    const Vec3 across = d - h * a;
    const double from_axis = norm(across);
    const double to_side = std::fabs(from_axis - r);
    const double to_bottom = std::fabs(h - h0), to_top = std::fabs(h1 - h);
    if (to_bottom <= to_side && to_bottom <= to_top) return -a;
    if (to_top <= to_side) return a;
    if (!(from_axis > 0.0)) return a;  // on the axis itself: not a point of the side
    return across / from_axis;
}

}  // namespace rt
