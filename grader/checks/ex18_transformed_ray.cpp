// Exercise 18: Transformed::intersect(v, w), the ray mapped into the shape's
// own coordinates: the shape answers for v' = A⁻¹ (v - b), w' = A⁻¹ w, and
// its t is the answer.
//
// The mapped shapes here are boxes, whose intersect() is given code (not an
// exercise), so that this exercise is judged on its own. The checks know
// the right t from their own slab test; diagnose() tries the classic
// mistakes with it: the direction shifted by b too, A instead of A⁻¹, b
// forgotten or added, the mapped direction made a unit vector.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/box.h"
#include "core/scene_object.h"
#include "core/transformed.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

// The entry into the box lower..upper (the slab test of sheet 6), or inf.
double slab(const Vec3& lower, const Vec3& upper, const Vec3& v, const Vec3& w) {
    double enter = -inf, leave = inf;
    for (int i = 0; i < 3; ++i) {
        if (w[i] == 0.0) {
            if (!(lower[i] < v[i] && v[i] < upper[i])) return inf;
            continue;
        }
        const double p = (lower[i] - v[i]) / w[i], q = (upper[i] - v[i]) / w[i];
        enter = std::max(enter, std::min(p, q));
        leave = std::min(leave, std::max(p, q));
    }
    return enter <= leave && enter > 0.0 ? enter : inf;
}

struct MappedBox {
    Vec3 lower, upper;  // the box in its own coordinates
    Mat3 A;
    Vec3 b;
    Transformed object() const { return Transformed(Box(lower, upper), A, b); }
};

double scale_of(const MappedBox& m, const Vec3& v, const Vec3& w) {
    return (norm(v - m.b) + norm(m.upper - m.lower) * (1.0 + norm(m.A.row[0]) + norm(m.A.row[1]) + norm(m.A.row[2]))) /
           norm(w);
}

std::string_view diagnose(const MappedBox& m, const Transformed& t, const Vec3& v, const Vec3& w, double got,
                          double expected) {
    if (std::isnan(got)) return "ex18.hint.nan";
    if (got <= 0.0) return "ex18.hint.not_positive";
    const double scale = scale_of(m, v, w);
    auto near = [&](double a, double b) { return a == b || std::fabs(a - b) <= 1e-6 * scale; };
    // A mistake is named only if it gives exactly this answer, the right
    // formula does not, and no other mistake does too.
    const Mat3& M = t.A_inv;
    if (expected != inf && float_precision(got, expected)) return "common.hint.float";
    const Vec3 w_own = M * w;
    const Vec3 w_unit = norm(w_own) > 0.0 ? w_own / norm(w_own) : w_own;
    struct Mistake {
        std::string_view hint;
        double t;
    };
    const Mistake mistakes[] = {
        {"ex18.hint.shifted_direction", slab(m.lower, m.upper, M * (v - m.b), M * (w - m.b))},
        {"ex18.hint.used_A", slab(m.lower, m.upper, m.A * (v - m.b), m.A * w)},
        {"ex18.hint.used_A", slab(m.lower, m.upper, m.A * v + m.b, m.A * w)},
        {"ex18.hint.forgot_b", slab(m.lower, m.upper, M * v, M * w)},
        {"ex18.hint.sign_of_b", slab(m.lower, m.upper, M * (v + m.b), M * w)},
        {"ex18.hint.order", slab(m.lower, m.upper, M * v - m.b, M * w)},
        {"ex18.hint.normalised_direction", slab(m.lower, m.upper, M * (v - m.b), w_unit)},
        {"ex18.hint.transposed", slab(m.lower, m.upper, transpose(M) * (v - m.b), transpose(M) * w)},
    };
    std::string_view found;
    int matches = 0;
    for (const Mistake& k : mistakes) {
        if (!near(got, k.t) || near(k.t, expected)) continue;
        if (k.hint != found) ++matches;
        found = k.hint;
    }
    if (matches == 1) return found;
    if (std::isinf(got)) return "ex18.hint.missed";
    return "ex18.hint.wrong_t";
}

void expect_t(const MappedBox& m, const Vec3& v, const Vec3& w, const std::string& which = {}) {
    const Transformed t = m.object();
    // What is right, from the map's inverse and the check's own slab test.
    const double expected = slab(m.lower, m.upper, t.A_inv * (v - m.b), t.A_inv * w);
    const double got = t.intersect(v, w);
    if (same_t(got, expected, scale_of(m, v, w))) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(m, t, v, w, got, expected),
               prefix +
                   tr("ex18.given", {{"lower", show_vector(m.lower)},
                                     {"upper", show_vector(m.upper)},
                                     {"A", show_matrix(m.A)},
                                     {"b", show_vector(m.b)},
                                     {"v", show_vector(v)},
                                     {"w", show_vector(w)}}) +
                   ": " + expected_got(show_t(expected), show_t(got)));
}

const Vec3 camera{-1.0, 0.0, 1.0};
const Vec3 corner{-1.0, -1.0, -1.0}, opposite{1.0, 1.0, 1.0};

}  // namespace

TEST_SUITE("ex18") {
    TEST_CASE("ex18.implemented") {
        // The cube [-1, 1]³ stretched along x to [-2, 2] and moved to (5, 0, 1),
        // and moved only a little: rays that most wrong solutions hit somewhere too.
        const Transformed t(Box(corner, opposite), Mat3::scaling(2, 1, 1), {5, 0, 1});
        for (const Vec3& w : {Vec3{1, 0, 0}, Vec3{1, 0.05, 0.02}, Vec3{10, 0, 0}})
            if (t.intersect(camera, w) != inf) return;
        const Transformed near_origin(Box(corner, opposite), Mat3{}, {0.5, 0, 0});
        if (near_origin.intersect({-5, 0, 0}, {1, 0, 0}) != inf) return;
        fail_check("ex18.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "Transformed::intersect"}, {"value", "rt::inf"}}));
    }

    TEST_CASE("ex18.moved") {
        // A = identity: only the shift b. First a small one, which the ray
        // meets in a different place when b is forgotten or added.
        const MappedBox close{corner, opposite, Mat3{}, {0.5, 0, 0}};
        expect_t(close, {-5, 0, 0}, {1, 0, 0});    // in at x = -0.5: t = 4.5
        expect_t(close, {0.5, -4, 0.2}, {0, 2, 0});
        const MappedBox m{corner, opposite, Mat3{}, {5, 0, 1}};
        expect_t(m, camera, {10, 0, 0});  // a long w: the same point at t = 0.5
        expect_t(m, camera, {1, 0, 0});  // in at x = 4: t = 5
        expect_t(m, camera, {2, 0, 0});
        expect_t(m, {5, 0, 8}, {0, 0, -1});
    }

    TEST_CASE("ex18.stretched") {
        const MappedBox m{corner, opposite, Mat3::scaling(2, 1, 0.5), {5, 0, 1}};
        expect_t(m, camera, {1, 0, 0});  // in at x = 3: t = 4
        expect_t(m, {5, 0, 8}, {0, 0, -1});
        expect_t(m, {5, -4, 1.2}, {0, 1, 0});
    }

    TEST_CASE("ex18.turned") {
        const MappedBox m{corner, opposite, Mat3::rotation({0, 0, 1}, pi / 4.0), {5, 0, 1}};
        expect_t(m, camera, {1, 0, 0});  // the turned cube's edge points at the camera: in at x = 5 - √2
        expect_t(m, {5, -5, 1}, {0, 1, 0});
        expect_t(m, {5, 0, 5}, {0.1, 0, -1});
    }

    TEST_CASE("ex18.sheared") {
        // The unit cube [0, 1]³ spanned into a parallelepiped by the columns of A.
        const MappedBox m{{0, 0, 0}, {1, 1, 1}, Mat3::columns({1.2, 0.2, 0}, {0.4, 0.9, 0}, {0.3, 0.3, 1.1}), {4, -0.5, 0}};
        expect_t(m, camera, {1, 0, 0});
        expect_t(m, {4.5, 0, 5}, {0, 0, -1});
        expect_t(m, {-2, -3, 2}, {1, 0.6, -0.3});
    }

    TEST_CASE("ex18.miss_and_behind") {
        const MappedBox m{corner, opposite, Mat3::scaling(2, 1, 1), {5, 0, 1}};
        expect_t(m, camera, {0, 1, 0});
        expect_t(m, camera, {-1, 0, 0});
        expect_t(m, {5, 0, 1}, {1, 0, 0});  // from inside: no entry
        expect_t(m, {5, 0, 3}, {1, 0, 0});  // above it
    }

    TEST_CASE("ex18.random_rays") {
        Random rng("ex18.random_rays");
        const int count = 200;
        for (int k = 0; k < count; ++k) {
            const MappedBox m{corner, opposite, random_map(rng, 0.5), rng.in_cube(50.0)};
            // Towards a random point of the mapped box, from outside it.
            const Vec3 target = m.A * Vec3{rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9)} + m.b;
            const Vec3 w = rng.log_uniform(0.1, 10.0) * rng.unit_vector();
            const Vec3 v = target - rng.log_uniform(5.0, 50.0) * w / norm(w) * 4.0;
            expect_t(m, v, w, random_case(k, count));
        }
    }

    TEST_CASE("ex18.random_far_and_small") {
        Random rng("ex18.random_far_and_small");
        const int count = 100;
        for (int k = 0; k < count; ++k) {
            const double size = rng.log_uniform(1e-3, 1e3);
            const MappedBox m{size * corner, size * opposite, random_map(rng, 0.5), rng.in_cube(1e4)};
            const Vec3 target = m.A * (0.5 * size * Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}) + m.b;
            const Vec3 w = rng.unit_vector();
            expect_t(m, target - rng.log_uniform(5.0, 50.0) * size * w, w, random_case(k, count));
        }
    }
}

}  // namespace rt::grader
