// Exercise 19: Transformed::get_normal(p), the normal mapped back into the
// scene: n = (A⁻¹)ᵀ n' / |(A⁻¹)ᵀ n'|, where n' is the shape's own normal at
// the mapped point A⁻¹ (p - b).
//
// The mapped shapes are planes (their normal is given code) and boxes (their
// normal is exercise 8: these checks wait for it where it does not pass).
// For a pure turn, (A⁻¹)ᵀ = A, so A n' is right there too; the stretched and
// sheared maps tell the right formula from A n'.
#include <doctest/doctest.h>

#include <cmath>

#include "core/box.h"
#include "core/plane.h"
#include "core/scene_object.h"
#include "core/transformed.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

// The shape's own normal at q, computed here: a plane's n/|n|, a box's nearest face.
struct Shape {
    bool is_box = false;
    Vec3 lower, upper;  // a box
    Vec3 n;             // a plane n·x + d = 0
    double d = 0.0;

    SceneObject object() const { return is_box ? SceneObject(Box(lower, upper)) : SceneObject(Plane(n, d)); }
    Vec3 normal_at(const Vec3& q) const {
        if (!is_box) return normalize(n);
        int axis = 0;
        double side = -1.0, nearest = inf;
        for (int i = 0; i < 3; ++i) {
            if (std::fabs(q[i] - lower[i]) < nearest) nearest = std::fabs(q[i] - lower[i]), axis = i, side = -1.0;
            if (std::fabs(upper[i] - q[i]) < nearest) nearest = std::fabs(upper[i] - q[i]), axis = i, side = 1.0;
        }
        Vec3 normal{0, 0, 0};
        normal[axis] = side;
        return normal;
    }
};

Vec3 unit_or_zero(const Vec3& a) { return norm(a) > 0.0 ? a / norm(a) : a; }

std::string_view diagnose(const Shape& s, const Transformed& t, const Vec3& p, const Vec3& got, const Vec3& expected) {
    if (!is_finite(got)) return "ex19.hint.nan";
    if (got == Vec3{0, 0, 0}) return "ex19.hint.zero";
    if (close(got, -expected, 1e-6)) return "ex19.hint.inward";
    const Vec3 unit = got / norm(got);
    if (close(unit, expected, 1e-6)) return "ex19.hint.not_normalised";
    const Vec3 own = s.normal_at(t.A_inv * (p - t.b));
    if (close(unit, unit_or_zero(t.A * own), 1e-6)) return "ex19.hint.used_A";
    if (close(unit, unit_or_zero(t.A_inv * own), 1e-6)) return "ex19.hint.no_transpose";
    if (close(unit, unit_or_zero(transpose(t.A) * own), 1e-6)) return "ex19.hint.transpose_of_A";
    if (close(unit, own, 1e-6)) return "ex19.hint.not_mapped_back";
    // The shape asked at p itself, not at the mapped point.
    const Vec3 at_p = transpose(t.A_inv) * s.normal_at(p);
    if (s.is_box && close(unit, unit_or_zero(at_p), 1e-6)) return "ex19.hint.point_not_mapped";
    return "ex19.hint.wrong";
}

// p_own is the point in the shape's own coordinates: on its surface.
void expect_normal(const Shape& s, const Mat3& A, const Vec3& b, const Vec3& p_own, const std::string& which = {}) {
    const Transformed t(s.object(), A, b);
    const Vec3 p = A * p_own + b;
    const Vec3 expected = normalize(transpose(t.A_inv) * s.normal_at(p_own));
    const Vec3 got = t.get_normal(p);
    if (close(got, expected, 1e-9)) return;
    const std::string shape = s.is_box ? tr("ex19.box", {{"lower", show_vector(s.lower)}, {"upper", show_vector(s.upper)}})
                                       : tr("ex19.plane", {{"n", show_vector(s.n)}, {"d", show_number(s.d)}});
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(s, t, p, got, expected),
               prefix + tr("ex19.given", {{"shape", shape}, {"A", show_matrix(A)}, {"b", show_vector(b)}, {"p", show_vector(p)}}) +
                   ": " + expected_got(show_vector(expected), show_vector(got)));
}

Shape plane(const Vec3& n, double d) { return {false, {}, {}, n, d}; }
Shape box(const Vec3& lower, const Vec3& upper) { return {true, lower, upper, {}, 0.0}; }

// A point of the box's surface, away from its edges.
Vec3 on_box(Random& rng, const Shape& s) {
    Vec3 q{rng.uniform(0.1, 0.9), rng.uniform(0.1, 0.9), rng.uniform(0.1, 0.9)};
    const int axis = int(rng.uniform(0.0, 3.0)) % 3;
    q[axis] = rng.uniform(0.0, 1.0) < 0.5 ? 0.0 : 1.0;
    Vec3 p;
    for (int i = 0; i < 3; ++i) p[i] = s.lower[i] + q[i] * (s.upper[i] - s.lower[i]);
    return p;
}

}  // namespace

TEST_SUITE("ex19") {
    TEST_CASE("ex19.implemented") {
        const Transformed t(Plane({0, 0, 1}, 0.0), Mat3::scaling(1, 1, 2), {5, 0, 1});
        for (const Vec3& p : {Vec3{5, 0, 1}, Vec3{6, 1, 1}, Vec3{4, -2, 1}})
            if (!(t.get_normal(p) == Vec3{0, 0, 0})) return;
        fail_check("ex19.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "Transformed::get_normal"}, {"value", "(0, 0, 0)"}}));
    }

    TEST_CASE("ex19.stretched_plane") {
        // The plane x + z = 0, stretched along x by 2: its points (2x, y, z)
        // satisfy x/2 + z = 0, normal (1/2, 0, 1) (not A n = (2, 0, 1)).
        expect_normal(plane({1, 0, 1}, 0.0), Mat3::scaling(2, 1, 1), {0, 0, 0}, {0, 0, 0});
        expect_normal(plane({0, 1, 1}, -1.0), Mat3::scaling(1, 3, 0.5), {1, 2, 3}, {0, 0.5, 0.5});
    }

    TEST_CASE("ex19.turned_box") {
        // A turn keeps angles: here (A⁻¹)ᵀ = A, and A n' is right too.
        const Shape cube = box({-1, -1, -1}, {1, 1, 1});
        const Mat3 turn = Mat3::rotation({0, 0, 1}, pi / 6.0);
        expect_normal(cube, turn, {5, 0, 1}, {1, 0.3, 0.2});
        expect_normal(cube, turn, {5, 0, 1}, {0.4, -1, -0.5});
        expect_normal(cube, turn, {5, 0, 1}, {0.1, 0.2, 1});
    }

    TEST_CASE("ex19.sheared_box") {
        const Shape cube = box({0, 0, 0}, {1, 1, 1});
        const Mat3 spat = Mat3::columns({1.2, 0.2, 0}, {0.4, 0.9, 0}, {0.3, 0.3, 1.1});
        expect_normal(cube, spat, {6, -2.2, 0}, {0, 0.5, 0.5});
        expect_normal(cube, spat, {6, -2.2, 0}, {0.5, 1, 0.5});
        expect_normal(cube, spat, {6, -2.2, 0}, {0.3, 0.6, 1});
    }

    TEST_CASE("ex19.moved_far") {
        // Far from the origin, the shape must be asked at the mapped point A⁻¹ (p - b), not at p.
        const Shape block = box({0, 0, 0}, {1, 2, 3});
        expect_normal(block, Mat3::scaling(2, 1, 1), {40, -25, 10}, {0.5, 2, 1.5});
        expect_normal(block, Mat3::scaling(2, 1, 1), {40, -25, 10}, {1, 1, 1.5});
    }

    TEST_CASE("ex19.random_planes") {
        Random rng("ex19.random_planes");
        const int count = 200;
        for (int k = 0; k < count; ++k) {
            const Vec3 n = rng.log_uniform(0.1, 10.0) * rng.unit_vector();
            const Shape s = plane(n, rng.uniform(-10.0, 10.0));
            // A point of the plane: the foot of the perpendicular from the origin, moved along it.
            Vec3 along = rng.unit_vector();
            along = along - dot(along, n) / dot(n, n) * n;
            const Vec3 p_own = (-s.d / dot(n, n)) * n + rng.uniform(-5.0, 5.0) * along;
            expect_normal(s, random_map(rng, 0.8), rng.in_cube(50.0), p_own, random_case(k, count));
        }
    }

    TEST_CASE("ex19.random_boxes") {
        Random rng("ex19.random_boxes");
        const int count = 200;
        for (int k = 0; k < count; ++k) {
            const Vec3 lower = rng.in_cube(10.0);
            const Shape s = box(lower, lower + Vec3{rng.log_uniform(0.1, 10.0), rng.log_uniform(0.1, 10.0), rng.log_uniform(0.1, 10.0)});
            expect_normal(s, random_map(rng, 0.8), rng.in_cube(50.0), on_box(rng, s), random_case(k, count));
        }
    }
}

}  // namespace rt::grader
