// Exercise 5: diffuse_shader(l, n) = max(0, n·l), Lambert's law for unit
// vectors l (towards the light) and n (outward normal).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/shading.h"
#include "grader/check_support.h"

namespace rt::grader {
namespace {

std::string_view diagnose(const Vec3& l, const Vec3& n, double got) {
    if (!std::isfinite(got)) return "ex05.hint.nan";
    const double cosine = dot(n, l);
    if (got < 0.0) return "ex05.hint.missing_max";
    if (cosine < 0.0 && close(got, -cosine, 1e-9)) {
        // |n·l| and max(0, -n·l) give the same here; light straight on tells them apart.
        return diffuse_shader(n, n) > 0.5 ? "ex05.hint.absolute_value" : "ex05.hint.wrong_sign";
    }
    if (cosine > 0.0 && got == 0.0) return "ex05.hint.wrong_sign";
    if (cosine > 0.0 && cosine < 1.0 && got == 1.0) return "ex05.hint.all_or_nothing";
    if (cosine > 0.0 && close(got, std::acos(cosine), 1e-9)) return "ex05.hint.angle";
    return "ex05.hint.wrong";
}

void expect_brightness(const Vec3& l, const Vec3& n, double expected, const std::string& which = {}) {
    const double got = diffuse_shader(l, n);
    if (std::isfinite(got) && std::fabs(got - expected) <= 1e-12) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(l, n, got), prefix + tr("ex05.given", {{"l", show_vector(l)}, {"n", show_vector(n)}}) + ": " +
                                        expected_got(show_number(expected), show_number(got)));
}

const Vec3 up{0, 0, 1};

}  // namespace

TEST_SUITE("ex05") {
    TEST_CASE("ex05.implemented") {
        // The stub gives 0 for every light; light from behind shows a wrong sign too.
        for (const Vec3& l : {Vec3{0, 0, 1}, Vec3{0.6, 0, 0.8}, Vec3{0, 0.8, 0.6}, Vec3{0, 0, -1}})
            if (diffuse_shader(l, up) != 0.0) return;
        fail_check("ex05.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "diffuse_shader"}, {"value", "0"}}));
    }

    TEST_CASE("ex05.straight_on") {
        expect_brightness(up, up, 1.0);
        const Vec3 tilted = normalize(Vec3{1, 2, 2});
        expect_brightness(tilted, tilted, 1.0);
    }

    TEST_CASE("ex05.known_angles") {
        expect_brightness({std::sqrt(0.75), 0, 0.5}, up, 0.5);                          // 60 degrees
        expect_brightness({0, std::sqrt(0.5), std::sqrt(0.5)}, up, std::sqrt(0.5));  // 45 degrees
        expect_brightness({0.6, 0, 0.8}, up, 0.8);
        expect_brightness(up, {0, 0.8, 0.6}, 0.6);
    }

    TEST_CASE("ex05.from_behind") {
        expect_brightness(-up, up, 0.0);
        expect_brightness({std::sqrt(0.75), 0, -0.5}, up, 0.0);  // 120 degrees
        expect_brightness({0.6, 0, -0.8}, up, 0.0);
    }

    TEST_CASE("ex05.grazing") {
        expect_brightness({1, 0, 0}, up, 0.0);
        expect_brightness({0, 0.6, -0.8}, {0, 0.8, 0.6}, 0.0);
    }

    TEST_CASE("ex05.random_directions") {
        Random rng("ex05.random_directions");
        const int count = 300;
        for (int k = 0; k < count; ++k) {
            const Vec3 l = rng.unit_vector();
            const Vec3 n = rng.unit_vector();
            expect_brightness(l, n, std::max(0.0, dot(n, l)), random_case(k, count));
        }
    }
}

}  // namespace rt::grader
