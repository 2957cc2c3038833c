// Exercise 16: Cone::get_normal(p), the outward unit normal at the point p
// of the cone's surface: on the base +a; on the side it is tilted away from
// the axis by the cone's angle, cos(angle) u - sin(angle) a with u the unit
// vector from the axis towards p.
#include <doctest/doctest.h>

#include <cmath>

#include "core/cone.h"
#include "grader/checks/check_support.h"
#include "grader/checks/random_solids.h"

namespace rt::grader {
namespace {

enum class Where { side, base };

std::string_view diagnose(const Cone& s, const Vec3& p, const Vec3& got, const Vec3& expected, Where where) {
    if (!is_finite(got)) return "ex16.hint.nan";
    if (got == Vec3{0, 0, 0}) return "ex16.hint.zero";
    if (close(got, -expected, 1e-6)) return "ex16.hint.inward";
    const double length = norm(got);
    const Vec3 unit = got / length;
    if (close(unit, expected, 1e-6)) return "ex16.hint.not_normalised";
    if (close(unit, -expected, 1e-6)) return "ex16.hint.inward";
    const Vec3 d = p - s.apex;
    const Vec3 across = d - dot(d, s.a) * s.a;
    if (norm(across) > 0.0) {
        const Vec3 u = normalize(across);
        // On the base, any normal that leans away from the axis is a side's normal.
        if (where == Where::base && dot(unit, u) > 1e-3) return "ex16.hint.base";
        if (where == Where::side && close(unit, u, 1e-6)) return "ex16.hint.not_tilted";
        if (where == Where::side && close(unit, std::cos(s.angle) * u + std::sin(s.angle) * s.a, 1e-6))
            return "ex16.hint.tilted_wrong_way";
        if (where == Where::side && close(unit, std::sin(s.angle) * u - std::cos(s.angle) * s.a, 1e-6))
            return "ex16.hint.sin_cos";
    }
    if (where == Where::side && close(unit, s.a, 1e-6)) return "ex16.hint.base_test";
    return "ex16.hint.wrong";
}

void expect_normal(const Cone& s, const Vec3& p, const Vec3& expected, Where where, const std::string& which = {}) {
    const Vec3 got = s.get_normal(p);
    if (close(got, expected, 1e-9)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(s, p, got, expected, where),
               prefix +
                   tr("ex16.given", {{"apex", show_vector(s.apex)},
                                     {"a", show_vector(s.a)},
                                     {"angle", show_number(s.angle)},
                                     {"height", show_number(s.height)},
                                     {"p", show_vector(p)}}) +
                   ": " + expected_got(show_vector(expected), show_vector(got)));
}

// The cone of the sheet: tip at (5, 0, 2), axis down, 45°, standing on z = 0.
const Cone sheet_cone({5.0, 0.0, 2.0}, {0.0, 0.0, -1.0}, 0.25 * pi, 2.0);

}  // namespace

TEST_SUITE("ex16") {
    TEST_CASE("ex16.implemented") {
        for (const Vec3& p : {Vec3{4, 0, 1}, Vec3{5, 0, 0}, Vec3{5, -1, 1}})
            if (!(sheet_cone.get_normal(p) == Vec3{0, 0, 0})) return;
        fail_check("ex16.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "Cone::get_normal"}, {"value", "(0, 0, 0)"}}));
    }

    TEST_CASE("ex16.side") {
        const double k = std::sqrt(0.5);
        expect_normal(sheet_cone, {4, 0, 1}, {-k, 0, k}, Where::side);
        expect_normal(sheet_cone, {5, 1.5, 0.5}, {0, k, k}, Where::side);
        expect_normal(sheet_cone, {5.6, -0.8, 1}, {0.6 * k, -0.8 * k, k}, Where::side);
    }

    TEST_CASE("ex16.base") {
        expect_normal(sheet_cone, {6, 0.5, 0}, {0, 0, -1}, Where::base);
        expect_normal(sheet_cone, {4.2, -1.1, 0}, {0, 0, -1}, Where::base);
        expect_normal(sheet_cone, {5, 0, 0}, {0, 0, -1}, Where::base);  // the centre, on the axis
    }

    TEST_CASE("ex16.other_angles") {
        // Tip at the origin, axis along x, 30°: the side normal is (-1/2, √3/2 u).
        const Cone s({0, 0, 0}, {1, 0, 0}, pi / 6.0, 4.0);
        const double h = std::sqrt(3.0) / 2.0;
        expect_normal(s, {3, std::sqrt(3.0), 0}, {-0.5, h, 0}, Where::side);
        expect_normal(s, {1.5, 0, -std::sqrt(0.75)}, {-0.5, 0, -h}, Where::side);
        expect_normal(s, {4, 1, 1}, {1, 0, 0}, Where::base);
    }

    TEST_CASE("ex16.random_side_points") {
        Random rng("ex16.random_side_points");
        const int count = 200;
        for (int k = 0; k < count; ++k) {
            const Cone s = random_cone(rng);
            const Vec3 u = rng.at_angle(s.a, 0.0);
            const double h = rng.uniform(0.05, 0.98) * s.height;
            const Vec3 p = s.apex + h * s.a + h * std::tan(s.angle) * u;
            expect_normal(s, p, std::cos(s.angle) * u - std::sin(s.angle) * s.a, Where::side, random_case(k, count));
        }
    }

    TEST_CASE("ex16.random_base_points") {
        Random rng("ex16.random_base_points");
        const int count = 200;
        for (int k = 0; k < count; ++k) {
            const Cone s = random_cone(rng);
            const Vec3 p = s.apex + s.height * s.a + s.base_radius() * rng.uniform(0.0, 0.98) * rng.at_angle(s.a, 0.0);
            expect_normal(s, p, s.a, Where::base, random_case(k, count));
        }
    }
}

}  // namespace rt::grader
