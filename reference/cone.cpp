// Reference solution of exercises 15 and 16: the cone with its base, written
// to stay exact at every scale (sheet 10 has the plain version).
#include <algorithm>
#include <cmath>

#include "core/cone.h"

namespace rt {

namespace {

// The outward unit normal of the side at a point d (measured from the apex)
// off the axis: cos(angle) away from the axis, -sin(angle) along it.
Vec3 side_normal(const Vec3& across, const Vec3& a, double cos_angle, double sin_angle) {
    const double length = norm(across);
    if (!(length > 0.0)) return -a;  // the tip
    return (cos_angle / length) * across - sin_angle * a;
}

}  // namespace

// Exercise 15. With e = v - apex, the point v + t*w has the height
// h(t) = (e·a) + t (w·a) and the offset from the axis e⊥ + t w⊥. It lies on
// the cone's side (or on its mirror image beyond the tip) where
// |e⊥ + t w⊥| cos(angle) = |h(t)| sin(angle), squared:
//     A t² + 2 B t + C = 0,  A = cos² w⊥·w⊥ - sin² (w·a)²,
//     B = cos² e⊥·w⊥ - sin² (e·a)(w·a),  C = cos² e⊥·e⊥ - sin² (e·a)².
// A root is an entry into the cone if its point has a height between 0 and
// `height` (so it is on this cone, not its mirror image, and below the base)
// and the ray meets the side against its outward normal. The base is entered
// by a ray moving against a (w·a < 0), within base_radius() of the axis.
// The cone is convex: the entry found is the answer.
double Cone::intersect(const Vec3& v, const Vec3& w) const {
    const double cos_angle = std::cos(angle), sin_angle = std::sin(angle);
    const double cc = cos_angle * cos_angle, ss = sin_angle * sin_angle;
    const Vec3 e = v - apex;
    const double eh = dot(e, a), wh = dot(w, a);
    const Vec3 e_across = e - eh * a, w_across = w - wh * a;
    double best = inf;

    auto try_side = [&](double t) {
        if (!(t > 0.0) || !(t < best)) return;
        const double h = eh + t * wh;
        if (!(0.0 <= h && h <= height)) return;
        const Vec3 n = side_normal(e_across + t * w_across, a, cos_angle, sin_angle);
        if (dot(w, n) < 0.0) best = t;
    };
    const double A = cc * dot(w_across, w_across) - ss * wh * wh;
    const double B = cc * dot(e_across, w_across) - ss * eh * wh;
    const double C = cc * dot(e_across, e_across) - ss * eh * eh;
    if (A == 0.0) {
        // w runs parallel to a line of the cone: one root, if any.
        if (B != 0.0) try_side(-C / (2.0 * B));
    } else {
        const double discriminant = B * B - A * C;
        if (discriminant >= 0.0) {
            // Both roots without cancellation: q = -(B + sign(B) √...), t = q/A and C/q.
            const double q = -(B + std::copysign(std::sqrt(discriminant), B));
            if (q != 0.0) {
                try_side(q / A);
                try_side(C / q);
            } else {
                try_side(0.0);  // the ray starts at the tip: t = 0 does not count
            }
        }
    }

    // The base: entered moving against a.
    if (wh < 0.0) {
        const double t = (height - eh) / wh;
        if (t > 0.0 && t < best) {
            const Vec3 q = e_across + t * w_across;
            const double radius = base_radius();
            if (dot(q, q) <= radius * radius) best = t;
        }
    }
    return std::isnan(best) ? inf : best;
}

// Exercise 16. p lies on the side or on the base, whichever is nearer: the
// distance from the side is |p⊥| cos(angle) - h sin(angle) (h the height of
// p above the tip), from the base |height - h|.
Vec3 Cone::get_normal(const Vec3& p) const {
    const double cos_angle = std::cos(angle), sin_angle = std::sin(angle);
    const Vec3 d = p - apex;
    const double h = dot(d, a);
    const Vec3 across = d - h * a;
    const double to_side = std::fabs(norm(across) * cos_angle - h * sin_angle);
    const double to_base = std::fabs(height - h);
    if (to_base <= to_side) return a;
    return side_normal(across, a, cos_angle, sin_angle);
}

}  // namespace rt
