// Exercise 22: refracted_direction(c, n, eta), Snell's law in vector form:
// d = -eta c + (eta cos_i - cos_t) n with cos_i = n·c and
// cos_t = sqrt(1 - eta² (1 - cos_i²)); the zero vector when eta² (1 - cos_i²) > 1
// (total internal reflection).
#include <doctest/doctest.h>

#include <cmath>

#include "core/glass.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

const Vec3 zero{0, 0, 0};
const Vec3 up{0, 0, 1};

bool total_reflection(const Vec3& c, const Vec3& n, double eta) {
    const double cos_i = dot(n, c);
    return eta * eta * (1.0 - cos_i * cos_i) > 1.0;
}

// The mistakes, each computed as the student would have written it.
Vec3 with_cos_for_sin(const Vec3& c, const Vec3& n, double eta) {  // cos_t = sqrt(1 - eta² cos_i²)
    const double cos_i = dot(n, c);
    const double k = 1.0 - eta * eta * cos_i * cos_i;
    if (k < 0.0) return zero;
    return -eta * c + (eta * cos_i - std::sqrt(k)) * n;
}
Vec3 with_c_as_direction(const Vec3& c, const Vec3& n, double eta) {  // the formula for the incoming direction, given c
    const Vec3 i = c;
    const double cos_i = -dot(n, i);
    const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if (k < 0.0) return zero;
    return eta * i + (eta * cos_i - std::sqrt(k)) * n;
}

std::string_view diagnose(const Vec3& c, const Vec3& n, double eta, const Vec3& got, const Vec3& expected) {
    if (!is_finite(got)) return total_reflection(c, n, eta) ? "ex22.hint.no_total_reflection" : "ex22.hint.nan";
    if (expected == zero) return got == zero ? "ex22.hint.wrong" : "ex22.hint.missed_total_reflection";
    if (got == zero) return total_reflection(c, n, 1.0 / eta) ? "ex22.hint.eta_inverted" : "ex22.hint.zero";
    if (close(got, -expected, 1e-9)) return "ex22.hint.backwards";
    if (close(got, judge_refracted(c, n, 1.0 / eta), 1e-9)) return "ex22.hint.eta_inverted";
    if (close(got, -c, 1e-9)) return "ex22.hint.not_bent";
    if (close(got, 2.0 * dot(n, c) * n - c, 1e-9)) return "ex22.hint.reflected";
    if (close(got, with_cos_for_sin(c, n, eta), 1e-9)) return "ex22.hint.cos_for_sin";
    if (close(got, with_c_as_direction(c, n, eta), 1e-9)) return "ex22.hint.c_as_direction";
    if (norm(got) > 0.0 && close(got / norm(got), expected, 1e-9)) return "ex22.hint.length";
    return "ex22.hint.wrong";
}

void expect_direction(const Vec3& c, const Vec3& n, double eta, const std::string& which = {}) {
    const Vec3 expected = judge_refracted(c, n, eta);
    const Vec3 got = refracted_direction(c, n, eta);
    if (expected == zero ? got == zero : close(got, expected, 1e-12)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    const std::string shown = expected == zero ? tr("ex22.none") : show_vector(expected);
    fail_check(diagnose(c, n, eta, got, expected),
               prefix + tr("ex22.given", {{"c", show_vector(c)}, {"n", show_vector(n)}, {"eta", show_number(eta)}}) +
                   ": " + expected_got(shown, show_vector(got)));
}

// A unit vector c at the angle with this sine to the normal n.
Vec3 at_sine(double sine) { return {sine, 0.0, std::sqrt(1.0 - sine * sine)}; }

}  // namespace

TEST_SUITE("ex22") {
    TEST_CASE("ex22.implemented") {
        for (const Vec3& c : {up, Vec3{0.6, 0, 0.8}})
            if (!(refracted_direction(c, up, 1.0 / 1.5) == zero)) return;
        fail_check("ex22.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "refracted_direction"}, {"value", "(0, 0, 0)"}}));
    }

    TEST_CASE("ex22.straight_through") {
        // Light falling straight onto the surface is not bent, whatever eta.
        for (double eta : {1.0 / 1.5, 1.5, 0.75}) expect_direction(up, up, eta);
        const Vec3 n = normalize(Vec3{1, -2, 2});
        expect_direction(n, n, 1.0 / 1.5);
    }

    TEST_CASE("ex22.same_medium") {
        // eta = 1: the same material on both sides, the ray goes on as it came (-c).
        expect_direction({0.6, 0, 0.8}, up, 1.0);
        expect_direction(normalize(Vec3{1, 2, 2}), up, 1.0);
    }

    TEST_CASE("ex22.known_angles") {
        // sin 0.8 into water (eta = 3/4): sin 0.6 out, d = (-0.6, 0, -0.8).
        expect_direction(at_sine(0.8), up, 0.75);
        // sin 0.6 into glass (eta = 1/1.5): sin 0.4 out.
        expect_direction(at_sine(0.6), up, 1.0 / 1.5);
        // The way back: sin 0.4 out of glass (eta = 1.5) gives sin 0.6.
        expect_direction(at_sine(0.4), up, 1.5);
        // A surface that is not horizontal.
        expect_direction(normalize(Vec3{0, 1, 1}), {0, 1, 0}, 1.0 / 1.5);
    }

    TEST_CASE("ex22.total_internal_reflection") {
        // From glass into air (eta = 1.5) beyond the critical angle, sin > 1/1.5:
        // no refracted ray.
        expect_direction(at_sine(0.8), up, 1.5);
        expect_direction(at_sine(0.7), up, 1.5);
        expect_direction(normalize(Vec3{1, 1, 0.2}), up, 1.5);
        // Just inside the critical angle there is one.
        expect_direction(at_sine(0.66), up, 1.5);
    }

    TEST_CASE("ex22.snell_law") {
        // Every refracted direction is a unit vector that keeps Snell's law,
        // sin(out) = eta sin(in), in the plane of c and n.
        Random rng("ex22.snell_law");
        const int count = 100;
        for (int k = 0; k < count; ++k) {
            const Vec3 n = rng.unit_vector();
            const Vec3 c = rng.at_angle(n, rng.uniform(0.05, 1.0));
            const double eta = rng.uniform(0.3, 0.95);  // into a denser medium: always a refracted ray
            const Vec3 got = refracted_direction(c, n, eta);
            const double sin_in = norm(cross(n, c)), sin_out = norm(cross(n, got));
            if (std::fabs(norm(got) - 1.0) <= 1e-12 && std::fabs(sin_out - eta * sin_in) <= 1e-12 &&
                std::fabs(dot(cross(n, c), got)) <= 1e-12 && dot(got, n) < 0.0)
                continue;
            fail_check(diagnose(c, n, eta, got, judge_refracted(c, n, eta)),
                       random_case(k, count) + ": " +
                           tr("ex22.given", {{"c", show_vector(c)}, {"n", show_vector(n)}, {"eta", show_number(eta)}}) +
                           ": " + expected_got(tr("ex22.snell"), show_vector(got)));
        }
    }

    TEST_CASE("ex22.random_rays") {
        Random rng("ex22.random_rays");
        const int count = 100;
        for (int k = 0; k < count; ++k) {
            const Vec3 n = rng.unit_vector();
            const Vec3 c = rng.at_angle(n, rng.uniform(0.0, 1.0));
            const double eta = k % 2 == 0 ? rng.uniform(0.4, 1.0) : rng.uniform(1.0, 2.5);  // in and out
            expect_direction(c, n, eta, random_case(k, count));
        }
    }
}

}  // namespace rt::grader
