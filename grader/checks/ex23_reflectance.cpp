// Exercise 23: reflectance(cos_i, eta), the part of the light a surface
// reflects, by Fresnel's equations for unpolarised light:
//     r_s = (eta cos_i - cos_t) / (eta cos_i + cos_t),
//     r_p = (cos_i - eta cos_t) / (cos_i + eta cos_t),
//     R = (r_s² + r_p²) / 2, and 1 under total internal reflection.
//
// Schlick's approximation is recognised and named, but not accepted: the
// pictures of the glass scenes are Fresnel's, and for glass (1.5) the two
// differ by up to 0.036 (at 85 degrees from air, at 41.6 degrees inside the
// glass), which changes many of their pixels.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "core/glass.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

struct Amplitudes {
    bool total = false;  // total internal reflection
    double cos_t = 0.0, r_s = 0.0, r_p = 0.0;
};

Amplitudes amplitudes(double cos_i, double eta) {
    Amplitudes a;
    const double sin2_t = eta * eta * (1.0 - cos_i * cos_i);
    if (!(sin2_t < 1.0)) {
        a.total = true;
        return a;
    }
    a.cos_t = std::sqrt(1.0 - sin2_t);
    a.r_s = (eta * cos_i - a.cos_t) / (eta * cos_i + a.cos_t);
    a.r_p = (cos_i - eta * a.cos_t) / (cos_i + eta * a.cos_t);
    return a;
}

// Schlick: R0 + (1 - R0)(1 - cos)^5 with R0 = ((1 - eta)/(1 + eta))², the
// cosine taken on the side of the thinner medium (cos_t when eta > 1), or
// on the side of the light whatever eta (a mistake of its own).
double schlick(double cos, double eta) {
    const double r0 = (1.0 - eta) / (1.0 + eta) * ((1.0 - eta) / (1.0 + eta));
    return r0 + (1.0 - r0) * std::pow(1.0 - cos, 5.0);
}
double schlick_right(double cos_i, double eta) {
    if (eta <= 1.0) return schlick(cos_i, eta);
    const Amplitudes a = amplitudes(cos_i, eta);
    return a.total ? 1.0 : schlick(a.cos_t, eta);
}

std::string_view diagnose(double cos_i, double eta, double got, double expected) {
    const Amplitudes a = amplitudes(cos_i, eta);
    if (!std::isfinite(got)) return a.total ? "ex23.hint.no_total_reflection" : "ex23.hint.nan";
    if (a.total) return "ex23.hint.missed_total_reflection";
    struct Candidate {
        std::string_view hint;
        double value;
    };
    const Amplitudes inverted = amplitudes(cos_i, 1.0 / eta);
    for (const Candidate& k : std::initializer_list<Candidate>{
             {"ex23.hint.schlick", schlick_right(cos_i, eta)},
             {"ex23.hint.schlick_cos_i", schlick(cos_i, eta)},
             {"ex23.hint.transmitted", 1.0 - expected},
             {"ex23.hint.only_s", a.r_s * a.r_s},
             {"ex23.hint.only_p", a.r_p * a.r_p},
             {"ex23.hint.not_squared", 0.5 * (std::fabs(a.r_s) + std::fabs(a.r_p))},
             {"ex23.hint.not_squared", 0.5 * (a.r_s + a.r_p)},
             {"ex23.hint.no_half", a.r_s * a.r_s + a.r_p * a.r_p},
             {"ex23.hint.eta_inverted", inverted.total ? 1.0 : judge_reflectance(cos_i, 1.0 / eta)},
         })
        if (close(got, k.value, 1e-9)) return k.hint;
    if (got < 0.0 || got > 1.0) return "ex23.hint.out_of_range";
    return "ex23.hint.wrong";
}

void expect_reflectance(double cos_i, double eta, const std::string& which = {}) {
    const double expected = judge_reflectance(cos_i, eta);
    const double got = reflectance(cos_i, eta);
    if (close(got, expected, 1e-12)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(cos_i, eta, got, expected),
               prefix + tr("ex23.given", {{"cos_i", show_number(cos_i)}, {"eta", show_number(eta)}}) + ": " +
                   expected_got(show_number(expected), show_number(got)));
}

}  // namespace

TEST_SUITE("ex23") {
    TEST_CASE("ex23.implemented") {
        for (double cos_i : {1.0, 0.5})
            if (reflectance(cos_i, 1.0 / 1.5) != 0.0) return;
        fail_check("ex23.hint.not_implemented", tr("common.stub_answer", {{"function", "reflectance"}, {"value", "0"}}));
    }

    TEST_CASE("ex23.straight_on") {
        // cos_i = 1: r_s = -r_p = (eta - 1)/(eta + 1); glass reflects 4 % either way.
        expect_reflectance(1.0, 1.0 / 1.5);  // 0.04
        expect_reflectance(1.0, 1.5);        // 0.04
        expect_reflectance(1.0, 0.75);       // water: 1/49
    }

    TEST_CASE("ex23.same_medium") {
        // eta = 1: nothing to reflect at.
        expect_reflectance(1.0, 1.0);
        expect_reflectance(0.5, 1.0);
    }

    TEST_CASE("ex23.grazing") {
        // cos_i = 0: light skimming the surface is reflected completely.
        expect_reflectance(0.0, 1.0 / 1.5);
        expect_reflectance(0.0, 0.75);
    }

    TEST_CASE("ex23.known_angles") {
        expect_reflectance(0.8, 1.0 / 1.5);  // sin 0.6 into glass: 0.0439
        expect_reflectance(0.6, 1.0 / 1.5);  // sin 0.8 into glass: 0.0645
        expect_reflectance(std::sqrt(0.84), 1.5);  // the way back out, sin 0.4: the same 0.0439
        expect_reflectance(0.2, 1.0 / 1.5);
    }

    TEST_CASE("ex23.brewster") {
        // At Brewster's angle, tan = n2/n1 = 1/eta, light polarised along the
        // plane of incidence passes completely: r_p = 0, R = r_s² / 2.
        for (double eta : {1.0 / 1.5, 1.5}) expect_reflectance(1.0 / std::sqrt(1.0 + 1.0 / (eta * eta)), eta);
    }

    TEST_CASE("ex23.total_internal_reflection") {
        // Out of glass (eta = 1.5) beyond the critical angle (sin > 1/1.5): all of it.
        expect_reflectance(0.6, 1.5);
        expect_reflectance(0.3, 1.5);
        expect_reflectance(0.74, 1.5);
    }

    TEST_CASE("ex23.random_angles") {
        Random rng("ex23.random_angles");
        const int count = 100;
        for (int k = 0; k < count; ++k) {
            const double cos_i = rng.uniform(0.0, 1.0);
            const double eta = k % 2 == 0 ? rng.uniform(0.4, 1.0) : rng.uniform(1.0, 2.5);
            expect_reflectance(cos_i, eta, random_case(k, count));
        }
    }
}

}  // namespace rt::grader
