// Points on surfaces, and where secondary rays start, for code that must be
// right at every scale (the reference shader, the stress tests).
//
// A hit point p = v + t*w is rounded: it lies a little in front of or behind
// the surface, by up to a few units in the last place (ulps) of the largest
// coordinate involved. A shadow or mirror ray from p may then meet the very
// surface it starts on ("shadow acne"). The fix of pbrt-v4 and Ray Tracing
// Gems (ch. 6, Wächter and Binder) is used here: put p back onto the surface,
// then start the new ray a small, proven distance away from it, along the
// normal. The distance scales with the coordinates, so it works for a scene
// measured in micrometres and for one 1e6 away from the origin alike.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <variant>

#include "core/scene_object.h"
#include "core/vec3.h"

namespace rt {

// The size of the numbers that describe the object: the rounding error of a
// point on it is a few ulps of this (or of the point's own coordinates).
inline double coordinate_scale(const Sphere& s) {
    return std::max({std::fabs(s.m.x), std::fabs(s.m.y), std::fabs(s.m.z)}) + s.r;
}
inline double coordinate_scale(const Plane& p) { return std::fabs(p.d) / norm(p.n); }
inline double coordinate_scale(const Box& b) {
    return std::max({std::fabs(b.lower.x), std::fabs(b.lower.y), std::fabs(b.lower.z), std::fabs(b.upper.x),
                     std::fabs(b.upper.y), std::fabs(b.upper.z)});
}
inline double coordinate_scale(const Cylinder& c) {
    return std::max({std::fabs(c.c.x), std::fabs(c.c.y), std::fabs(c.c.z)}) + c.r +
           std::max(std::fabs(c.h0), std::fabs(c.h1));
}
inline double coordinate_scale(const Cone& c) {
    return std::max({std::fabs(c.apex.x), std::fabs(c.apex.y), std::fabs(c.apex.z)}) + c.height + c.base_radius();
}
inline double coordinate_scale(const SceneObject& object);
// A mapped shape: its own scale stretched by A, plus the shift, times how much
// A⁻¹ can magnify a rounding error on the way into the shape's coordinates
// and back (the condition number of A in the row-sum norm).
inline double row_sum_norm(const Mat3& A) {
    double largest = 0.0;
    for (const Vec3& row : A.row) largest = std::max(largest, std::fabs(row.x) + std::fabs(row.y) + std::fabs(row.z));
    return largest;
}
inline double coordinate_scale(const Transformed& t) {
    const double stretch = row_sum_norm(t.A);
    const double condition = std::max(1.0, stretch * row_sum_norm(t.A_inv));
    return (std::max({std::fabs(t.b.x), std::fabs(t.b.y), std::fabs(t.b.z)}) + stretch * coordinate_scale(*t.shape)) * condition;
}
inline double coordinate_scale(const SceneObject& object) {
    return std::visit([](const auto& s) { return coordinate_scale(s); }, object.shape());
}

// The largest absolute coordinate of p.
inline double max_abs(const Vec3& p) { return std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}); }

// How far a rounded point on `object` near p may lie from the true surface:
// 32 units of roundoff (2^-53 each) of the largest number involved. Large
// enough for every formula of reference/ (the stress tests prove it), and
// still 1e-14 of the scene's size: no shadow or reflection visibly moves.
inline double surface_error_bound(const SceneObject& object, const Vec3& p) {
    constexpr double unit_roundoff = std::numeric_limits<double>::epsilon() / 2.0;
    return 32.0 * unit_roundoff * std::max(max_abs(p), coordinate_scale(object));
}

// The outward unit normal at the hit point p as seen by the ray that arrived
// there, c pointing back along that ray. A ray enters a surface only where
// the normal faces it (n·c > 0). Near a box's edge the rounded p may lie
// nearer to the face next to the one the ray entered; then the nearest face
// that faces the ray is the right one. (A mirror ray reflected at the wrong
// face would run straight back into the box.)
// The same holds at the rim of a cylinder or cone, where the side meets a lid.
inline Vec3 side_normal(const Cylinder& s, const Vec3& p) {
    const Vec3 d = p - s.c;
    const Vec3 across = d - dot(d, s.a) * s.a;
    const double length = norm(across);
    return length > 0.0 && std::isfinite(length) ? across / length : Vec3{0.0, 0.0, 0.0};
}
inline Vec3 side_normal(const Cone& s, const Vec3& p) {
    // Outward across the side: cos(angle) times the direction away from the
    // axis, minus sin(angle) times the axis.
    const Vec3 d = p - s.apex;
    const Vec3 across = d - dot(d, s.a) * s.a;
    const double length = norm(across);
    if (!(length > 0.0) || !std::isfinite(length)) return -s.a;  // the tip
    return std::cos(s.angle) * (across / length) - std::sin(s.angle) * s.a;
}
// Of the candidate normals that face the ray (n·c > 0), the one whose
// surface is nearest to p; `fallback` if none faces it.
template <std::size_t N>
Vec3 nearest_facing(const Vec3 (&normals)[N], const double (&distances)[N], const Vec3& c, const Vec3& fallback) {
    Vec3 best = fallback;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < N; ++k)
        if (dot(normals[k], c) > 0.0 && distances[k] < nearest) nearest = distances[k], best = normals[k];
    return best;
}

inline Vec3 seen_normal(const SceneObject& object, const Vec3& p, const Vec3& c) {
    const Vec3 n = object.get_normal(p);
    if (dot(n, c) > 0.0) return n;
    if (const Transformed* t = std::get_if<Transformed>(&object.shape())) {
        // Decided in the shape's own coordinates, where the ray's direction is
        // A⁻¹ c; the normal comes back as (A⁻¹)ᵀ n' (which faces c exactly when n' faces A⁻¹ c).
        const Vec3 inner = seen_normal(*t->shape, t->A_inv * (p - t->b), t->A_inv * c);
        const Vec3 back = transpose(t->A_inv) * inner;
        const double length = norm(back);
        return length > 0.0 && std::isfinite(length) ? back / length : n;
    }
    if (const Cylinder* cyl = std::get_if<Cylinder>(&object.shape())) {
        const Vec3 d = p - cyl->c;
        const double h = dot(d, cyl->a);
        const Vec3 normals[3] = {side_normal(*cyl, p), -cyl->a, cyl->a};
        const double distances[3] = {std::fabs(norm(d - h * cyl->a) - cyl->r), std::fabs(h - cyl->h0),
                                     std::fabs(h - cyl->h1)};
        return nearest_facing(normals, distances, c, n);
    }
    if (const Cone* cone = std::get_if<Cone>(&object.shape())) {
        const Vec3 d = p - cone->apex;
        const double h = dot(d, cone->a);
        const double across = norm(d - h * cone->a);
        const Vec3 normals[2] = {side_normal(*cone, p), cone->a};
        const double distances[2] = {std::fabs(across * std::cos(cone->angle) - h * std::sin(cone->angle)),
                                     std::fabs(h - cone->height)};
        return nearest_facing(normals, distances, c, n);
    }
    const Box* box = std::get_if<Box>(&object.shape());
    if (box == nullptr) return n;
    Vec3 best = n;
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
        for (const double side : {-1.0, 1.0}) {
            const double distance = std::fabs(p[i] - (side > 0.0 ? box->upper[i] : box->lower[i]));
            if (side * c[i] > 0.0 && distance < nearest) {
                nearest = distance;
                best = Vec3{0.0, 0.0, 0.0};
                best[i] = side;
            }
        }
    return best;
}

// std::nextafter(from, to), the neighbouring double of `from` in the
// direction of `to`, written out: the library call is not inlined, and a box
// hit needs four of them. (Positive doubles are ordered like their bit
// patterns, negative ones the other way round.)
inline double next_toward(double from, double to) {
    if (std::isnan(from) || std::isnan(to)) return from + to;
    if (from == to) return to;
    if (from == 0.0) return std::copysign(std::numeric_limits<double>::denorm_min(), to);
    std::uint64_t bits = std::bit_cast<std::uint64_t>(from);
    if ((from < to) == (from > 0.0)) ++bits;  // away from zero
    else --bits;                              // towards zero
    return std::bit_cast<double>(bits);
}

// The point of the surface nearest to p (p itself if that is not defined);
// n is the outward normal at p (seen_normal).
inline Vec3 surface_point(const Sphere& s, const Vec3& p, const Vec3&) {
    const Vec3 from_centre = p - s.m;
    const double distance = norm(from_centre);
    if (!(distance > 0.0) || !std::isfinite(distance)) return p;
    return s.m + (s.r / distance) * from_centre;
}
inline Vec3 surface_point(const Plane& plane, const Vec3& p, const Vec3&) {
    const double height = plane.d + dot(plane.n, p);  // n·p + d = 0 on the plane
    return p - (height / dot(plane.n, plane.n)) * plane.n;
}
inline Vec3 surface_point(const Box& b, const Vec3& p, const Vec3& n) {
    // Exactly onto the face with normal n, and into that face's rectangle,
    // one ulp away from its edges: there the face is the nearest one, so that
    // get_normal() of the result names the same face.
    Vec3 q = p;
    for (int i = 0; i < 3; ++i) {
        if (n[i] != 0.0) {
            q[i] = n[i] > 0.0 ? b.upper[i] : b.lower[i];
            continue;
        }
        const double low = next_toward(b.lower[i], b.upper[i]), high = next_toward(b.upper[i], b.lower[i]);
        q[i] = low <= high ? std::clamp(p[i], low, high) : 0.5 * b.lower[i] + 0.5 * b.upper[i];
    }
    return is_finite(q) ? q : p;
}
inline Vec3 surface_point(const Cylinder& s, const Vec3& p, const Vec3& n) {
    // Onto the lid whose normal n is (its height exactly), or radially onto the side.
    const Vec3 d = p - s.c;
    const double h = dot(d, s.a);
    const double along = dot(n, s.a);
    if (along > 0.999) return p + (s.h1 - h) * s.a;
    if (along < -0.999) return p + (s.h0 - h) * s.a;
    const Vec3 across = d - h * s.a;
    const double length = norm(across);
    if (!(length > 0.0) || !std::isfinite(length)) return p;
    const Vec3 q = s.c + h * s.a + (s.r / length) * across;
    return is_finite(q) ? q : p;
}
inline Vec3 surface_point(const Cone& s, const Vec3& p, const Vec3& n) {
    // Onto the base's plane, or onto the nearest point of the side line
    // through the tip in the plane of the axis and p.
    const Vec3 d = p - s.apex;
    const double h = dot(d, s.a);
    if (dot(n, s.a) > 0.999) return p + (s.height - h) * s.a;
    const Vec3 across = d - h * s.a;
    const double length = norm(across);
    if (!(length > 0.0) || !std::isfinite(length)) return p;
    const Vec3 line = std::cos(s.angle) * s.a + std::sin(s.angle) * (across / length);
    const Vec3 q = s.apex + dot(d, line) * line;
    return is_finite(q) ? q : p;
}
inline Vec3 surface_point(const SceneObject& object, const Vec3& p, const Vec3& n);
inline Vec3 surface_point(const Transformed& t, const Vec3& p, const Vec3& n) {
    // Into the shape's coordinates, onto its surface there, and back. The
    // shape's own normal says which part of its surface (a box's face must be
    // named by an exact axis vector, which Aᵀ n is only up to rounding); it
    // must agree with n, which maps to Aᵀ n there.
    const Vec3 q = t.A_inv * (p - t.b);
    const Vec3 inner_normal = t.shape->get_normal(q);
    if (!(dot(inner_normal, transpose(t.A) * n) > 0.0)) return p;
    const Vec3 back = t.A * surface_point(*t.shape, q, inner_normal) + t.b;
    return is_finite(back) ? back : p;
}
inline Vec3 surface_point(const SceneObject& object, const Vec3& p, const Vec3& n) {
    return std::visit([&](const auto& s) { return surface_point(s, p, n); }, object.shape());
}

// Where a ray leaving the surface point p (outward unit normal n) towards
// the outside starts: beyond every rounding error of p, so that it cannot
// meet the surface it leaves (the outside-only rule does the rest).
inline Vec3 spawn_origin(const SceneObject& object, const Vec3& p, const Vec3& n) {
    if (!is_finite(n)) return p;
    return p + (2.0 * surface_error_bound(object, p)) * n;
}

}  // namespace rt
