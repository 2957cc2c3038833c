// Exercise 8: Box::get_normal(p), the outward unit normal of the face the
// point p lies on. Computed hit points lie on a face only up to rounding:
// a tiny bit inside or outside the box.
#include <doctest/doctest.h>

#include <cmath>

#include "core/box.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

Vec3 axis(int k, double sign) {
    Vec3 a{0, 0, 0};
    a[k] = sign;
    return a;
}

// The face a solution that compares p - centre without dividing by the
// edge lengths would choose.
Vec3 unscaled_choice(const Box& box, const Vec3& p) {
    const Vec3 q = p - 0.5 * (box.lower + box.upper);
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::fabs(q[i]) > std::fabs(q[k])) k = i;
    return axis(k, q[k] > 0 ? 1.0 : -1.0);
}

std::string_view diagnose(const Box& box, const Vec3& p, const Vec3& got, const Vec3& expected) {
    if (!is_finite(got)) return "ex08.hint.nan";
    if (got == Vec3{0, 0, 0}) {
        // The fallback of a solution that compares coordinates with == only.
        const bool exactly_on_face = p.x == box.lower.x || p.x == box.upper.x || p.y == box.lower.y ||
                                     p.y == box.upper.y || p.z == box.lower.z || p.z == box.upper.z;
        return exactly_on_face ? "ex08.hint.no_face" : "ex08.hint.exact_comparison";
    }
    if (close(got, -expected, 1e-9)) return "ex08.hint.inward";
    const Vec3 unscaled = unscaled_choice(box, p);
    if (!(unscaled == expected) && close(got, unscaled, 1e-9)) return "ex08.hint.not_scaled";
    const double length = norm(got);
    if (std::fabs(length - 1.0) > 1e-9) return close(got / length, expected, 1e-9) ? "ex08.hint.not_unit" : "ex08.hint.not_axis";
    return "ex08.hint.wrong_face";
}

void expect_normal(const Box& box, const Vec3& p, const Vec3& expected, const std::string& which = {}) {
    const Vec3 got = box.get_normal(p);
    if (close(got, expected, 1e-12)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(box, p, got, expected),
               prefix + tr("ex08.given", {{"lower", show_vector(box.lower)}, {"upper", show_vector(box.upper)},
                                          {"p", show_vector(p)}}) +
                   ": " + expected_got(show_vector(expected), show_vector(got)));
}

// The point of face (k, sign) at the fractions (a, b) of the two other
// edges, pushed off the face by `offset` (a length).
Vec3 on_face(const Box& box, int k, double sign, double a, double b, double offset = 0.0) {
    const Vec3 size = box.upper - box.lower;
    Vec3 p;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    p[i] = box.lower[i] + a * size[i];
    p[j] = box.lower[j] + b * size[j];
    p[k] = (sign > 0 ? box.upper[k] : box.lower[k]) + offset;
    return p;
}

const Box flat_box({0, 0, 0}, {2, 1, 0.5});  // three different edge lengths

}  // namespace

TEST_SUITE("ex08") {
    TEST_CASE("ex08.implemented") {
        for (const Vec3& p : {Vec3{2, 0.5, 0.25}, Vec3{1, 1, 0.25}, Vec3{1, 0.5, 0.5}})
            if (!(flat_box.get_normal(p) == Vec3{0, 0, 0})) return;
        fail_check("ex08.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "Box::get_normal"}, {"value", "(0, 0, 0)"}}));
    }

    TEST_CASE("ex08.six_faces") {
        for (int k = 0; k < 3; ++k)
            for (double sign : {-1.0, 1.0}) expect_normal(flat_box, on_face(flat_box, k, sign, 0.5, 0.5), axis(k, sign));
    }

    TEST_CASE("ex08.long_box") {
        // On a long box, a point of a side face can be further from the
        // centre along the box than across it.
        const Box beam({-1, -3, 0}, {9, -2, 1});
        expect_normal(beam, {8, -2, 0.5}, {0, 1, 0});
        expect_normal(beam, {-0.5, -2.5, 1}, {0, 0, 1});
        expect_normal(beam, {7.5, -3, 0.2}, {0, -1, 0});
        expect_normal(beam, {9, -2.5, 0.5}, {1, 0, 0});
    }

    TEST_CASE("ex08.near_edges") {
        // A thousandth of the edge from an edge or a corner: still that face.
        for (int k = 0; k < 3; ++k)
            for (double sign : {-1.0, 1.0})
                for (double a : {0.001, 0.999})
                    for (double b : {0.001, 0.5, 0.999})
                        expect_normal(flat_box, on_face(flat_box, k, sign, a, b), axis(k, sign));
    }

    TEST_CASE("ex08.rounded_points") {
        // Points a tiny bit off the face, as computed hit points are.
        for (int k = 0; k < 3; ++k)
            for (double sign : {-1.0, 1.0})
                for (double offset : {-1e-13, 1e-13})
                    expect_normal(flat_box, on_face(flat_box, k, sign, 0.3, 0.6, offset), axis(k, sign));
    }

    TEST_CASE("ex08.random_points") {
        Random rng("ex08.random_points");
        const int count = 300;
        for (int k = 0; k < count; ++k) {
            const Vec3 lower = rng.in_cube(100.0);
            const Vec3 size{rng.log_uniform(1e-2, 1e2), rng.log_uniform(1e-2, 1e2), rng.log_uniform(1e-2, 1e2)};
            const Box box(lower, lower + size);
            const int face = int(rng.next() % 3);
            const double sign = rng.next() % 2 ? 1.0 : -1.0;
            // Off the face by a few units in the last place, as after rounding.
            const double rounding = 1e-14 * (norm(lower) + norm(size));
            const Vec3 p = on_face(box, face, sign, rng.uniform(0.01, 0.99), rng.uniform(0.01, 0.99),
                                   rng.uniform(-rounding, rounding));
            expect_normal(box, p, axis(face, sign), random_case(k, count));
        }
    }
}

}  // namespace rt::grader
