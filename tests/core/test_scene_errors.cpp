// Every mistake a scene file can make is reported by name.
#include <doctest/doctest.h>

#include <cmath>

#include "core/error.h"
#include "core/scene.h"

using rt::Vec3;

TEST_SUITE("scene errors") {
    TEST_CASE("a sphere needs a radius > 0") {
        CHECK_THROWS_WITH_AS(rt::Sphere({0, 0, 0}, 0.0), doctest::Contains("radius must be > 0"), rt::SceneError);
        CHECK_THROWS_AS(rt::Sphere({0, 0, 0}, -1.0), rt::SceneError);
        CHECK_THROWS_AS(rt::Sphere({0, 0, 0}, std::nan("")), rt::SceneError);
        CHECK_THROWS_AS(rt::Sphere({rt::inf, 0, 0}, 1.0), rt::SceneError);
        CHECK_NOTHROW(rt::Sphere({0, 0, 0}, 1e-6));
    }

    TEST_CASE("a plane needs a normal vector that is not zero") {
        CHECK_THROWS_WITH_AS(rt::Plane({0, 0, 0}, 1.0), doctest::Contains("must not be the zero vector"),
                             rt::SceneError);
        CHECK_THROWS_AS(rt::Plane({0, 0, 1}, rt::inf), rt::SceneError);
        CHECK_NOTHROW(rt::Plane({0, 0, 3}, 1.0));
    }

    TEST_CASE("a box needs lower < upper in every component") {
        CHECK_THROWS_WITH_AS(rt::Box({0, 0, 0}, {1, 1, 0}), doctest::Contains("must be smaller than the upper corner"),
                             rt::SceneError);
        CHECK_THROWS_AS(rt::Box({1, 0, 0}, {0, 1, 1}), rt::SceneError);
        CHECK_THROWS_AS(rt::Box({0, 2, 0}, {1, 1, 1}), rt::SceneError);
        CHECK_NOTHROW(rt::Box({0, 0, 0}, {1, 1, 1}));
    }

    TEST_CASE("colours and weights must be numbers") {
        CHECK_THROWS_AS(rt::Sphere({0, 0, 0}, 1.0, {.ambient = std::nan("")}), rt::SceneError);
        CHECK_THROWS_AS(rt::Box({0, 0, 0}, {1, 1, 1}, {.color = {0, rt::inf, 0}}), rt::SceneError);
    }

    TEST_CASE("lights must be finite, and transformed() checks its scale") {
        rt::Scene scene(rt::Camera({0, 0, 0}, {1, 0, 0}, 1.0));
        CHECK_THROWS_AS(scene.add_light({0, 0, std::nan("")}), rt::SceneError);
        CHECK_THROWS_AS(rt::transformed(scene, 0.0, {}), rt::SceneError);
        CHECK_THROWS_AS(rt::transformed(scene, -2.0, {}), rt::SceneError);
    }

    TEST_CASE("transformed() scales and moves every length") {
        rt::Scene scene(rt::Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * rt::pi));
        scene.add_light({0, 0, 10});
        scene.add(rt::Sphere({5, 0, 1}, 1.0));
        scene.add(rt::Plane({0, 0, 2}, 4.0));  // z = -2
        scene.add(rt::Box({1, 1, 1}, {2, 3, 4}));
        const rt::Scene t = rt::transformed(scene, 10.0, {100, 0, 0});
        CHECK(t.camera.position() == Vec3{90, 0, 10});
        CHECK(t.lights[0] == Vec3{100, 0, 100});
        const auto& sphere = std::get<rt::Sphere>(t.objects[0].shape());
        CHECK(sphere.m == Vec3{150, 0, 10});
        CHECK(sphere.r == 10.0);
        const auto& plane = std::get<rt::Plane>(t.objects[1].shape());
        CHECK(rt::dot(plane.n, Vec3{123, 45, -20}) + plane.d == doctest::Approx(0.0));  // z = -20 now
        const auto& box = std::get<rt::Box>(t.objects[2].shape());
        CHECK(box.lower == Vec3{110, 10, 10});
        CHECK(box.upper == Vec3{120, 30, 40});
    }
}
