// Exercise 12: Cylinder::intersect(v, w), the smallest t > 0 at which the
// ray v + t*w enters the cylinder (through its side or a lid), or rt::inf.
//
// The checks look at the answers, not at the formula. The rays with a known
// answer are built backwards from the point where they enter, so every kind
// of entry is checked on its own: through the side, through a lid, rays that
// pass beyond the ends, rays from inside. When an answer is wrong, diagnose()
// recomputes what the classic mistakes give and names the one that fits.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/cylinder.h"
#include "grader/checks/check_support.h"
#include "grader/checks/random_solids.h"

namespace rt::grader {
namespace {

// What kind of ray a check sends: it decides which mistake a wrong answer shows.
enum class Kind { side, lid, beyond_ends, inside, other };

struct Roots {
    bool real = false;
    double t0 = 0.0, t1 = 0.0;
};

// The roots of a t² + 2 h t + c = 0, without cancellation.
Roots quadratic(double a, double h, double c) {
    if (!(a > 0.0)) return {};
    const double quarter = h * h - a * c;
    if (quarter < 0.0) return {};
    const double q = -(h + std::copysign(std::sqrt(quarter), h));
    if (q == 0.0) return {true, 0.0, 0.0};
    double t0 = q / a, t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    return {true, t0, t1};
}

Vec3 across(const Cylinder& s, const Vec3& x) { return x - dot(x, s.a) * s.a; }

// Where the line meets the infinite cylinder (the side without the height
// test), and where it meets the sphere |x - c| = r, which is what a solution
// gets that forgot to take away the parts along the axis.
Roots side_roots(const Cylinder& s, const Vec3& v, const Vec3& w) {
    const Vec3 d = across(s, v - s.c), e = across(s, w);
    return quadratic(dot(e, e), dot(d, e), dot(d, d) - s.r * s.r);
}
Roots unprojected_roots(const Cylinder& s, const Vec3& v, const Vec3& w) {
    const Vec3 d = v - s.c;
    return quadratic(dot(w, w), dot(d, w), dot(d, d) - s.r * s.r);
}

double height(const Cylinder& s, const Vec3& x) { return dot(x - s.c, s.a); }

double scale_of(const Cylinder& s, const Vec3& v, const Vec3& w) {
    return (norm(v - s.c) + s.r + std::max(std::fabs(s.h0), std::fabs(s.h1))) / norm(w);
}

std::string_view diagnose(const Cylinder& s, const Vec3& v, const Vec3& w, double got, double expected, Kind kind) {
    if (std::isnan(got)) return "ex12.hint.nan";
    if (got < 0.0) return "ex12.hint.not_positive";
    if (got == 0.0) return "ex12.hint.zero_for_miss";
    const double scale = scale_of(s, v, w);
    auto near = [&](double a, double b) { return std::fabs(a - b) <= 1e-6 * scale; };
    if (std::isinf(got)) return kind == Kind::lid ? "ex12.hint.lids" : "ex12.hint.missed";
    if (expected != inf && float_precision(got, expected)) return "common.hint.float";
    if (expected == inf && got < 1e-6 * scale) return "ex12.hint.self_hit";
    if (kind == Kind::inside) return "ex12.hint.inside";
    const Roots side = side_roots(s, v, w);
    if (side.real && (near(got, side.t0) || near(got, side.t1))) {
        const double h = height(s, v + got * w);
        if (h < s.h0 - 1e-9 * scale || h > s.h1 + 1e-9 * scale) return "ex12.hint.height";
        if (kind == Kind::lid) return "ex12.hint.lids";
        if (near(got, side.t1) && !near(side.t0, side.t1)) return "ex12.hint.far_root";
    }
    const Roots unprojected = unprojected_roots(s, v, w);
    if (unprojected.real && (near(got, unprojected.t0) || near(got, unprojected.t1))) return "ex12.hint.not_across";
    if (kind == Kind::beyond_ends) return "ex12.hint.height";
    return "ex12.hint.wrong_t";
}

std::string given(const Cylinder& s, const Vec3& v, const Vec3& w) {
    return tr("ex12.given", {{"c", show_vector(s.c)},
                             {"a", show_vector(s.a)},
                             {"r", show_number(s.r)},
                             {"h0", show_number(s.h0)},
                             {"h1", show_number(s.h1)},
                             {"v", show_vector(v)},
                             {"w", show_vector(w)}});
}

bool agrees(const Cylinder& s, const Vec3& v, const Vec3& w, double got, double expected) {
    return same_t(got, expected, scale_of(s, v, w));
}

void expect_t(const Cylinder& s, const Vec3& v, const Vec3& w, double expected, Kind kind, const std::string& which = {}) {
    const double got = s.intersect(v, w);
    if (agrees(s, v, w, got, expected)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(s, v, w, got, expected, kind),
               prefix + given(s, v, w) + ": " + expected_got(show_t(expected), show_t(got)));
}

// The cylinder of the sheet: axis along z through (5, 0, 0), radius 1, from height 0 to 2.
const Cylinder sheet_cylinder({5.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 1.0, 0.0, 2.0);
const Vec3 camera{-1.0, 0.0, 1.0};

// ---- random rays ----------------------------------------------------------------
constexpr int random_count = 200;

struct RandomRay {
    Cylinder cylinder;
    Vec3 v, w;
    double t;
};

// Built backwards from the point p where the ray enters (n the outward
// normal there): the cylinder is convex, so no earlier point of the line
// lies in it, and t is known.
RandomRay entering_at(Random& rng, const Cylinder& s, const Vec3& p, const Vec3& n) {
    const Vec3 w = rng.log_uniform(0.1, 10.0) * rng.at_angle(-n, rng.uniform(0.2, 1.0));
    const double t = rng.log_uniform(0.01, 100.0) * s.r / norm(w);
    return {s, p - t * w, w, t};
}

RandomRay random_side_hit(Random& rng) {
    const Cylinder s = random_cylinder(rng);
    const Vec3 u = rng.at_angle(s.a, 0.0);
    const double h = rng.uniform(s.h0 + 0.02 * (s.h1 - s.h0), s.h1 - 0.02 * (s.h1 - s.h0));
    return entering_at(rng, s, s.c + h * s.a + s.r * u, u);
}

RandomRay random_lid_hit(Random& rng) {
    const Cylinder s = random_cylinder(rng);
    const bool top = rng.uniform(0.0, 1.0) < 0.5;
    const Vec3 p = s.c + (top ? s.h1 : s.h0) * s.a + s.r * rng.uniform(0.0, 0.98) * rng.at_angle(s.a, 0.0);
    return entering_at(rng, s, p, top ? s.a : -s.a);
}

}  // namespace

TEST_SUITE("ex12") {
    TEST_CASE("ex12.implemented") {
        for (const Vec3& w : {Vec3{1, 0, 0}, Vec3{1, 0.05, 0.1}, Vec3{2, 0, 0}})
            if (sheet_cylinder.intersect(camera, w) != inf) return;
        fail_check("ex12.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "Cylinder::intersect"}, {"value", "rt::inf"}}));
    }

    TEST_CASE("ex12.side") {
        expect_t(sheet_cylinder, camera, {1, 0, 0}, 5.0, Kind::side);
        expect_t(sheet_cylinder, camera, {2, 0, 0}, 2.5, Kind::side);
        expect_t(sheet_cylinder, {5, -4, 0.5}, {0, 1, 0}, 3.0, Kind::side);
        // Across the axis at a slant: (5 - 1, 0, ...) reached after 5 steps of (1, 0, 0.1).
        expect_t(sheet_cylinder, {-1, 0, 0.2}, {1, 0, 0.1}, 5.0, Kind::side);
    }

    TEST_CASE("ex12.lids") {
        expect_t(sheet_cylinder, {5, 0, 5}, {0, 0, -1}, 3.0, Kind::lid);      // down onto the top lid
        expect_t(sheet_cylinder, {5.5, 0, -3}, {0, 0, 2}, 1.5, Kind::lid);   // up into the bottom lid
        expect_t(sheet_cylinder, {3, 0, 4}, {1, 0, -1}, 2.0, Kind::lid);     // at a slant onto (5, 0, 2)
    }

    TEST_CASE("ex12.beyond_ends") {
        // These lines meet the infinite cylinder, but above or below the lids.
        expect_t(sheet_cylinder, {-1, 0, 3}, {1, 0, 0}, inf, Kind::beyond_ends);
        expect_t(sheet_cylinder, {-1, 0, -0.5}, {1, 0, 0}, inf, Kind::beyond_ends);
        expect_t(sheet_cylinder, {5, -4, 2.5}, {0, 1, 0}, inf, Kind::beyond_ends);
    }

    TEST_CASE("ex12.miss") {
        expect_t(sheet_cylinder, camera, {0, 1, 0}, inf, Kind::other);
        expect_t(sheet_cylinder, {-1, 3, 1}, {1, 0, 0}, inf, Kind::other);
        expect_t(sheet_cylinder, {7, 0, -1}, {0, 0, 1}, inf, Kind::other);  // parallel to the axis, outside
    }

    TEST_CASE("ex12.behind") {
        expect_t(sheet_cylinder, camera, {-1, 0, 0}, inf, Kind::other);
        expect_t(sheet_cylinder, {5, 0, 5}, {0, 0, 1}, inf, Kind::other);
    }

    TEST_CASE("ex12.inside") {
        expect_t(sheet_cylinder, {5, 0, 1}, {1, 0, 0}, inf, Kind::inside);
        expect_t(sheet_cylinder, {5.2, 0.3, 0.5}, {0, 0, 1}, inf, Kind::inside);   // out through the top lid
        expect_t(sheet_cylinder, {4.5, 0, 1.5}, {1, 0.2, -0.3}, inf, Kind::inside);
    }

    TEST_CASE("ex12.tilted") {
        // Axis along (1, 1, 0)/√2 through the origin, radius 0.5, heights -1 to 1:
        // a ray along z through the origin meets the side at z = -0.5.
        const Cylinder tilted({0, 0, 0}, {1, 1, 0}, 0.5, -1.0, 1.0);
        expect_t(tilted, {0, 0, -5}, {0, 0, 1}, 4.5, Kind::side);
        // Along the axis from far away: in through the lid at height -1.
        const double k = 1.0 / std::sqrt(2.0);
        expect_t(tilted, {-3 * k, -3 * k, 0}, {k, k, 0}, 2.0, Kind::lid);
        // Across the axis beyond its end: no hit.
        expect_t(tilted, {2 * k, 2 * k, -5}, {0, 0, 1}, inf, Kind::beyond_ends);
    }

    TEST_CASE("ex12.random_side_hits") {
        Random rng("ex12.random_side_hits");
        for (int k = 0; k < random_count; ++k) {
            const RandomRay ray = random_side_hit(rng);
            expect_t(ray.cylinder, ray.v, ray.w, ray.t, Kind::side, random_case(k, random_count));
        }
    }

    TEST_CASE("ex12.random_lid_hits") {
        Random rng("ex12.random_lid_hits");
        for (int k = 0; k < random_count; ++k) {
            const RandomRay ray = random_lid_hit(rng);
            expect_t(ray.cylinder, ray.v, ray.w, ray.t, Kind::lid, random_case(k, random_count));
        }
    }

    TEST_CASE("ex12.random_beyond_ends") {
        Random rng("ex12.random_beyond_ends");
        for (int k = 0; k < random_count; ++k) {
            // A line across the axis, through the axis, above the top or below the bottom.
            const Cylinder s = random_cylinder(rng);
            const bool above = rng.uniform(0.0, 1.0) < 0.5;
            const double h = above ? s.h1 + rng.log_uniform(0.02, 5.0) * s.r : s.h0 - rng.log_uniform(0.02, 5.0) * s.r;
            const Vec3 u = rng.at_angle(s.a, 0.0);
            const Vec3 v = s.c + h * s.a - rng.log_uniform(2.0, 50.0) * s.r * u;
            expect_t(s, v, rng.log_uniform(0.1, 10.0) * u, inf, Kind::beyond_ends, random_case(k, random_count));
        }
    }

    TEST_CASE("ex12.random_inside") {
        Random rng("ex12.random_inside");
        for (int k = 0; k < random_count; ++k) {
            const Cylinder s = random_cylinder(rng);
            const double h = rng.uniform(s.h0 + 0.01 * (s.h1 - s.h0), s.h1 - 0.01 * (s.h1 - s.h0));
            const Vec3 v = s.c + h * s.a + s.r * rng.uniform(0.0, 0.99) * rng.at_angle(s.a, 0.0);
            expect_t(s, v, rng.log_uniform(0.1, 10.0) * rng.unit_vector(), inf, Kind::inside, random_case(k, random_count));
        }
    }

    TEST_CASE("ex12.random_behind") {
        Random rng("ex12.random_behind");
        for (int k = 0; k < random_count; ++k) {
            const RandomRay ray = rng.uniform(0.0, 1.0) < 0.5 ? random_side_hit(rng) : random_lid_hit(rng);
            expect_t(ray.cylinder, ray.v, -ray.w, inf, Kind::other, random_case(k, random_count));
        }
    }

    TEST_CASE("ex12.random_reflections") {
        Random rng("ex12.random_reflections");
        for (int k = 0; k < random_count; ++k) {
            // A point on the side or a lid (rounded, as a computed hit point
            // is) and a direction away from the surface: a reflected ray
            // must not meet its own cylinder.
            const Cylinder s = random_cylinder(rng);
            Vec3 p, n;
            if (rng.uniform(0.0, 1.0) < 0.6) {
                n = rng.at_angle(s.a, 0.0);
                p = s.c + rng.uniform(s.h0 + 0.02 * (s.h1 - s.h0), s.h1 - 0.02 * (s.h1 - s.h0)) * s.a + s.r * n;
            } else {
                const bool top = rng.uniform(0.0, 1.0) < 0.5;
                n = top ? s.a : -s.a;
                p = s.c + (top ? s.h1 : s.h0) * s.a + s.r * rng.uniform(0.0, 0.98) * rng.at_angle(s.a, 0.0);
            }
            const Vec3 w = rng.log_uniform(0.1, 10.0) * rng.at_angle(n, rng.uniform(0.05, 1.0));
            expect_t(s, p, w, inf, Kind::other, random_case(k, random_count));
        }
    }
}

}  // namespace rt::grader
