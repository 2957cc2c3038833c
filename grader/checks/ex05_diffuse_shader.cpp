// Exercise 5: diffuse_shader(l, n) = max(0, n·l), Lambert's law for unit
// vectors l (towards the light) and n (outward normal).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/shading.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

// A mistake is named only when the function's answers at a few probe angles
// single it out: one wrong answer alone fits several mistakes (0 for light
// straight on fits a reversed sign as well as min instead of max).
struct Probe {
    double cosine, got;
};

std::vector<Probe> probe() {
    std::vector<Probe> probes;
    const Vec3 n{0, 0, 1};
    for (double c : {1.0, 0.8, 0.5, 0.0, -0.5, -0.8, -1.0}) {
        const Vec3 l{std::sqrt(1.0 - c * c), 0.0, c};
        probes.push_back({c, diffuse_shader(l, n)});
    }
    return probes;
}

// Does the function give f(cosine) at every probe?
template <class F>
bool behaves_as(const std::vector<Probe>& probes, F f) {
    return std::all_of(probes.begin(), probes.end(), [&](const Probe& p) { return close(p.got, f(p.cosine), 1e-9); });
}

std::string_view diagnose(const Vec3& l, const Vec3& n, double got, double expected) {
    if (!std::isfinite(got)) return "ex05.hint.nan";
    if (float_precision(got, expected)) return "common.hint.float";
    const std::vector<Probe> p = probe();
    auto sine = [](double c) { return std::sqrt(std::max(0.0, 1.0 - c * c)); };
    if (behaves_as(p, [](double c) { return c; })) return "ex05.hint.missing_max";
    if (behaves_as(p, [](double c) { return std::fabs(c); })) return "ex05.hint.absolute_value";
    // abs(x) for a double x without std:: is C's int abs: it cuts off the fraction.
    if (behaves_as(p, [](double c) { return std::trunc(std::fabs(c)); }) ||
        behaves_as(p, [](double c) { return std::max(0.0, std::trunc(c)); }))
        return "common.hint.int_abs";
    if (behaves_as(p, [](double c) { return std::max(0.0, -c); })) return "ex05.hint.wrong_sign";
    if (behaves_as(p, [](double c) { return std::min(0.0, c); })) return "ex05.hint.min_instead_of_max";
    if (behaves_as(p, sine)) return "ex05.hint.sine";
    if (behaves_as(p, [](double c) { return c > 0.0 ? 1.0 : 0.0; })) return "ex05.hint.all_or_nothing";
    if (behaves_as(p, [](double c) { return std::acos(c); })) return "ex05.hint.angle";
    // No whole pattern: name only what this one answer shows for certain.
    if (got < 0.0) return "ex05.hint.missing_max";
    (void)l, (void)n;
    return "ex05.hint.wrong";
}

void expect_brightness(const Vec3& l, const Vec3& n, double expected, const std::string& which = {}) {
    const double got = diffuse_shader(l, n);
    if (std::isfinite(got) && std::fabs(got - expected) <= 1e-12) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(l, n, got, expected), prefix + tr("ex05.given", {{"l", show_vector(l)}, {"n", show_vector(n)}}) + ": " +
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
