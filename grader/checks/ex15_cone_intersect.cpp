// Exercise 15: Cone::intersect(v, w), the smallest t > 0 at which the ray
// v + t*w enters the cone (through its side or its base), or rt::inf.
//
// As for the cylinder, the rays with a known answer are built backwards from
// the point where they enter. diagnose() recomputes the classic mistakes: the
// hit on the mirror image of the cone beyond its tip, the side above the
// base, the missing base, cos instead of cos², rays from inside.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/cone.h"
#include "grader/checks/check_support.h"
#include "grader/checks/random_solids.h"

namespace rt::grader {
namespace {

enum class Kind { side, base, mirror_cone, beyond_base, inside, other };

// The roots of the double cone's quadratic, with k in place of cos²(angle)
// (the correct k, or cos(angle) to see what that mistake gives).
std::pair<double, double> double_cone_roots(const Cone& s, const Vec3& v, const Vec3& w, double k, bool& real) {
    const Vec3 e = v - s.apex;
    const double ea = dot(e, s.a), wa = dot(w, s.a);
    const double qa = wa * wa - k * dot(w, w);
    const double qh = ea * wa - k * dot(e, w);
    const double qc = ea * ea - k * dot(e, e);
    real = false;
    if (qa == 0.0) return {0.0, 0.0};
    const double quarter = qh * qh - qa * qc;
    if (quarter < 0.0) return {0.0, 0.0};
    real = true;
    const double q = -(qh + std::copysign(std::sqrt(quarter), qh));
    double t0 = q / qa, t1 = q != 0.0 ? qc / q : 0.0;
    if (t0 > t1) std::swap(t0, t1);
    return {t0, t1};
}

double height(const Cone& s, const Vec3& x) { return dot(x - s.apex, s.a); }

double scale_of(const Cone& s, const Vec3& v, const Vec3& w) {
    return (norm(v - s.apex) + s.height + s.base_radius()) / norm(w);
}

std::string_view diagnose(const Cone& s, const Vec3& v, const Vec3& w, double got, double expected, Kind kind) {
    if (std::isnan(got)) return "ex15.hint.nan";
    if (got < 0.0) return "ex15.hint.not_positive";
    if (got == 0.0) return "ex15.hint.zero_for_miss";
    const double scale = scale_of(s, v, w);
    auto near = [&](double a, double b) { return std::fabs(a - b) <= 1e-6 * scale; };
    if (std::isinf(got)) return kind == Kind::base ? "ex15.hint.base" : "ex15.hint.missed";
    if (expected != inf && float_precision(got, expected)) return "common.hint.float";
    if (expected == inf && got < 1e-6 * scale) return "ex15.hint.self_hit";
    if (kind == Kind::inside) return "ex15.hint.inside";
    bool real = false;
    const auto [t0, t1] = double_cone_roots(s, v, w, std::cos(s.angle) * std::cos(s.angle), real);
    if (real && (near(got, t0) || near(got, t1))) {
        const double h = height(s, v + got * w);
        if (h < -1e-9 * scale) return "ex15.hint.mirror_cone";
        if (h > s.height + 1e-9 * scale) return "ex15.hint.beyond_base";
        if (kind == Kind::base) return "ex15.hint.base";
        return "ex15.hint.far_root";
    }
    bool real_cos = false;
    const auto [c0, c1] = double_cone_roots(s, v, w, std::cos(s.angle), real_cos);
    if (real_cos && (near(got, c0) || near(got, c1))) return "ex15.hint.cos_squared";
    if (kind == Kind::mirror_cone) return "ex15.hint.mirror_cone";
    if (kind == Kind::beyond_base) return "ex15.hint.beyond_base";
    return "ex15.hint.wrong_t";
}

std::string given(const Cone& s, const Vec3& v, const Vec3& w) {
    return tr("ex15.given", {{"apex", show_vector(s.apex)},
                             {"a", show_vector(s.a)},
                             {"angle", show_number(s.angle)},
                             {"height", show_number(s.height)},
                             {"v", show_vector(v)},
                             {"w", show_vector(w)}});
}

bool agrees(const Cone& s, const Vec3& v, const Vec3& w, double got, double expected) {
    return same_t(got, expected, scale_of(s, v, w));
}

void expect_t(const Cone& s, const Vec3& v, const Vec3& w, double expected, Kind kind, const std::string& which = {}) {
    const double got = s.intersect(v, w);
    if (agrees(s, v, w, got, expected)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(s, v, w, got, expected, kind),
               prefix + given(s, v, w) + ": " + expected_got(show_t(expected), show_t(got)));
}

// The cone of the sheet: tip at (5, 0, 2), pointing up (axis down), 45°, standing on z = 0.
const Cone sheet_cone({5.0, 0.0, 2.0}, {0.0, 0.0, -1.0}, 0.25 * pi, 2.0);
const Vec3 camera{-1.0, 0.0, 1.0};

// ---- random rays ----------------------------------------------------------------
constexpr int random_count = 200;

struct RandomRay {
    Cone cone;
    Vec3 v, w;
    double t;
};

// A point of the side at height h above the tip, in the direction u across the axis.
Vec3 side_point(const Cone& s, double h, const Vec3& u) { return s.apex + h * s.a + h * std::tan(s.angle) * u; }
Vec3 side_normal(const Cone& s, const Vec3& u) { return std::cos(s.angle) * u - std::sin(s.angle) * s.a; }

RandomRay entering_at(Random& rng, const Cone& s, const Vec3& p, const Vec3& n) {
    const Vec3 w = rng.log_uniform(0.1, 10.0) * rng.at_angle(-n, rng.uniform(0.2, 1.0));
    const double t = rng.log_uniform(0.01, 100.0) * s.height / norm(w);
    return {s, p - t * w, w, t};
}

RandomRay random_side_hit(Random& rng) {
    const Cone s = random_cone(rng);
    const Vec3 u = rng.at_angle(s.a, 0.0);
    return entering_at(rng, s, side_point(s, rng.uniform(0.05, 0.98) * s.height, u), side_normal(s, u));
}

RandomRay random_base_hit(Random& rng) {
    const Cone s = random_cone(rng);
    const Vec3 p = s.apex + s.height * s.a + s.base_radius() * rng.uniform(0.0, 0.98) * rng.at_angle(s.a, 0.0);
    return entering_at(rng, s, p, s.a);
}

}  // namespace

TEST_SUITE("ex15") {
    TEST_CASE("ex15.implemented") {
        for (const Vec3& w : {Vec3{1, 0, 0}, Vec3{1, 0.05, -0.1}, Vec3{2, 0, 0}})
            if (sheet_cone.intersect(camera, w) != inf) return;
        fail_check("ex15.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "Cone::intersect"}, {"value", "rt::inf"}}));
    }

    TEST_CASE("ex15.side") {
        // At height z = 1 the cone has the radius 1: the ray along x enters at x = 4.
        expect_t(sheet_cone, camera, {1, 0, 0}, 5.0, Kind::side);
        expect_t(sheet_cone, camera, {2, 0, 0}, 2.5, Kind::side);
        expect_t(sheet_cone, {5, -4, 0.5}, {0, 1, 0}, 2.5, Kind::side);
    }

    TEST_CASE("ex15.base") {
        expect_t(sheet_cone, {5, 0, -3}, {0, 0, 1}, 3.0, Kind::base);
        expect_t(sheet_cone, {5.5, 0.5, -2}, {0, 0, 4}, 0.5, Kind::base);
    }

    TEST_CASE("ex15.mirror_cone") {
        // Above the tip lies the mirror image of the cone, which the equation
        // describes as well: these rays cross it, but not the cone.
        expect_t(sheet_cone, {-1, 0, 3}, {1, 0, 0}, inf, Kind::mirror_cone);
        expect_t(sheet_cone, {5, -4, 3.5}, {0, 1, 0}, inf, Kind::mirror_cone);
    }

    TEST_CASE("ex15.beyond_base") {
        // Below the base the side would go on: no hit there.
        expect_t(sheet_cone, {-1, 0, -0.5}, {1, 0, 0}, inf, Kind::beyond_base);
        expect_t(sheet_cone, {5, -6, -1}, {0, 1, 0}, inf, Kind::beyond_base);
    }

    TEST_CASE("ex15.miss_and_behind") {
        expect_t(sheet_cone, camera, {0, 1, 0}, inf, Kind::other);
        expect_t(sheet_cone, camera, {-1, 0, 0}, inf, Kind::other);
        expect_t(sheet_cone, {5, 0, -3}, {0, 0, -1}, inf, Kind::other);
    }

    TEST_CASE("ex15.inside") {
        expect_t(sheet_cone, {5, 0, 0.5}, {1, 0, 0}, inf, Kind::inside);
        expect_t(sheet_cone, {5.2, 0, 1}, {0, 0, 1}, inf, Kind::inside);
        expect_t(sheet_cone, {5, 0.3, 0.2}, {0, 0, -1}, inf, Kind::inside);
    }

    TEST_CASE("ex15.tilted") {
        // Tip at the origin, axis along x, 30°: at x = 3 the radius is √3.
        const Cone s({0, 0, 0}, {1, 0, 0}, pi / 6.0, 4.0);
        expect_t(s, {3, -5, 0}, {0, 1, 0}, 5.0 - std::sqrt(3.0), Kind::side);
        expect_t(s, {7, 0.5, 0.5}, {-1, 0, 0}, 3.0, Kind::base);
        expect_t(s, {-3, -5, 0}, {0, 1, 0}, inf, Kind::mirror_cone);
    }

    TEST_CASE("ex15.random_side_hits") {
        Random rng("ex15.random_side_hits");
        for (int k = 0; k < random_count; ++k) {
            const RandomRay ray = random_side_hit(rng);
            expect_t(ray.cone, ray.v, ray.w, ray.t, Kind::side, random_case(k, random_count));
        }
    }

    TEST_CASE("ex15.random_base_hits") {
        Random rng("ex15.random_base_hits");
        for (int k = 0; k < random_count; ++k) {
            const RandomRay ray = random_base_hit(rng);
            expect_t(ray.cone, ray.v, ray.w, ray.t, Kind::base, random_case(k, random_count));
        }
    }

    TEST_CASE("ex15.random_mirror_cone") {
        Random rng("ex15.random_mirror_cone");
        for (int k = 0; k < random_count; ++k) {
            // Lines across the axis beyond the tip, through the mirror cone only.
            const Cone s = random_cone(rng);
            const Vec3 u = rng.at_angle(s.a, 0.0);
            const Vec3 v = s.apex - rng.log_uniform(0.05, 1.0) * s.height * s.a - rng.log_uniform(2.0, 20.0) * s.height * u;
            expect_t(s, v, rng.log_uniform(0.1, 10.0) * u, inf, Kind::mirror_cone, random_case(k, random_count));
        }
    }

    TEST_CASE("ex15.random_inside") {
        Random rng("ex15.random_inside");
        for (int k = 0; k < random_count; ++k) {
            const Cone s = random_cone(rng);
            const double h = rng.uniform(0.05, 0.99) * s.height;
            const Vec3 v = s.apex + h * s.a + h * std::tan(s.angle) * rng.uniform(0.0, 0.98) * rng.at_angle(s.a, 0.0);
            expect_t(s, v, rng.log_uniform(0.1, 10.0) * rng.unit_vector(), inf, Kind::inside, random_case(k, random_count));
        }
    }

    TEST_CASE("ex15.random_reflections") {
        Random rng("ex15.random_reflections");
        for (int k = 0; k < random_count; ++k) {
            // A point on the side or the base and a direction away from the
            // surface: a reflected ray must not meet its own cone.
            const Cone s = random_cone(rng);
            Vec3 p, n;
            if (rng.uniform(0.0, 1.0) < 0.6) {
                const Vec3 u = rng.at_angle(s.a, 0.0);
                p = side_point(s, rng.uniform(0.05, 0.98) * s.height, u);
                n = side_normal(s, u);
            } else {
                p = s.apex + s.height * s.a + s.base_radius() * rng.uniform(0.0, 0.98) * rng.at_angle(s.a, 0.0);
                n = s.a;
            }
            const Vec3 w = rng.log_uniform(0.1, 10.0) * rng.at_angle(n, rng.uniform(0.05, 1.0));
            expect_t(s, p, w, inf, Kind::other, random_case(k, random_count));
        }
    }
}

}  // namespace rt::grader
