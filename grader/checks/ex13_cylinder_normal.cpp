// Exercise 13: Cylinder::get_normal(p), the outward unit normal at the point
// p of the cylinder's surface: across the axis on the side, -a on the bottom
// lid and +a on the top lid. Points come from computed hits, so they lie on
// the surface only up to rounding; the random checks use such points.
#include <doctest/doctest.h>

#include <cmath>

#include "core/cylinder.h"
#include "grader/checks/check_support.h"
#include "grader/checks/random_solids.h"

namespace rt::grader {
namespace {

enum class Where { side, lid };

std::string_view diagnose(const Cylinder& s, const Vec3& p, const Vec3& got, const Vec3& expected, Where where) {
    if (!is_finite(got)) return "ex13.hint.nan";
    if (got == Vec3{0, 0, 0}) return "ex13.hint.zero";
    if (close(got, -expected, 1e-6)) return "ex13.hint.inward";
    const double length = norm(got);
    const Vec3 unit = got / length;
    if (close(unit, expected, 1e-6)) return "ex13.hint.not_normalised";
    if (close(unit, -expected, 1e-6)) return "ex13.hint.inward";
    const Vec3 d = p - s.c;
    const Vec3 across = d - dot(d, s.a) * s.a;
    if (where == Where::lid && norm(across) > 0.0 && close(unit, normalize(across), 1e-6)) return "ex13.hint.lids";
    if (where == Where::side && (close(unit, s.a, 1e-6) || close(unit, -s.a, 1e-6))) return "ex13.hint.lid_test";
    if (norm(d) > 0.0 && close(unit, normalize(d), 1e-6)) return "ex13.hint.not_across";
    return "ex13.hint.wrong";
}

void expect_normal(const Cylinder& s, const Vec3& p, const Vec3& expected, Where where, const std::string& which = {}) {
    const Vec3 got = s.get_normal(p);
    if (close(got, expected, 1e-9)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(s, p, got, expected, where),
               prefix +
                   tr("ex13.given", {{"c", show_vector(s.c)},
                                     {"a", show_vector(s.a)},
                                     {"r", show_number(s.r)},
                                     {"h0", show_number(s.h0)},
                                     {"h1", show_number(s.h1)},
                                     {"p", show_vector(p)}}) +
                   ": " + expected_got(show_vector(expected), show_vector(got)));
}

const Cylinder sheet_cylinder({5.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 1.0, 0.0, 2.0);

}  // namespace

TEST_SUITE("ex13") {
    TEST_CASE("ex13.implemented") {
        for (const Vec3& p : {Vec3{4, 0, 1}, Vec3{5, 0, 2}, Vec3{5, -1, 1}})
            if (!(sheet_cylinder.get_normal(p) == Vec3{0, 0, 0})) return;
        fail_check("ex13.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "Cylinder::get_normal"}, {"value", "(0, 0, 0)"}}));
    }

    TEST_CASE("ex13.side") {
        expect_normal(sheet_cylinder, {4, 0, 1}, {-1, 0, 0}, Where::side);
        expect_normal(sheet_cylinder, {5, 1, 0.5}, {0, 1, 0}, Where::side);
        expect_normal(sheet_cylinder, {5.6, -0.8, 1.9}, {0.6, -0.8, 0}, Where::side);
    }

    TEST_CASE("ex13.lids") {
        expect_normal(sheet_cylinder, {5.5, 0.5, 2}, {0, 0, 1}, Where::lid);
        expect_normal(sheet_cylinder, {4.4, 0.2, 0}, {0, 0, -1}, Where::lid);
        expect_normal(sheet_cylinder, {5, 0, 2}, {0, 0, 1}, Where::lid);  // the centre, on the axis
    }

    TEST_CASE("ex13.tilted") {
        // Axis along (0, 0.6, 0.8) through (1, 2, 3), radius 2, heights -1 to 4.
        const Cylinder s({1, 2, 3}, {0, 0.6, 0.8}, 2.0, -1.0, 4.0);
        expect_normal(s, Vec3{1, 2, 3} + 1.5 * Vec3{0, 0.6, 0.8} + 2.0 * Vec3{1, 0, 0}, {1, 0, 0}, Where::side);
        expect_normal(s, Vec3{1, 2, 3} + 2.0 * Vec3{0, 0.6, 0.8} + 2.0 * Vec3{0, 0.8, -0.6}, {0, 0.8, -0.6}, Where::side);
        expect_normal(s, Vec3{1, 2, 3} + 4.0 * Vec3{0, 0.6, 0.8} + 1.0 * Vec3{1, 0, 0}, {0, 0.6, 0.8}, Where::lid);
        expect_normal(s, Vec3{1, 2, 3} - 1.0 * Vec3{0, 0.6, 0.8}, {0, -0.6, -0.8}, Where::lid);
    }

    TEST_CASE("ex13.far_from_origin") {
        const Cylinder s({-40, 25, 10}, {1, 0, 0}, 1.5, 0.0, 3.0);
        expect_normal(s, {-39, 25, 8.5}, {0, 0, -1}, Where::side);
        expect_normal(s, {-37, 26, 10}, {1, 0, 0}, Where::lid);
    }

    TEST_CASE("ex13.random_side_points") {
        Random rng("ex13.random_side_points");
        const int count = 200;
        for (int k = 0; k < count; ++k) {
            const Cylinder s = random_cylinder(rng);
            const Vec3 u = rng.at_angle(s.a, 0.0);
            const double h = rng.uniform(s.h0 + 0.01 * (s.h1 - s.h0), s.h1 - 0.01 * (s.h1 - s.h0));
            expect_normal(s, s.c + h * s.a + s.r * u, u, Where::side, random_case(k, count));
        }
    }

    TEST_CASE("ex13.random_lid_points") {
        Random rng("ex13.random_lid_points");
        const int count = 200;
        for (int k = 0; k < count; ++k) {
            const Cylinder s = random_cylinder(rng);
            const bool top = rng.uniform(0.0, 1.0) < 0.5;
            const Vec3 p = s.c + (top ? s.h1 : s.h0) * s.a + s.r * rng.uniform(0.0, 0.99) * rng.at_angle(s.a, 0.0);
            expect_normal(s, p, top ? s.a : -s.a, Where::lid, random_case(k, count));
        }
    }
}

}  // namespace rt::grader
