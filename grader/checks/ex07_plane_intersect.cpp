// Exercise 7: Plane::intersect(v, w), the t > 0 at which the ray meets the
// plane n·x + d = 0 coming from the side n points to, or rt::inf.
#include <doctest/doctest.h>

#include <cmath>

#include "core/plane.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

// The signed distance of x from the plane, in units of |n|: > 0 on the side n points to.
double side(const Plane& plane, const Vec3& x) { return (dot(plane.n, x) + plane.d) / norm(plane.n); }

double scale_of(const Plane& plane, const Vec3& v, const Vec3& w) {
    return (std::fabs(side(plane, v)) + 1.0) / norm(w);
}

std::string_view diagnose(const Plane& plane, const Vec3& v, const Vec3& w, double got, double expected) {
    if (std::isnan(got)) return "ex07.hint.nan";
    const double nw = dot(plane.n, w);
    if (got < 0.0) return "ex07.hint.not_positive";
    if (got == 0.0) return side(plane, v) == 0.0 ? "ex07.hint.not_positive" : "ex07.hint.zero_for_miss";
    if (std::isinf(got)) return "ex07.hint.missed";
    if (nw == 0.0) return "ex07.hint.parallel";
    if (float_precision(got, expected)) return "common.hint.float";
    if (expected == inf && (side(plane, v) < 0.0 || nw > 0.0)) return "ex07.hint.wrong_side";
    // A solution that divided n by |n| but left d alone gets this:
    const double length = norm(plane.n);
    const double half_normalised = -(plane.d + dot(plane.n, v) / length) / (nw / length);
    if (std::fabs(got - half_normalised) <= 1e-6 * scale_of(plane, v, w)) return "ex07.hint.normalised_n_only";
    return "ex07.hint.wrong_t";
}

std::string given(const Plane& plane, const Vec3& v, const Vec3& w) {
    return tr("ex07.given",
              {{"n", show_vector(plane.n)}, {"d", show_number(plane.d)}, {"v", show_vector(v)}, {"w", show_vector(w)}});
}

void expect_t(const Plane& plane, const Vec3& v, const Vec3& w, double expected, const std::string& which = {}) {
    const double got = plane.intersect(v, w);
    if (same_t(got, expected, scale_of(plane, v, w))) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(plane, v, w, got, expected),
               prefix + given(plane, v, w) + ": " + expected_got(show_t(expected), show_t(got)));
}

const Plane floor_plane({0, 0, 1}, 1.0);  // z = -1, seen from above
constexpr int random_count = 200;

struct RandomRay {
    Plane plane;
    Vec3 v, w;
    double t;
};

// Built backwards from the point where the ray meets the plane.
RandomRay random_hit(Random& rng) {
    const Vec3 n = rng.log_uniform(0.1, 10.0) * rng.unit_vector();
    const Vec3 q = rng.in_cube(100.0);  // a point of the plane
    const Plane plane(n, -dot(n, q));
    Vec3 w = rng.log_uniform(0.1, 10.0) * rng.unit_vector();
    const double cosine = dot(n, w) / (norm(n) * norm(w));
    if (cosine > -0.1) w = w - (cosine + rng.uniform(0.1, 1.0)) * norm(w) * (n / norm(n));
    const Vec3 p = q + rng.uniform(-50.0, 50.0) * normalize(cross(n, rng.unit_vector()));
    const double t = rng.log_uniform(0.01, 100.0) / norm(w);
    return {plane, p - t * w, w, t};
}

}  // namespace

TEST_SUITE("ex07") {
    TEST_CASE("ex07.implemented") {
        // The stub says "no hit" to everything; a ray below the plane running
        // away from it shows a lost minus sign too.
        for (const Vec3& w : {Vec3{0, 0, -1}, Vec3{1, 0, -2}, Vec3{0, 1, -1}})
            if (floor_plane.intersect({0, 0, 2}, w) != inf) return;
        if (floor_plane.intersect({0, 0, -5}, {0, 0, -1}) != inf) return;
        fail_check("ex07.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "Plane::intersect"}, {"value", "rt::inf"}}));
    }

    TEST_CASE("ex07.from_above") {
        expect_t(floor_plane, {0, 0, 2}, {0, 0, -1}, 3.0);
        expect_t(floor_plane, {0, 0, 2}, {1, 0, -2}, 1.5);
        expect_t(floor_plane, {5, -3, 0}, {0, 0.5, -0.25}, 4.0);
    }

    TEST_CASE("ex07.long_normal") {
        // n need not have length 1: (0, 0, 5)·x + 5 = 0 is the plane z = -1 again.
        expect_t(Plane({0, 0, 5}, 5.0), {0, 0, 2}, {0, 0, -1}, 3.0);
        expect_t(Plane({0, -3, -4}, 10.0), {0, 0, 0}, {0, 0.6, 0.8}, 2.0);
    }

    TEST_CASE("ex07.from_behind") {
        expect_t(floor_plane, {0, 0, -5}, {0, 0, 1}, inf);
        expect_t(floor_plane, {1, 2, -3}, {0.5, 0, 1}, inf);
        expect_t(Plane({0, 3, 4}, -10.0), {0, 0, 0}, {0, 0.6, 0.8}, inf);  // n of length 5, from the far side
    }

    TEST_CASE("ex07.parallel") {
        expect_t(floor_plane, {0, 0, 2}, {1, 0, 0}, inf);
        expect_t(floor_plane, {0, 0, -1}, {0, 1, 0}, inf);  // in the plane itself
        expect_t(floor_plane, {0, 0, -3}, {1, 1, 0}, inf);
    }

    TEST_CASE("ex07.away") {
        expect_t(floor_plane, {0, 0, 2}, {0, 0, 1}, inf);     // above, going up
        expect_t(floor_plane, {0, 0, -5}, {0, 0, -1}, inf);   // below, going down
        expect_t(floor_plane, {0, 0, 2}, {3, 1, 0.1}, inf);
    }

    TEST_CASE("ex07.on_plane") {
        // Starting on the plane (like a reflected ray): t = 0 does not count.
        expect_t(floor_plane, {0, 0, -1}, {0, 0, -1}, inf);
        expect_t(floor_plane, {2, 3, -1}, {0, 0, 1}, inf);
    }

    TEST_CASE("ex07.random_hits") {
        Random rng("ex07.random_hits");
        for (int k = 0; k < random_count; ++k) {
            const RandomRay ray = random_hit(rng);
            expect_t(ray.plane, ray.v, ray.w, ray.t, random_case(k, random_count));
        }
    }

    TEST_CASE("ex07.random_away") {
        Random rng("ex07.random_away");
        for (int k = 0; k < random_count; ++k) {
            const RandomRay ray = random_hit(rng);  // turned round: the plane lies behind v
            expect_t(ray.plane, ray.v, -ray.w, inf, random_case(k, random_count));
        }
    }

    TEST_CASE("ex07.random_from_behind") {
        Random rng("ex07.random_from_behind");
        for (int k = 0; k < random_count; ++k) {
            // The same rays seen from the other side: the plane with -n, -d.
            const RandomRay ray = random_hit(rng);
            expect_t(Plane(-ray.plane.n, -ray.plane.d), ray.v, ray.w, inf, random_case(k, random_count));
        }
    }
}

}  // namespace rt::grader
