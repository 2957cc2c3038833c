// The templates of grader/robustness/stress/robust_kernels.h (used for float and long
// double in the bench) compute exactly what reference/ computes, bit for
// bit, and the reference objects get the special inputs right.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "grader/robustness/stress/random.h"
#include "grader/robustness/stress/robust_kernels.h"
#include "core/scene.h"
#include "core/robust/surface.h"
#include "core/tracer.h"

using rt::Vec3;
using rt::stress::as;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_SUITE("numerics: kernels") {
    TEST_CASE("robust_kernels.h in double equals reference/ bit for bit") {
        rt::stress::Random rng(42);
        for (int k = 0; k < 20000; ++k) {
            const double scale = rng.log_uniform(-8, 8);
            const Vec3 v = scale * rng.unit(), w = rng.log_uniform(-3, 3) * rng.unit();
            const Vec3 m = scale * rng.uniform(0, 3) * rng.unit();
            const double r = scale * rng.log_uniform(-2, 1);
            CAPTURE(k);
            const rt::Sphere s(m, r);
            CHECK(same_bits(s.intersect(v, w), rt::stress::robust::sphere(as<double>(v), as<double>(w), as<double>(m), r)));
            const rt::Plane p(rng.unit(), scale * rng.uniform(-2, 2));
            CHECK(same_bits(p.intersect(v, w), rt::stress::robust::plane(as<double>(v), as<double>(w), as<double>(p.n), p.d)));
            const rt::Box b(m - Vec3{r, r, r}, m + Vec3{r, 2 * r, 0.5 * r});
            CHECK(same_bits(b.intersect(v, w),
                            rt::stress::robust::box(as<double>(v), as<double>(w), as<double>(b.lower), as<double>(b.upper))));
            const Vec3 q = v + b.intersect(v, w) * w;
            if (rt::is_finite(q)) CHECK(b.get_normal(q) == rt::stress::to_vec3(rt::stress::robust::box_normal(
                                                             as<double>(q), as<double>(b.lower), as<double>(b.upper))));
        }
    }

    TEST_CASE("rays with +-0 components, in face planes, and NaN or inf get one consistent answer") {
        const rt::Box box({0, 0, 0}, {1, 1, 1});
        const double nan = std::numeric_limits<double>::quiet_NaN();
        CHECK(box.intersect({-1, 0.5, 0}, {1, 0, 0}) == rt::inf);    // in the face plane z = 0
        CHECK(box.intersect({-1, 0.5, 0}, {1, 0, -0.0}) == rt::inf);  // -0 like +0
        CHECK(box.intersect({-1, 0.5, 0.5}, {1, -0.0, 0}) == doctest::Approx(1.0));
        CHECK(box.intersect({nan, -1, 0.5}, {1, 1, 0}) == rt::inf);  // the tutorial's slab test hits here
        CHECK(box.intersect({-1, 0.5, 0.5}, {rt::inf, 0, 0}) == rt::inf);
        const rt::Plane floor({0, 0, 1}, 0.0);
        CHECK(floor.intersect({0, 0, 0}, {1, 0, 0}) == rt::inf);   // lying in the plane: no 0/0
        CHECK(floor.intersect({0, 0, 1}, {1, 0, -1e-310}) == rt::inf);  // meets it beyond any double
        CHECK(floor.intersect({0, 0, 1e-300}, {1, 0, -1}) == 1e-300);
        CHECK(floor.intersect({nan, 0, 1}, {0, 0, -1}) == rt::inf);
        const rt::Sphere ball({0, 0, 0}, 1.0);
        CHECK(ball.intersect({-2, 0, 0}, {nan, 0, 0}) == rt::inf);
        CHECK(ball.intersect({-2, 0, 0}, {rt::inf, 0, 0}) == rt::inf);
        CHECK(ball.intersect({-2, 1, 0}, {1, 0, 0}) == rt::inf);  // exactly tangent: touches, does not enter
        CHECK(ball.intersect({-1, 0, 0}, {-1, 0, 0}) == rt::inf);  // on the surface, leaving
    }

    TEST_CASE("a far sphere and a huge ground sphere are hit where they are") {
        // 1e9 radii away, aimed just inside the silhouette: the tutorial's
        // discriminant is pure rounding noise here.
        const rt::Sphere far({1e9, 0, 0}, 1.0);
        CHECK(far.intersect({0, 0, 0}, {1e9, 0.999, 0}) < rt::inf);
        CHECK(far.intersect({0, 0, 0}, {1e9, 1.001, 0}) == rt::inf);
        // Standing 1 above a ground sphere of radius 1e8, looking straight down.
        const rt::Sphere ground({0, 0, -1e8}, 1e8);
        CHECK(ground.intersect({0, 0, 1}, {0, 0, -1}) == 1.0);
        CHECK(ground.intersect({0.25, 0, 1}, {0, 0, -1}) == doctest::Approx(1.0 + 3.125e-10).epsilon(1e-15));
    }

    TEST_CASE("near a box edge the normal faces the ray, and the mirror ray leaves the box") {
        rt::Scene scene(rt::Camera({-10, 0, 0}, {0, 0, 0}, 0.25 * rt::pi));
        scene.add(rt::Box({1e7, 1e7, 1e7}, {1e7 + 1, 1e7 + 1, 1e7 + 0.01}));
        const rt::SceneObject& box = scene.objects[0];
        // A point 1e-12 from the top edge, which rounding put nearer the side face
        // (x = 1e7) than the top face, seen by a ray coming down from above.
        const Vec3 p{1e7 - 1e-9, 1e7 + 0.5, 1e7 + 0.01};
        const Vec3 c = rt::normalize(Vec3{1, 0, 1});  // back up towards +x, +z: the side x = 1e7 is not visible
        const Vec3 n = rt::seen_normal(box, p, c);
        CHECK(n == Vec3{0, 0, 1});
        const Vec3 q = rt::surface_point(box, p, n);
        CHECK(q.z == 1e7 + 0.01);
        CHECK(box.get_normal(q) == n);
        const Vec3 out = 2.0 * rt::dot(n, c) * n - c;
        CHECK(box.intersect(rt::spawn_origin(box, q, n), out) == rt::inf);
    }

    TEST_CASE("shadow test: scale-aware, and coincident surfaces do not shadow each other") {
        for (const double s : {1e-6, 1.0, 1e6}) {
            CAPTURE(s);
            rt::Scene scene(rt::Camera({-10, 0, 0}, {0, 0, 0}, 0.25 * rt::pi));
            scene.add(rt::Plane({0, 0, 1}, 0.0));
            scene.add(rt::Box(s * Vec3{-1, -1, 0}, s * Vec3{1, 1, 1}));
            scene.add(rt::Sphere(s * Vec3{0, 0, 3}, s));
            const rt::SceneObject& floor = scene.objects[0];
            const rt::SceneObject& ball = scene.objects[2];
            const Vec3 far_light = s * Vec3{1e7, 0, 1e7};
            CHECK(rt::light_reaches(scene, far_light, s * Vec3{3, 0, 0}, floor));  // beside the box
            CHECK(rt::light_reaches(scene, far_light, s * Vec3{0.6, 0, 3.8}, ball));  // the ball's lit side
            CHECK_FALSE(rt::light_reaches(scene, far_light, s * Vec3{-1.5, 0, 0}, floor));  // behind the box
            CHECK_FALSE(rt::light_reaches(scene, far_light, s * Vec3{0, 0, 2}, ball));      // the ball's underside
            // The floor right at the box's foot, on the light's side: lit.
            CHECK(rt::light_reaches(scene, s * Vec3{10, 0, 10}, s * Vec3{1 + 1e-12, 0, 0}, floor));
            // ... and just behind it, under a sun 1e9 away: the contact shadow stays
            // (a tolerance relative to the light's distance would lose it).
            CHECK_FALSE(rt::light_reaches(scene, s * Vec3{1e9, 0, 1e9}, s * Vec3{-1.05, 0, 0}, floor));
        }
    }
}

TEST_SUITE("numerics: kernels") {
TEST_CASE("next_toward is std::nextafter, for every kind of double") {
    const double inf = std::numeric_limits<double>::infinity();
    const double tiny = std::numeric_limits<double>::denorm_min();
    const double big = std::numeric_limits<double>::max();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> values = {0.0,  -0.0,  tiny,  -tiny, 1e-310, -1e-310, 2.2250738585072014e-308,
                                        1.0,  -1.0,  0.5,   -3.75, 1e8,    -1e8,    big,
                                        -big, inf,   -inf,  nan,   1.0 + 1e-16};
    int compared = 0;
    for (const double from : values)
        for (const double to : values) {
            const double ours = rt::next_toward(from, to), library = std::nextafter(from, to);
            CAPTURE(from);
            CAPTURE(to);
            if (std::isnan(library)) CHECK(std::isnan(ours));
            else CHECK(std::bit_cast<std::uint64_t>(ours) == std::bit_cast<std::uint64_t>(library));
            ++compared;
        }
    CHECK(compared == int(values.size() * values.size()));
}
}
