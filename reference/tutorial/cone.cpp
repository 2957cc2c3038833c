// The cone as sheet 10 solves it, with the plain formulas: the model answer
// of the sheet, and a third definition of the contract (see sphere.cpp).
#include <cmath>

#include "core/cone.h"

namespace rt {

// Exercise 15. With e = v - apex and k = cos²(angle), the point x = v + t*w
// is on the cone's side (or its mirror image beyond the tip) where
// ((x - apex)·a)² = k |x - apex|²: a quadratic a t² + b t + c = 0. A root
// counts if its height (x - apex)·a lies between 0 and the cone's height
// and the ray enters there (w against the outward normal). Then the base.
double Cone::intersect(const Vec3& v, const Vec3& w) const {
    const double k = std::cos(angle) * std::cos(angle);
    const Vec3 e = v - apex;
    const double ea = dot(e, a), wa = dot(w, a);
    double best = inf;

    const double qa = wa * wa - k * dot(w, w);
    const double qb = 2.0 * (ea * wa - k * dot(e, w));
    const double qc = ea * ea - k * dot(e, e);
    const double discriminant = qb * qb - 4.0 * qa * qc;
    if (qa != 0.0 && discriminant >= 0.0) {
        for (const double sign : {-1.0, 1.0}) {
            const double t = (-qb + sign * std::sqrt(discriminant)) / (2.0 * qa);
            const Vec3 x = e + t * w;  // from the apex
            const double h = dot(x, a);
            const Vec3 outward = k * x - h * a;  // the side's outward normal, not yet of length 1
            if (t > 0.0 && t < best && h >= 0.0 && h <= height && dot(w, outward) < 0.0) best = t;
        }
    }

    if (wa < 0.0) {  // the base (normal +a) is entered moving against a
        const double t = (height - ea) / wa;
        const Vec3 x = e + t * w;
        const Vec3 across = x - dot(x, a) * a;
        if (t > 0.0 && t < best && norm(across) <= base_radius()) best = t;
    }
    return best;
}

// Exercise 16. On the base if the height is `height`, else on the side:
// the gradient of k |x|² - (x·a)², which points out of the cone.
Vec3 Cone::get_normal(const Vec3& p) const {
    const double k = std::cos(angle) * std::cos(angle);
    const Vec3 x = p - apex;
    const double h = dot(x, a);
    if (std::fabs(h - height) < 1e-9 * height) return a;
    return normalize(k * x - h * a);
}

}  // namespace rt
