#include <doctest/doctest.h>

#include <cmath>

#include "core/camera.h"
#include "core/error.h"

using rt::Camera;
using rt::Vec3;

namespace {
void check_close(const Vec3& a, const Vec3& b, double tolerance = 1e-12) {
    INFO("got " << a << ", expected " << b);
    CHECK(rt::norm(a - b) <= tolerance);
}
}  // namespace

TEST_SUITE("camera") {
    TEST_CASE("the frame of the course's camera looking along +x") {
        const Camera camera({-1, 0, 1}, {0, 0, 1}, 0.25 * rt::pi);
        CHECK(camera.direction() == Vec3{1, 0, 0});
        check_close(camera.width(), {0, -1, 0});  // right in the image is -y
        check_close(camera.height(), {0, 0, -1}); // rows run downwards
        CHECK(camera.pixelsize() == doctest::Approx(2.0 * std::tan(0.125 * rt::pi) / 640));
    }

    TEST_CASE("rays: the centre, the corners, and the field of view") {
        const Camera camera({-1, 0, 1}, {0, 0, 1}, 0.5 * rt::pi, 4, 2);  // 90 degrees wide
        const double ps = camera.pixelsize();
        CHECK(ps == doctest::Approx(0.5));  // 2 tan(45°) / 4
        // Pixel (0, 0) is top left: 1.5 pixels left and 0.5 pixels up of the centre.
        const rt::Ray top_left = camera.ray(0, 0);
        CHECK(top_left.v == Vec3{-1, 0, 1});
        check_close(top_left.w, {1, 1.5 * ps, 0.5 * ps});
        check_close(camera.ray(1, 3).w, {1, -1.5 * ps, -0.5 * ps});
        // The outer pixel edges are at ±tan(45°) = ±1: the horizontal angle is 90°.
        CHECK(2.0 * ps == doctest::Approx(1.0));
    }

    TEST_CASE("another resolution keeps the horizontal field of view") {
        const Camera camera({0, 0, 0}, {1, 1, 0}, 0.25 * rt::pi);
        const Camera big = camera.with_resolution(1920, 1440);
        CHECK(big.pixels_x() == 1920);
        CHECK(big.pixels_y() == 1440);
        CHECK(big.pixelsize() * 1920 == doctest::Approx(camera.pixelsize() * 640));
        check_close(big.ray(0, 0).w, camera.ray(0, 0).w, 2e-3);  // the same corner, within a pixel
    }

    TEST_CASE("looking straight down or up: a documented, continuous fallback") {
        // Vertical views use the limit of a view tilted slightly towards +y:
        // the image's right is +x; looking down, +y is at the top of the image.
        const Camera down({0, 0, 10}, {0, 0, 0}, 0.25 * rt::pi);
        check_close(down.direction(), {0, 0, -1});
        check_close(down.width(), {1, 0, 0});
        check_close(down.height(), {0, -1, 0});
        CHECK(rt::is_finite(down.ray(0, 0).w));
        CHECK(down.ray(0, 320).w.y > 0.0);  // top row sees +y

        const Camera up({0, 0, 0}, {0, 0, 5}, 0.25 * rt::pi);
        check_close(up.width(), {1, 0, 0});
        check_close(up.height(), {0, 1, 0});

        // Below the threshold but not exactly vertical: the frame stays orthonormal.
        const Camera almost({0, 0, 10}, {3e-9, 1e-9, 0}, 0.25 * rt::pi);
        CHECK(std::fabs(rt::dot(almost.width(), almost.direction())) < 1e-15);
        CHECK(std::fabs(rt::dot(almost.height(), almost.direction())) < 1e-15);
        CHECK(rt::norm(almost.width()) == doctest::Approx(1.0).epsilon(1e-15));

        // Agrees with the course's formula for a view tilted towards +y by a tiny angle.
        const Camera nearly_down({0, 0, 10}, {0, 1e-6, 0}, 0.25 * rt::pi);
        check_close(nearly_down.width(), down.width(), 1e-9);
        check_close(nearly_down.height(), down.height(), 1e-6);
    }

    TEST_CASE("bad cameras are refused with a message") {
        CHECK_THROWS_WITH_AS(Camera({1, 2, 3}, {1, 2, 3}, 0.25 * rt::pi), doctest::Contains("equals the position"),
                             rt::SceneError);
        CHECK_THROWS_AS(Camera({0, 0, 0}, {1, 0, 0}, 0.0), rt::SceneError);
        CHECK_THROWS_AS(Camera({0, 0, 0}, {1, 0, 0}, rt::pi), rt::SceneError);
        CHECK_THROWS_AS(Camera({0, 0, 0}, {1, 0, 0}, 1.0, 0, 10), rt::SceneError);
        CHECK_THROWS_AS(Camera({0, 0, std::nan("")}, {1, 0, 0}, 1.0), rt::SceneError);
        CHECK_THROWS_AS(Camera({0, 0, 0}, {rt::inf, 0, 0}, 1.0), rt::SceneError);
    }
}
