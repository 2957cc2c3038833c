// Exercise 9: reflected_direction(c, n) = c', the mirror image of c at a
// mirror with unit normal n: c' = 2 (n·c) n - c.
#include <doctest/doctest.h>

#include <cmath>

#include "core/shading.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

std::string_view diagnose(const Vec3& c, const Vec3& n, const Vec3& got, const Vec3& expected) {
    if (!is_finite(got)) return "ex09.hint.nan";
    if (close(got, -expected, 1e-9)) return "ex09.hint.sign";
    if (close(got, dot(n, c) * n - c, 1e-9)) return "ex09.hint.factor_two";
    if (close(got, 2.0 * dot(n, c) * c - n, 1e-9)) return "ex09.hint.swapped";
    if (close(got, c, 1e-9)) return "ex09.hint.unchanged";
    if (std::fabs(norm(got) - norm(c)) > 1e-9 * norm(c)) return "ex09.hint.length";
    return "ex09.hint.wrong";
}

void expect_direction(const Vec3& c, const Vec3& n, const std::string& which = {}) {
    const Vec3 expected = 2.0 * dot(n, c) * n - c;
    const Vec3 got = reflected_direction(c, n);
    if (close(got, expected, 1e-12)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(c, n, got, expected), prefix + tr("ex09.given", {{"c", show_vector(c)}, {"n", show_vector(n)}}) +
                                                  ": " + expected_got(show_vector(expected), show_vector(got)));
}

const Vec3 up{0, 0, 1};

}  // namespace

TEST_SUITE("ex09") {
    TEST_CASE("ex09.implemented") {
        for (const Vec3& c : {Vec3{0, 0, 1}, Vec3{0.6, 0, 0.8}})
            if (!(reflected_direction(c, up) == Vec3{0, 0, 0})) return;
        fail_check("ex09.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "reflected_direction"}, {"value", "(0, 0, 0)"}}));
    }

    TEST_CASE("ex09.straight_back") {
        expect_direction(up, up);
        const Vec3 n = normalize(Vec3{1, -2, 2});
        expect_direction(n, n);
    }

    TEST_CASE("ex09.known_pairs") {
        expect_direction({0.6, 0, 0.8}, up);     // expected (-0.6, 0, 0.8)
        expect_direction({0, -0.8, 0.6}, up);    // expected (0, 0.8, 0.6)
        expect_direction({1, 0, 0}, {0.6, 0.8, 0});
        expect_direction(normalize(Vec3{1, 1, 1}), {0, 0, -1});
    }

    TEST_CASE("ex09.same_length") {
        // Every c' is a unit vector again when c is one.
        Random rng("ex09.same_length");
        const int count = 100;
        for (int k = 0; k < count; ++k) {
            const Vec3 c = rng.unit_vector(), n = rng.unit_vector();
            const Vec3 got = reflected_direction(c, n);
            if (std::fabs(norm(got) - 1.0) <= 1e-12) continue;
            fail_check(diagnose(c, n, got, 2.0 * dot(n, c) * n - c),
                       random_case(k, count) + ": " + tr("ex09.given", {{"c", show_vector(c)}, {"n", show_vector(n)}}) +
                           ": " + expected_got(tr("ex09.unit_length"), "|c'| = " + show_number(norm(got))));
        }
    }

    TEST_CASE("ex09.random_pairs") {
        Random rng("ex09.random_pairs");
        const int count = 300;
        for (int k = 0; k < count; ++k) {
            const Vec3 c = rng.unit_vector(), n = rng.unit_vector();
            expect_direction(c, n, random_case(k, count));
        }
    }
}

}  // namespace rt::grader
