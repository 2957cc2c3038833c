// The teacher's cylinder, cone and mapped objects (reference/cylinder.cpp,
// cone.cpp, transformed.cpp) under
// seeded random properties, as the sphere, plane and box are in the stress
// suite: hits built backwards from a known entry point are found to 1e-12 of
// the scene's size at every scale; a secondary ray that starts where the
// reference shader starts it (core/robust/surface.h) never meets its own
// object again; and no input, however odd, gives NaN.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/robust/surface.h"
#include "core/scene_object.h"

using rt::Vec3;

namespace {

struct Rng {
    std::mt19937_64 engine;
    explicit Rng(std::uint64_t seed) : engine(seed) {}
    double uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(engine); }
    double log_uniform(double low, double high) { return std::exp(uniform(std::log(low), std::log(high))); }
    Vec3 unit() {
        for (;;) {
            const Vec3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
            const double n = rt::norm(v);
            if (n > 0.1 && n <= 1.0) return v / n;
        }
    }
    Vec3 across(const Vec3& a) {
        for (;;) {
            const Vec3 e = unit();
            const Vec3 s = e - rt::dot(e, a) * a;
            if (rt::norm(s) > 1e-3) return rt::normalize(s);
        }
    }
    // A unit vector at an angle to `axis` whose cosine is `cosine`.
    Vec3 at_angle(const Vec3& axis, double cosine) {
        return cosine * axis + std::sqrt(1.0 - cosine * cosine) * across(axis);
    }
};

// A random object of either kind at the given scale, far from the origin or not,
// with a random point of its surface and the outward normal there.
struct SurfacePoint {
    rt::SceneObject object;
    Vec3 p, n;
    double size;  // the object's scale, for the tolerances
};

SurfacePoint random_plain_surface_point(Rng& rng, double scale, const Vec3& offset) {
    const Vec3 centre = offset + scale * Vec3{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
    const Vec3 a = rng.unit();
    const double choice = rng.uniform(0, 1);
    if (rng.uniform(0, 1) < 0.5) {
        const double r = scale * rng.log_uniform(0.1, 10.0), h0 = -r * rng.uniform(0.1, 3.0), h1 = r * rng.uniform(0.1, 3.0);
        const rt::Cylinder c(centre, a, r, h0, h1);
        if (choice < 0.6) {
            const Vec3 u = rng.across(c.a);
            return {c, c.c + rng.uniform(h0 + 0.01 * (h1 - h0), h1 - 0.01 * (h1 - h0)) * c.a + r * u, u, r};
        }
        const bool top = choice < 0.8;
        return {c, c.c + (top ? h1 : h0) * c.a + r * rng.uniform(0, 0.99) * rng.across(c.a), top ? c.a : -c.a, r};
    }
    const double height = scale * rng.log_uniform(0.1, 10.0), angle = rng.uniform(0.1, 1.3);
    const rt::Cone k(centre, a, angle, height);
    if (choice < 0.6) {
        const Vec3 u = rng.across(k.a);
        const double h = rng.uniform(0.02, 0.99) * height;
        return {k, k.apex + h * k.a + h * std::tan(angle) * u, std::cos(angle) * u - std::sin(angle) * k.a, height};
    }
    return {k, k.apex + height * k.a + k.base_radius() * rng.uniform(0, 0.99) * rng.across(k.a), k.a, height};
}

// A third of the time the object is mapped by a turn, stretch and shear;
// the point and normal are mapped with it.
SurfacePoint random_surface_point(Rng& rng, double scale, const Vec3& offset) {
    if (rng.uniform(0, 1) < 2.0 / 3.0) return random_plain_surface_point(rng, scale, offset);
    const SurfacePoint own = random_plain_surface_point(rng, 1.0, {0, 0, 0});
    rt::Mat3 shear;
    shear(0, 1) = rng.uniform(-0.5, 0.5);
    const rt::Mat3 A = rt::Mat3::rotation(rng.unit(), rng.uniform(0, 6.3)) *
                       rt::Mat3::scaling(scale * rng.log_uniform(0.3, 3), scale * rng.log_uniform(0.3, 3), scale * rng.log_uniform(0.3, 3)) * shear;
    const rt::Transformed t(own.object, A, offset + scale * Vec3{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)});
    return {t, A * own.p + t.b, rt::normalize(transpose(t.A_inv) * own.n), scale * own.size};
}

const Vec3 offsets[] = {{0, 0, 0}, {1e6, -1e6, 3e5}, {-40, 25, 10}};

}  // namespace

TEST_SUITE("numerics: cylinder, cone and mapped objects") {
    TEST_CASE("rays built backwards from their entry point hit there, at every scale") {
        Rng rng(12);
        for (const double scale : {1e-6, 1e-3, 1.0, 1e3, 1e6})
            for (const Vec3& offset : offsets)
                for (int k = 0; k < 300; ++k) {
                    const SurfacePoint s = random_surface_point(rng, scale, offset);
                    const Vec3 w = rng.log_uniform(0.1, 10.0) * rng.at_angle(-s.n, rng.uniform(0.2, 1.0));
                    const double t = rng.log_uniform(0.01, 100.0) * s.size / rt::norm(w);
                    const Vec3 v = s.p - t * w;
                    const double got = s.object.intersect(v, w);
                    CAPTURE(scale);
                    CAPTURE(offset);
                    CAPTURE(v);
                    CAPTURE(w);
                    // The start v and the point p are rounded to the offset's scale.
                    const double room = 1e-12 * (rt::max_abs(v) + rt::max_abs(s.p) + s.size) / rt::norm(w);
                    CHECK(std::fabs(got - t) <= room + 1e-9 * t);
                }
    }

    TEST_CASE("a secondary ray from a hit point never meets its own object again") {
        Rng rng(34);
        for (const double scale : {1e-6, 1.0, 1e6})
            for (const Vec3& offset : offsets)
                for (int k = 0; k < 300; ++k) {
                    const SurfacePoint s = random_surface_point(rng, scale, offset);
                    const Vec3 w = rng.at_angle(-s.n, rng.uniform(0.02, 1.0));
                    const Vec3 v = s.p - rng.log_uniform(0.1, 100.0) * s.size * w;
                    const double t = s.object.intersect(v, w);
                    REQUIRE(t < rt::inf);
                    // As the reference shader starts a shadow or mirror ray.
                    const Vec3 hit = v + t * w;
                    const Vec3 n = rt::seen_normal(s.object, hit, -w);
                    const Vec3 origin = rt::spawn_origin(s.object, rt::surface_point(s.object, hit, n), n);
                    const Vec3 away = rng.at_angle(n, rng.uniform(0.001, 1.0));
                    CAPTURE(scale);
                    CAPTURE(hit);
                    CAPTURE(away);
                    CHECK(s.object.intersect(origin, away) == rt::inf);
                    const Vec3 mirror = w - 2.0 * rt::dot(w, n) * n;
                    CHECK(s.object.intersect(origin, mirror) == rt::inf);
                }
    }

    TEST_CASE("odd input gives no NaN: zero, tiny, huge and infinite numbers") {
        Rng rng(56);
        const double odd[] = {0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::quiet_NaN(), 1.0, -2.5};
        const rt::Cylinder cylinder({5, 0, 0}, {0, 0, 1}, 1.0, 0.0, 2.0);
        const rt::Cone cone({5, 0, 2}, {0, 0, -1}, 0.25 * rt::pi, 2.0);
        for (int k = 0; k < 5000; ++k) {
            auto pick = [&] { return odd[std::size_t(rng.uniform(0, 10))]; };
            const Vec3 v{pick(), pick(), pick()}, w{pick(), pick(), pick()};
            CAPTURE(v);
            CAPTURE(w);
            CHECK_FALSE(std::isnan(cylinder.intersect(v, w)));
            CHECK_FALSE(std::isnan(cone.intersect(v, w)));
            CHECK(cylinder.intersect(v, w) > 0.0);
            CHECK(cone.intersect(v, w) > 0.0);
        }
        // The axis itself, the tip, the rims: points where a formula could divide by zero.
        for (const Vec3& p : {Vec3{5, 0, 0}, Vec3{5, 0, 2}, Vec3{6, 0, 2}, Vec3{6, 0, 0}})
            CHECK(rt::is_finite(cylinder.get_normal(p)));
        for (const Vec3& p : {Vec3{5, 0, 2}, Vec3{5, 0, 0}, Vec3{7, 0, 0}})
            CHECK(rt::is_finite(cone.get_normal(p)));
    }
}
