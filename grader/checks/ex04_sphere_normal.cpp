// Exercise 4: Sphere::get_normal(p), the outward unit normal at the point p
// of the sphere. Points come from computed hits, so they lie on the sphere
// only up to rounding; the checks use such points too.
#include <doctest/doctest.h>

#include <cmath>

#include "core/sphere.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

std::string_view diagnose(const Sphere& s, const Vec3& p, const Vec3& got, const Vec3& expected) {
    if (!is_finite(got)) return "ex04.hint.nan";
    if (got == Vec3{0, 0, 0}) return "ex04.hint.zero";
    if (close(got, -expected, 1e-6)) return "ex04.hint.inward";
    const double length = norm(got);
    if (close(got / length, expected, 1e-6)) return "ex04.hint.not_normalised";
    if (close(got / length, -expected, 1e-6)) return "ex04.hint.inward";
    if (norm(p) > 0.0 && close(got / length, p / norm(p), 1e-6)) return "ex04.hint.forgot_centre";
    (void)s;
    return "ex04.hint.wrong";
}

void expect_normal(const Sphere& s, const Vec3& p, const Vec3& expected, const std::string& which = {}) {
    const Vec3 got = s.get_normal(p);
    if (close(got, expected, 1e-9)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(s, p, got, expected),
               prefix + tr("ex04.given", {{"m", show_vector(s.m)}, {"r", show_number(s.r)}, {"p", show_vector(p)}}) +
                   ": " + expected_got(show_vector(expected), show_vector(got)));
}

const Sphere tutorial_sphere({5.0, 0.0, 1.0}, 1.0);

}  // namespace

TEST_SUITE("ex04") {
    TEST_CASE("ex04.implemented") {
        for (const Vec3& p : {Vec3{4, 0, 1}, Vec3{5, 0, 2}, Vec3{5, -1, 1}})
            if (!(tutorial_sphere.get_normal(p) == Vec3{0, 0, 0})) return;
        fail_check("ex04.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "Sphere::get_normal"}, {"value", "(0, 0, 0)"}}));
    }

    TEST_CASE("ex04.known_points") {
        expect_normal(tutorial_sphere, {4, 0, 1}, {-1, 0, 0});
        expect_normal(tutorial_sphere, {5, 0, 2}, {0, 0, 1});
        expect_normal(tutorial_sphere, {5, 0.6, 1.8}, {0, 0.6, 0.8});
    }

    TEST_CASE("ex04.large_sphere") {
        const Sphere big({1, 2, 3}, 2.0);
        expect_normal(big, {1, 2, 5}, {0, 0, 1});
        expect_normal(big, {2.2, 3.6, 3}, {0.6, 0.8, 0});
        expect_normal(Sphere({0, 0, 0}, 0.25), {0, -0.25, 0}, {0, -1, 0});
    }

    TEST_CASE("ex04.off_origin") {
        // Far from the origin, p alone points nowhere near the normal.
        const Sphere s({-40, 25, 10}, 1.5);
        expect_normal(s, {-40, 25, 8.5}, {0, 0, -1});
        expect_normal(s, {-38.5, 25, 10}, {1, 0, 0});
    }

    TEST_CASE("ex04.random_points") {
        Random rng("ex04.random_points");
        const int count = 200;
        for (int k = 0; k < count; ++k) {
            const Sphere s(rng.in_cube(100.0), rng.log_uniform(1e-2, 1e2));
            const Vec3 u = rng.unit_vector();
            const Vec3 p = s.m + s.r * u;  // on the sphere up to rounding
            expect_normal(s, p, u, random_case(k, count));
        }
    }
}

}  // namespace rt::grader
