// Reference solution of exercises 2 and 4: the sphere, written to stay exact
// at every scale (see exercises' sheet 3 for the plain version).
#include <cmath>

#include "core/robust/exact_arithmetic.h"
#include "core/sphere.h"

namespace rt {

namespace {

// |f|² - r² where f = v - m, computed as if in twice the precision: near the
// surface of a large sphere the two terms agree in almost all their digits,
// and the plain formula would keep only rounding noise. The difference v - m
// itself is split into its rounded value s and its rounding error e.
double accurate_c(const Vec3& s, const Vec3& e, double r) {
    double sum = 0.0, error = 0.0;
    for (int i = 0; i < 3; ++i) {
        const exact::Pair square = exact::two_product(s[i], s[i]);
        const exact::Pair total = exact::two_sum(sum, square.hi);
        sum = total.hi;
        error += total.lo + square.lo + (2.0 * s[i] + e[i]) * e[i];
    }
    const exact::Pair r2 = exact::two_product(r, r);
    const exact::Pair total = exact::two_sum(sum, -r2.hi);
    return total.hi + (error + total.lo - r2.lo);
}

}  // namespace

// Exercise 2. A point x lies on the sphere if |x - m|² = r². Put in the ray
// x = v + t*w with f = v - m: a t² - 2 b t + c = 0 with a = w·w, b = -f·w and
// c = |f|² - r². The ray enters at the smaller root t = (b - √(b² - a c)) / a.
//
// The tutorial's formula is right on paper but loses digits in floating
// point; three changes (Ray Tracing Gems, ch. 7, Haines, Günther and
// Akenine-Möller 2019) keep every digit that matters:
//  1. Far from a small sphere, b² and a c are huge and almost equal. Their
//     difference is a (r² - |f + (b/a) w|²): r² minus the squared distance
//     of the centre from the line, which has no such cancellation.
//  2. Close to a large sphere, c is a small difference of huge numbers;
//     there it is computed as if in twice the precision (accurate_c).
//  3. b - √(...) cancels when the hit is close to the origin of the ray.
//     The product of the two roots is c / a, so the smaller root is
//     c / (b + √(...)), a sum of two positive numbers.
double Sphere::intersect(const Vec3& v, const Vec3& w) const {
    const double a = dot(w, w);
    const Vec3 f = v - m;
    // The ray can enter only if the centre lies ahead (b > 0); otherwise the
    // smaller root is <= 0. Checked first: it is cheap, and it is the answer
    // for every ray leaving a sphere's surface. (Written so that NaN or
    // infinite input also means "no hit": every comparison with NaN is false.)
    double b, discriminant, c;  // discriminant = b² - a c, computed stably
    if (dot(f, f) >= 4.0 * r * r) {
        // The origin is at least one radius away from the surface: formula 1.
        b = -dot(f, w);
        if (!(b > 0.0)) return inf;
        c = dot(f, f) - r * r;
        const Vec3 offset = f + (b / a) * w;  // from the centre to the nearest point of the line
        discriminant = a * (r * r - dot(offset, offset));
    } else {
        // Close to the surface: formula 2, with the exact difference f + e = v - m.
        const Vec3 e{exact::two_sum(v.x, -m.x).lo, exact::two_sum(v.y, -m.y).lo, exact::two_sum(v.z, -m.z).lo};
        b = -(dot(f, w) + dot(e, w));
        if (!(b > 0.0)) return inf;
        c = accurate_c(f, e, r);
        discriminant = b * b - a * c;
    }
    // The line must pass through the sphere, not just touch it.
    if (!(discriminant > 0.0)) return inf;
    const double t = c / (b + std::sqrt(discriminant));  // formula 3
    // t <= 0 (c <= 0): the ray starts on or inside the sphere. Seen from
    // inside, a sphere is not hit: only its outside counts.
    return t > 0.0 ? t : inf;
}

// Exercise 4. The normal of a sphere points from the centre to the point.
Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
