#include <doctest/doctest.h>

#include <cmath>

#include "core/vec3.h"

using rt::Vec3;

TEST_SUITE("vec3") {
    TEST_CASE("sum, difference, opposite and multiples") {
        const Vec3 a{1, 2, 3}, b{4, -5, 6};
        CHECK(a + b == Vec3{5, -3, 9});
        CHECK(a - b == Vec3{-3, 7, -3});
        CHECK(-a == Vec3{-1, -2, -3});
        CHECK(2.0 * a == Vec3{2, 4, 6});
        CHECK(a * 2.0 == Vec3{2, 4, 6});
        CHECK(b / 2.0 == Vec3{2, -2.5, 3});
        Vec3 c = a;
        c += b;
        CHECK(c == Vec3{5, -3, 9});
        c -= b;
        CHECK(c == a);
    }

    TEST_CASE("component-wise product tints a colour") {
        const Vec3 purple{148.0 / 255.0, 0.0, 211.0 / 255.0};
        const Vec3 white_light{1, 1, 1};
        CHECK(purple * white_light == purple);
        CHECK(Vec3{0.5, 2, -1} * Vec3{4, 0.25, 3} == Vec3{2, 0.5, -3});
    }

    TEST_CASE("dot product: lengths and right angles") {
        CHECK(rt::dot(Vec3{1, 2, 3}, Vec3{4, 5, 6}) == 32.0);
        CHECK(rt::dot(Vec3{1, 0, 0}, Vec3{0, 7, 0}) == 0.0);
        CHECK(rt::dot(Vec3{3, 4, 0}, Vec3{3, 4, 0}) == 25.0);
    }

    TEST_CASE("cross product is perpendicular and right-handed") {
        CHECK(rt::cross(Vec3{1, 0, 0}, Vec3{0, 1, 0}) == Vec3{0, 0, 1});
        CHECK(rt::cross(Vec3{0, 1, 0}, Vec3{0, 0, 1}) == Vec3{1, 0, 0});
        CHECK(rt::cross(Vec3{0, 0, 1}, Vec3{1, 0, 0}) == Vec3{0, 1, 0});
        const Vec3 a{1, 2, 3}, b{-2, 0.5, 4};
        const Vec3 c = rt::cross(a, b);
        CHECK(rt::dot(c, a) == doctest::Approx(0.0));
        CHECK(rt::dot(c, b) == doctest::Approx(0.0));
        CHECK(rt::cross(b, a) == -c);
        CHECK(rt::cross(a, a) == Vec3{0, 0, 0});
    }

    TEST_CASE("norm and normalize") {
        CHECK(rt::norm(Vec3{3, 4, 12}) == 13.0);
        const Vec3 n = rt::normalize(Vec3{0, -3, 4});
        CHECK(n == Vec3{0, -0.6, 0.8});
        CHECK(rt::norm(rt::normalize(Vec3{1e-150, 2e-150, 0})) == doctest::Approx(1.0));
        CHECK(std::isnan(rt::normalize(Vec3{0, 0, 0}).x));  // documented: no direction
    }

    TEST_CASE("indexing by axis and finiteness") {
        Vec3 a{7, 8, 9};
        CHECK(a[0] == 7);
        CHECK(a[1] == 8);
        CHECK(a[2] == 9);
        a[1] = -1;
        CHECK(a.y == -1);
        CHECK(rt::is_finite(a));
        CHECK_FALSE(rt::is_finite(Vec3{0, rt::inf, 0}));
        CHECK_FALSE(rt::is_finite(Vec3{0, 0, std::nan("")}));
    }
}
