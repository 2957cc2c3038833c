// The teacher's glass (reference/glass.cpp) and the engine's way out of a
// glass object (next_surface, trace_from in core/tracer.cpp) under seeded
// random properties: refracted directions keep Snell's law to 1e-12, the
// reflectance is a fraction that is the same both ways through a surface,
// odd input gives no NaN, and a ray inside a glass object finds its exit on
// the surface, and only there, at every scale and far from the origin.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "core/fast/bounds.h"
#include "core/glass.h"
#include "core/robust/surface.h"
#include "core/scene.h"
#include "core/tracer.h"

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
    // A unit vector on n's side of the plane across n (n·result > 0).
    Vec3 facing(const Vec3& n) {
        const Vec3 v = unit();
        return rt::dot(v, n) > 0.0 ? v : -v;
    }
};

const rt::Object glass{.color = {1, 1, 1}, .ambient = 0.0, .transparency = 1.0, .refractive_index = 1.5};

// A random glass object of the given scale: a sphere, a box, a cylinder, a
// cone, or a sphere stretched into an ellipsoid.
rt::SceneObject random_glass(Rng& rng, double scale, const Vec3& offset) {
    const Vec3 centre = offset + scale * Vec3{rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)};
    const double size = scale * rng.log_uniform(0.2, 5.0);
    switch (int(rng.uniform(0, 5))) {
        case 0: return rt::Sphere(centre, size, glass);
        case 1: {
            const Vec3 half = size * Vec3{rng.uniform(0.2, 1), rng.uniform(0.2, 1), rng.uniform(0.2, 1)};
            return rt::Box(centre - half, centre + half, glass);
        }
        case 2: return rt::Cylinder(centre, rng.unit(), size, -size, size * rng.uniform(0.3, 2), glass);
        case 3: return rt::Cone(centre, rng.unit(), rng.uniform(0.2, 1.0), size * rng.uniform(0.5, 2), glass);
        default: {
            const rt::Mat3 stretch{{Vec3{rng.uniform(0.3, 3), 0, 0}, Vec3{0, rng.uniform(0.3, 3), 0}, Vec3{0, 0, rng.uniform(0.3, 3)}}};
            rt::Transformed t(rt::Sphere({0, 0, 0}, size), stretch, centre);
            static_cast<rt::Object&>(t) = glass;
            return t;
        }
    }
}

// A point on the object's surface where a random ray from outside enters it.
bool random_entry(Rng& rng, const rt::SceneObject& object, double scale, const Vec3& offset, Vec3& p) {
    const Vec3 from = offset + scale * 40.0 * rng.unit();
    const std::optional<rt::Bounds> box = rt::bounds_of(object);
    const Vec3 s = box->size();
    const Vec3 target = box->centre() + 0.3 * Vec3{rng.uniform(-1, 1) * s.x, rng.uniform(-1, 1) * s.y, rng.uniform(-1, 1) * s.z};
    const Vec3 w = target - from;
    const double t = object.intersect(from, w);
    if (!(t < rt::inf)) return false;
    p = from + t * w;
    return true;
}

}  // namespace

TEST_SUITE("numerics: glass") {
    TEST_CASE("refracted directions keep Snell's law, and total internal reflection is told apart") {
        Rng rng(22);
        for (int k = 0; k < 20000; ++k) {
            const Vec3 n = rng.unit(), c = rng.facing(n);
            const double eta = rng.log_uniform(0.3, 3.0);
            const Vec3 d = rt::refracted_direction(c, n, eta);
            const double sin_i = rt::norm(rt::cross(n, c));
            CAPTURE(k);
            if (eta * sin_i > 1.0 + 1e-12) {
                CHECK(d == Vec3{0, 0, 0});
                continue;
            }
            if (eta * sin_i > 1.0 - 1e-12) continue;  // at the critical angle itself either answer is right
            CHECK(std::fabs(rt::norm(d) - 1.0) <= 1e-12);
            CHECK(std::fabs(rt::norm(rt::cross(n, d)) - eta * sin_i) <= 1e-12);
            CHECK(std::fabs(rt::dot(rt::cross(n, c), d)) <= 1e-12);  // in the plane of c and n
            CHECK(rt::dot(d, n) <= 0.0);                             // into the surface
        }
    }

    TEST_CASE("the reflectance is a fraction, the same both ways through a surface, and 1 beyond the critical angle") {
        Rng rng(23);
        for (int k = 0; k < 20000; ++k) {
            const double cos_i = rng.uniform(0.0, 1.0), eta = rng.log_uniform(0.3, 3.0);
            const double R = rt::reflectance(cos_i, eta);
            CAPTURE(cos_i);
            CAPTURE(eta);
            REQUIRE(R >= 0.0);
            REQUIRE(R <= 1.0);
            const double sin2_t = eta * eta * (1.0 - cos_i * cos_i);
            if (sin2_t >= 1.0) {
                CHECK(R == 1.0);
                continue;
            }
            // Stokes' reciprocity: the light coming back along the refracted ray
            // is reflected by the same fraction. (Away from grazing angles,
            // where the cosines given to it would lose digits themselves.)
            const double cos_t = std::sqrt(1.0 - sin2_t);
            if (cos_i > 0.01 && cos_t > 0.01) CHECK(std::fabs(rt::reflectance(cos_t, 1.0 / eta) - R) <= 1e-12);
        }
        // It grows to 1 as the angle nears the critical one from inside the glass.
        const double critical = 1.0 / 1.5;
        double before = 0.0;
        for (double sin_i = critical - 0.1; sin_i < critical; sin_i += 0.001) {
            const double R = rt::reflectance(std::sqrt(1.0 - sin_i * sin_i), 1.5);
            CHECK(R >= before);
            before = R;
        }
        CHECK(rt::reflectance(std::sqrt(1.0 - (critical - 1e-12) * (critical - 1e-12)), 1.5) > 0.99);
    }

    TEST_CASE("odd input gives no NaN") {
        const double nan = std::numeric_limits<double>::quiet_NaN(), inf = rt::inf;
        const Vec3 odd[] = {{nan, 0, 1}, {inf, 0, 0}, {0, 0, 0}, {0, 0, -1}, {1e300, 1e300, 1e300}};
        const double etas[] = {nan, inf, 0.0, -1.0, 1e-300, 1e300, 1.5};
        for (const Vec3& c : odd)
            for (const Vec3& n : odd)
                for (double eta : etas) {
                    CAPTURE(c);
                    CAPTURE(n);
                    CAPTURE(eta);
                    CHECK(rt::is_finite(rt::refracted_direction(c, n, eta)));
                    const double R = rt::reflectance(rt::dot(n, c), eta);
                    CHECK((R >= 0.0 && R <= 1.0));
                }
    }

    TEST_CASE("a ray inside glass finds its way out on the surface, and nowhere else, at every scale") {
        Rng rng(24);
        const double scales[] = {1e-6, 1e-3, 1.0, 1e3, 1e6};
        const Vec3 offsets[] = {{0, 0, 0}, {1e6, -1e6, 1e6}};
        int exits = 0;  // rays followed to their exit (the others missed the object or graze it)
        for (double scale : scales)
            for (const Vec3& offset : offsets)
                for (int k = 0; k < 300; ++k) {
                    rt::Scene scene(rt::Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * rt::pi));
                    scene.add(random_glass(rng, scale, offset));
                    const rt::SceneObject& object = scene.objects[0];
                    Vec3 p;
                    if (!random_entry(rng, object, scale, offset, p)) continue;
                    const Vec3 outward = object.get_normal(p);
                    const Vec3 on = rt::surface_point(object, p, outward);
                    // Into the object at a random angle, from where trace_from starts it.
                    const Vec3 d = rng.facing(-outward);
                    if (rt::dot(d, -outward) < 0.05) continue;  // grazing rays may leave at once
                    const Vec3 start = rt::spawn_origin(object, on, -outward);
                    CAPTURE(scale);
                    CAPTURE(offset);
                    CAPTURE(k);
                    CAPTURE(object.shape().index());
                    const rt::Obstacle out = rt::next_surface(scene, start, d);
                    REQUIRE(out.object == &object);
                    const Vec3 q = start + out.t * d;
                    ++exits;
                    // The exit lies on the surface: its distance from the
                    // surface is a rounding error of the object's size.
                    const Vec3 q_on = rt::surface_point(object, q, object.get_normal(q));
                    CHECK(rt::norm(q_on - q) <= 1e-9 * rt::coordinate_scale(object));
                    // ... and it is not the entry point again.
                    CHECK(rt::norm(q - on) > 1e-9 * scale);
                    // A ray that leaves at the exit meets the object no more.
                    const Vec3 away = rt::spawn_origin(object, q_on, object.get_normal(q_on));
                    const Vec3 e = rng.facing(object.get_normal(q_on));
                    if (rt::dot(e, object.get_normal(q_on)) < 0.05) continue;
                    CHECK(!rt::next_surface(scene, away, e));
                }
        CHECK(exits > 2000);  // of 3000
    }
}
