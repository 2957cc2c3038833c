#include <doctest/doctest.h>

#include "core/scene.h"
#include "core/tracer.h"

using rt::Vec3;

namespace {
rt::Scene empty_scene() { return rt::Scene(rt::Camera({-10, 0, 0}, {0, 0, 0}, 0.25 * rt::pi)); }
}  // namespace

TEST_SUITE("nearest obstacle") {
    TEST_CASE("no objects: nothing is hit") {
        const rt::Scene scene = empty_scene();
        const rt::Obstacle hit = rt::nearest_obstacle(scene, {0, 0, 0}, {1, 0, 0});
        CHECK_FALSE(hit);
        CHECK(hit.t == rt::inf);
    }

    TEST_CASE("the nearest of several objects wins, whatever the order") {
        rt::Scene scene = empty_scene();
        scene.add(rt::Sphere({10, 0, 0}, 1.0));  // entered at t = 9
        scene.add(rt::Sphere({5, 0, 0}, 1.0));   // entered at t = 4
        scene.add(rt::Sphere({0, 5, 0}, 1.0));   // off the ray
        const rt::Obstacle hit = rt::nearest_obstacle(scene, {0, 0, 0}, {1, 0, 0});
        REQUIRE(hit);
        CHECK(hit.object == &scene.objects[1]);
        CHECK(hit.t == doctest::Approx(4.0));
    }

    TEST_CASE("on a tie the object listed first wins") {
        rt::Scene scene = empty_scene();
        // Two planes x = 3 facing the ray: both are hit at exactly t = 3.
        scene.add(rt::Plane({-1, 0, 0}, 3.0, {.color = {1, 0, 0}}));
        scene.add(rt::Plane({-2, 0, 0}, 6.0, {.color = {0, 1, 0}}));
        const rt::Obstacle hit = rt::nearest_obstacle(scene, {0, 0, 0}, {1, 0, 0});
        REQUIRE(hit);
        CHECK(hit.t == 3.0);
        CHECK(hit.object == &scene.objects[0]);

        // A box face and a plane in the same place: the box comes first here.
        rt::Scene other = empty_scene();
        other.add(rt::Box({3, -1, -1}, {4, 1, 1}));
        other.add(rt::Plane({-1, 0, 0}, 3.0));
        CHECK(rt::nearest_obstacle(other, {0, 0, 0}, {1, 0, 0}).object == &other.objects[0]);
    }

    TEST_CASE("shadow test: the light reaches a point unless something is in between") {
        rt::Scene scene = empty_scene();
        scene.add(rt::Plane({0, 0, 1}, 0.0));        // the floor z = 0
        scene.add(rt::Sphere({0, 0, 2}, 1.0));       // a ball floating above the origin
        const Vec3 light{0, 0, 10};
        const rt::SceneObject& floor = scene.objects[0];
        const rt::SceneObject& ball = scene.objects[1];
        CHECK_FALSE(rt::light_reaches(scene, light, {0, 0, 0}, floor));  // in the ball's shadow
        CHECK(rt::light_reaches(scene, light, {5, 0, 0}, floor));        // beside the shadow
        CHECK(rt::light_reaches(scene, light, {0, 0, 3}, ball));         // top of the ball
        CHECK_FALSE(rt::light_reaches(scene, light, {0, 0, 1}, ball));   // underside: hidden by the ball itself
    }
}
