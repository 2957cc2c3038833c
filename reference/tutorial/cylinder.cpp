// The cylinder as sheet 10 solves it, with the plain formulas (the quadratic
// with b² - 4ac, then the lids): the model answer of the sheet, and a third
// definition of the contract beside student/ and reference/ (see sphere.cpp).
#include <cmath>

#include "core/cylinder.h"

namespace rt {

// Exercise 12. Side first: with d = v - c, remove from d and w their parts
// along the axis (d⊥ = d - (d·a) a, w⊥ = w - (w·a) a); the ray meets the
// side where |d⊥ + t w⊥|² = r², a quadratic equation. Then the two lids.
// Of all the points found, the nearest one ahead where the ray enters
// (w against the outward normal) is the answer.
double Cylinder::intersect(const Vec3& v, const Vec3& w) const {
    const Vec3 d = v - c;
    const Vec3 d_perp = d - dot(d, a) * a;
    const Vec3 w_perp = w - dot(w, a) * a;
    double best = inf;

    const double qa = dot(w_perp, w_perp);
    const double qb = 2.0 * dot(d_perp, w_perp);
    const double qc = dot(d_perp, d_perp) - r * r;
    const double discriminant = qb * qb - 4.0 * qa * qc;
    if (qa > 0.0 && discriminant >= 0.0) {
        const double t = (-qb - std::sqrt(discriminant)) / (2.0 * qa);  // entering the side: the smaller root
        const double h = dot(d + t * w, a);
        if (t > 0.0 && h >= h0 && h <= h1 && dot(w, d_perp + t * w_perp) < 0.0) best = t;
    }

    const double wa = dot(w, a);
    if (wa != 0.0) {
        for (const double lid : {h0, h1}) {
            const double t = (lid - dot(d, a)) / wa;
            const Vec3 q = d_perp + t * w_perp;
            const double outward = lid == h0 ? -wa : wa;  // w·n for the lid's normal -a or +a
            if (t > 0.0 && t < best && dot(q, q) <= r * r && outward < 0.0) best = t;
        }
    }
    return best;
}

// Exercise 13. On a lid if the height is h0 or h1 (up to rounding), else on the side.
Vec3 Cylinder::get_normal(const Vec3& p) const {
    const double h = dot(p - c, a);
    const double eps = 1e-9 * (h1 - h0);
    if (std::fabs(h - h0) < eps) return -a;
    if (std::fabs(h - h1) < eps) return a;
    return normalize(p - c - h * a);
}

}  // namespace rt
