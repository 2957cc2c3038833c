// The reference objects on hand-worked cases (the grader checks student code
// with its own, more detailed suites; these guard the teacher's solution).
#include <doctest/doctest.h>

#include <cmath>

#include "core/scene.h"
#include "core/shading.h"
#include "core/tracer.h"

using rt::Vec3;

TEST_SUITE("reference sphere") {
    const rt::Sphere sphere({5, 0, 1}, 1.0);

    TEST_CASE("head-on hit at the front, also with a longer w") {
        CHECK(sphere.intersect({-1, 0, 1}, {1, 0, 0}) == doctest::Approx(5.0));
        CHECK(sphere.intersect({-1, 0, 1}, {2, 0, 0}) == doctest::Approx(2.5));
    }
    TEST_CASE("misses: beside it, pointing away, behind the origin") {
        CHECK(sphere.intersect({-1, 0, 1}, {0, 1, 0}) == rt::inf);
        CHECK(sphere.intersect({-1, 3, 1}, {1, 0, 0}) == rt::inf);
        CHECK(sphere.intersect({-1, 0, 1}, {-1, 0, 0}) == rt::inf);
        CHECK(sphere.intersect({10, 0, 1}, {1, 0, 0}) == rt::inf);
    }
    TEST_CASE("outside-only rule: from inside, and from the surface, nothing is hit") {
        CHECK(sphere.intersect({5, 0, 1}, {1, 0, 0}) == rt::inf);
        CHECK(sphere.intersect({5.5, 0, 1}, {-1, 0, 0}) == rt::inf);
        CHECK(sphere.intersect({6, 0, 1}, {1, 0, 0}) == rt::inf);  // leaving from the surface
    }
    TEST_CASE("normal points outwards with length 1") {
        CHECK(sphere.get_normal({4, 0, 1}) == Vec3{-1, 0, 0});
        const Vec3 n = sphere.get_normal({5, 0.6, 1.8});
        CHECK(n.y == doctest::Approx(0.6));
        CHECK(n.z == doctest::Approx(0.8));
        CHECK(rt::norm(n) == doctest::Approx(1.0));
    }
}

TEST_SUITE("reference plane") {
    const rt::Plane floor({0, 0, 1}, 1.0);  // z = -1, seen from above

    TEST_CASE("hit from above at the known t") {
        CHECK(floor.intersect({0, 0, 2}, {0, 0, -1}) == doctest::Approx(3.0));
        CHECK(floor.intersect({0, 0, 2}, {1, 0, -2}) == doctest::Approx(1.5));
    }
    TEST_CASE("no hit from below, parallel, or running away") {
        CHECK(floor.intersect({0, 0, -5}, {0, 0, 1}) == rt::inf);
        CHECK(floor.intersect({0, 0, 2}, {1, 0, 0}) == rt::inf);
        CHECK(floor.intersect({0, 0, 2}, {0, 0, 1}) == rt::inf);
        CHECK(floor.intersect({0, 0, -5}, {0, 0, -1}) == rt::inf);  // below, going down
    }
    TEST_CASE("the normal is n / |n|") { CHECK(rt::Plane({0, 0, 5}, 1.0).get_normal({}) == Vec3{0, 0, 1}); }
}

TEST_SUITE("reference box") {
    const rt::Box box({0, 0, 0}, {2, 1, 1});

    TEST_CASE("slab test: hits on each side and misses") {
        CHECK(box.intersect({-1, 0.5, 0.5}, {1, 0, 0}) == doctest::Approx(1.0));
        CHECK(box.intersect({3, 0.5, 0.5}, {-1, 0, 0}) == doctest::Approx(1.0));
        CHECK(box.intersect({1, 0.5, 5}, {0, 0, -1}) == doctest::Approx(4.0));
        CHECK(box.intersect({-1, 2, 0.5}, {1, 0, 0}) == rt::inf);
        CHECK(box.intersect({-1, 0.5, 0.5}, {-1, 0, 0}) == rt::inf);
        CHECK(box.intersect({1, 0.5, 0.5}, {1, 0, 0}) == rt::inf);  // from inside
    }
    TEST_CASE("normals of the six faces") {
        CHECK(box.get_normal({0, 0.5, 0.5}) == Vec3{-1, 0, 0});
        CHECK(box.get_normal({2, 0.5, 0.5}) == Vec3{1, 0, 0});
        CHECK(box.get_normal({1, 0, 0.5}) == Vec3{0, -1, 0});
        CHECK(box.get_normal({1, 1, 0.5}) == Vec3{0, 1, 0});
        CHECK(box.get_normal({1, 0.5, 0}) == Vec3{0, 0, -1});
        CHECK(box.get_normal({1, 0.5, 1}) == Vec3{0, 0, 1});
    }
}

TEST_SUITE("reference shading") {
    TEST_CASE("Lambert: known angles, and light from behind gives 0") {
        const Vec3 n{0, 0, 1};
        CHECK(rt::diffuse_shader({0, 0, 1}, n) == 1.0);
        CHECK(rt::diffuse_shader(rt::normalize(Vec3{1, 0, 1}), n) == doctest::Approx(std::sqrt(0.5)));
        CHECK(rt::diffuse_shader({1, 0, 0}, n) == 0.0);
        CHECK(rt::diffuse_shader({0, 0, -1}, n) == 0.0);
    }
    TEST_CASE("reflected direction: known pairs, same length") {
        CHECK(rt::reflected_direction({1, 0, 1}, {0, 0, 1}) == Vec3{-1, 0, 1});
        CHECK(rt::reflected_direction({0, 0, 1}, {0, 0, 1}) == Vec3{0, 0, 1});
        const Vec3 c = rt::normalize(Vec3{0.3, -0.4, 0.5});
        CHECK(rt::norm(rt::reflected_direction(c, rt::normalize(Vec3{1, 2, 3}))) == doctest::Approx(1.0));
    }
    TEST_CASE("a mirror facing a coloured wall shows the wall; with depth 0 it stays dark") {
        rt::Scene scene(rt::Camera({-10, 0, 0}, {0, 0, 0}, 0.25 * rt::pi));
        scene.add(rt::Plane({-1, 0, 0}, 5.0, {.color = {0, 1, 0}}));  // the wall x = 5, facing -x
        const Vec3 p{0, 0, 0}, n{1, 0, 0}, c{1, 0, 0};                  // mirror at the origin facing +x
        CHECK(rt::reflection_shader(c, n, p, scene, 3) == Vec3{0, 1, 0});
        CHECK(rt::reflection_shader(-c, -n, p, scene, 3) == Vec3{0, 0, 0});  // faces away: sees nothing
        // The shader follows mirrors only while depth > 0.
        rt::Scene mirror_room = scene;
        mirror_room.add(rt::Sphere({-3, 0, 0}, 1.0, {.color = {1, 1, 1}, .ambient = 0.0, .reflection = 1.0}));
        const rt::SceneObject& ball = mirror_room.objects[1];
        CHECK(ball.shader({-2, 0, 0}, {1, 0, 0}, mirror_room, 1) == Vec3{0, 1, 0});
        CHECK(ball.shader({-2, 0, 0}, {1, 0, 0}, mirror_room, 0) == Vec3{0, 0, 0});
    }
}
