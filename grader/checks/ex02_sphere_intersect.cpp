// Exercise 2: Sphere::intersect(v, w), the smallest t > 0 at which the ray
// v + t*w enters the sphere, or rt::inf.
//
// The checks look at the answers, not at the formula, so that every correct
// solution passes (the quadratic with b or with b/2, the geometric test, ...).
// When an answer is wrong, diagnose() works out which mistake gives exactly
// that answer and picks the hint for it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/sphere.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

// The roots t0 <= t1 of a t² + 2 h t + c = 0 for the ray and the sphere,
// computed without cancellation. `a` is w·w, or 1 to see what a solution
// that forgot a gets.
struct Roots {
    bool real = false;
    double t0 = 0.0, t1 = 0.0;
};

Roots roots(const Sphere& s, const Vec3& v, const Vec3& w, double a) {
    const Vec3 mv = v - s.m;
    const double h = dot(w, mv);
    const double c = dot(mv, mv) - s.r * s.r;
    const double quarter_discriminant = h * h - a * c;
    if (quarter_discriminant < 0.0) return {};
    const double q = -(h + std::copysign(std::sqrt(quarter_discriminant), h));
    if (q == 0.0) return {true, 0.0, 0.0};
    double t0 = q / a, t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    return {true, t0, t1};
}

// A length along the ray in units of t: the scale of the tolerances.
double scale_of(const Sphere& s, const Vec3& v, const Vec3& w) { return (norm(v - s.m) + s.r) / norm(w); }

std::string_view diagnose(const Sphere& s, const Vec3& v, const Vec3& w, double got, double expected) {
    if (std::isnan(got)) return "ex02.hint.nan";
    const Roots r = roots(s, v, w, dot(w, w));
    const double scale = scale_of(s, v, w);
    auto near = [&](double a, double b) { return std::fabs(a - b) <= 1e-6 * scale; };
    if (got < 0.0) return "ex02.hint.not_positive";
    if (got == 0.0)
        return r.real && (near(r.t0, 0.0) || near(r.t1, 0.0)) ? "ex02.hint.not_positive" : "ex02.hint.zero_for_miss";
    if (std::isinf(got)) return "ex02.hint.missed";
    if (!r.real) return "ex02.hint.discriminant";
    if (expected != inf && float_precision(got, expected)) return "common.hint.float";
    // w made a unit vector, but t not turned back into a multiple of w.
    const double length = norm(w);
    if (expected != inf && length != 1.0 && std::fabs(got - expected * length) <= 1e-6 * scale * length)
        return "ex02.hint.unit_w";
    if (expected == inf && got < 1e-6 * scale) return "ex02.hint.self_hit";
    if (near(got, r.t1) && !near(r.t0, r.t1)) return expected == inf ? "ex02.hint.inside" : "ex02.hint.far_root";
    const Roots unit = roots(s, v, w, 1.0);
    if (unit.real && (near(got, unit.t0) || near(got, unit.t1))) return "ex02.hint.forgot_a";
    return "ex02.hint.wrong_t";
}

std::string given(const Sphere& s, const Vec3& v, const Vec3& w) {
    return tr("ex02.given",
              {{"m", show_vector(s.m)}, {"r", show_number(s.r)}, {"v", show_vector(v)}, {"w", show_vector(w)}});
}

bool agrees(const Sphere& s, const Vec3& v, const Vec3& w, double got, double expected) {
    return same_t(got, expected, scale_of(s, v, w));
}

// The check: the student's answer for this ray must be `expected`.
void expect_t(const Sphere& s, const Vec3& v, const Vec3& w, double expected, const std::string& which = {}) {
    const double got = s.intersect(v, w);
    if (agrees(s, v, w, got, expected)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(s, v, w, got, expected), prefix + given(s, v, w) + ": " + expected_got(show_t(expected), show_t(got)));
}

const Sphere tutorial_sphere({5.0, 0.0, 1.0}, 1.0);  // the sphere of example1
const Vec3 camera{-1.0, 0.0, 1.0};

// ---- random rays ----------------------------------------------------------------
constexpr int random_count = 200;

struct RandomRay {
    Sphere sphere;
    Vec3 v, w;
    double t;  // where it enters, or inf
};

Sphere random_sphere(Random& rng) { return Sphere(rng.in_cube(100.0), rng.log_uniform(1e-2, 1e2)); }

// Built backwards from the point p where the ray enters: then t is known.
RandomRay random_hit(Random& rng) {
    const Sphere s = random_sphere(rng);
    const Vec3 u = rng.unit_vector();
    const Vec3 p = s.m + s.r * u;
    const Vec3 w = rng.log_uniform(0.1, 10.0) * rng.at_angle(-u, rng.uniform(0.2, 1.0));
    const double t = rng.log_uniform(0.01, 100.0) * s.r / norm(w);
    return {s, p - t * w, w, t};
}

}  // namespace

TEST_SUITE("ex02") {
    TEST_CASE("ex02.implemented") {
        // The stub says "no hit" to everything; any other answer, right or
        // wrong, shows that there is code. (Code that never finds a hit looks
        // like the stub: the hint mentions that case.)
        for (const Vec3& w : {Vec3{1, 0, 0}, Vec3{1, 0.05, 0.1}, Vec3{2, 0, 0}})
            if (tutorial_sphere.intersect(camera, w) != inf) return;
        fail_check("ex02.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "Sphere::intersect"}, {"value", "rt::inf"}}));
    }

    TEST_CASE("ex02.head_on") {
        expect_t(tutorial_sphere, camera, {1, 0, 0}, 5.0);
        expect_t(tutorial_sphere, camera, {1, 0.08, 0.06}, (6.0 - std::sqrt(0.65)) / 1.01);
        expect_t(tutorial_sphere, {5, 0, -4}, {0, 0, 1}, 4.0);
    }

    TEST_CASE("ex02.long_w") {
        expect_t(tutorial_sphere, camera, {2, 0, 0}, 2.5);
        expect_t(tutorial_sphere, camera, {0.5, 0, 0}, 10.0);
        expect_t(Sphere({0, 0, 0}, 2.0), {0, 0, 10}, {0, 0, -4}, 2.0);
    }

    TEST_CASE("ex02.miss") {
        expect_t(tutorial_sphere, camera, {0, 1, 0}, inf);
        expect_t(tutorial_sphere, {-1, 3, 1}, {1, 0, 0}, inf);
        expect_t(tutorial_sphere, camera, {1, 0.25, 0}, inf);
    }

    TEST_CASE("ex02.behind") {
        expect_t(tutorial_sphere, camera, {-1, 0, 0}, inf);
        expect_t(tutorial_sphere, {10, 0, 1}, {1, 0, 0}, inf);
        expect_t(tutorial_sphere, {10, 0, 1}, {3, 0.1, 0}, inf);
    }

    TEST_CASE("ex02.inside") {
        expect_t(tutorial_sphere, {5, 0, 1}, {1, 0, 0}, inf);
        expect_t(tutorial_sphere, {5.5, 0, 1}, {-1, 0, 0}, inf);
        expect_t(tutorial_sphere, {5, 0.3, 0.8}, {0, 0, 2}, inf);
    }

    TEST_CASE("ex02.surface") {
        expect_t(tutorial_sphere, {6, 0, 1}, {1, 0, 0}, inf);     // leaving outwards, like a reflected ray
        expect_t(tutorial_sphere, {4, 0, 1}, {-1, 0.5, 0}, inf);  // leaving at an angle
        expect_t(tutorial_sphere, {4, 0, 1}, {1, 0, 0}, inf);     // into the sphere: t = 0 does not count
    }

    TEST_CASE("ex02.tangent") {
        // The ray touches the sphere at (5, 0, 2) without entering it: both
        // "no hit" and the touching point t = 6 are right; NaN is not.
        const Vec3 v{-1, 0, 2}, w{1, 0, 0};
        const double got = tutorial_sphere.intersect(v, w);
        if (got == inf || agrees(tutorial_sphere, v, w, got, 6.0)) return;
        fail_check(std::isnan(got) ? "ex02.hint.nan" : "ex02.hint.tangent",
                   given(tutorial_sphere, v, w) + ": " + expected_got(tr("ex02.tangent_answer"), show_t(got)));
    }

    TEST_CASE("ex02.random_hits") {
        Random rng("ex02.random_hits");
        for (int k = 0; k < random_count; ++k) {
            const RandomRay ray = random_hit(rng);
            expect_t(ray.sphere, ray.v, ray.w, ray.t, random_case(k, random_count));
        }
    }

    TEST_CASE("ex02.random_misses") {
        Random rng("ex02.random_misses");
        for (int k = 0; k < random_count; ++k) {
            // The line passes the centre at a distance between 1.01 r and 10 r.
            const Sphere s = random_sphere(rng);
            const Vec3 d = rng.unit_vector();
            const Vec3 closest = s.m + s.r * rng.uniform(1.01, 10.0) * rng.at_angle(d, 0.0);
            const Vec3 v = closest - s.r * rng.uniform(-10.0, 10.0) * d;
            expect_t(s, v, rng.log_uniform(0.1, 10.0) * d, inf, random_case(k, random_count));
        }
    }

    TEST_CASE("ex02.random_inside") {
        Random rng("ex02.random_inside");
        for (int k = 0; k < random_count; ++k) {
            const Sphere s = random_sphere(rng);
            const Vec3 v = s.m + s.r * rng.uniform(0.0, 0.99) * rng.unit_vector();
            expect_t(s, v, rng.log_uniform(0.1, 10.0) * rng.unit_vector(), inf, random_case(k, random_count));
        }
    }

    TEST_CASE("ex02.random_behind") {
        Random rng("ex02.random_behind");
        for (int k = 0; k < random_count; ++k) {
            const RandomRay ray = random_hit(rng);  // turned round: the sphere lies behind v
            expect_t(ray.sphere, ray.v, -ray.w, inf, random_case(k, random_count));
        }
    }

    TEST_CASE("ex02.random_reflections") {
        Random rng("ex02.random_reflections");
        for (int k = 0; k < random_count; ++k) {
            // A point on the surface (rounded, as a computed hit point is) and a
            // direction away from the sphere: a reflected ray must not meet it.
            const Sphere s = random_sphere(rng);
            const Vec3 u = rng.unit_vector();
            const Vec3 p = s.m + s.r * u;
            const Vec3 w = rng.log_uniform(0.1, 10.0) * rng.at_angle(u, rng.uniform(0.05, 1.0));
            expect_t(s, p, w, inf, random_case(k, random_count));
        }
    }
}

}  // namespace rt::grader
