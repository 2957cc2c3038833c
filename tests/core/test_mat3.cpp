// The matrix type of sheet 11 (core/mat3.h) and the checks of Transformed's
// constructor: products, transpose, determinant and the given inverse on
// hand-worked matrices, and a singular map refused by name.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/mat3.h"
#include "core/scene_object.h"

using rt::Mat3;
using rt::Vec3;

namespace {

bool near(const Mat3& A, const Mat3& B, double tolerance = 1e-14) {
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            if (std::fabs(A(i, k) - B(i, k)) > tolerance) return false;
    return true;
}

}  // namespace

TEST_SUITE("mat3") {
    TEST_CASE("a matrix times a vector, columns and scaling") {
        const Mat3 A = Mat3::columns({1, 2, 3}, {4, 5, 6}, {7, 8, 10});
        CHECK(A * Vec3{1, 0, 0} == Vec3{1, 2, 3});  // the first column
        CHECK(A * Vec3{0, 0, 1} == Vec3{7, 8, 10});
        CHECK(Mat3::scaling(2, 3, 4) * Vec3{1, 1, 1} == Vec3{2, 3, 4});
        CHECK(Mat3{} * Vec3{5, -6, 7} == Vec3{5, -6, 7});  // the identity
    }

    TEST_CASE("product, transpose and determinant") {
        const Mat3 A = Mat3::columns({1, 2, 3}, {4, 5, 6}, {7, 8, 10});
        const Mat3 B = Mat3::scaling(2, 1, 1);
        CHECK((A * B) * Vec3{1, 1, 1} == A * (B * Vec3{1, 1, 1}));  // first B, then A
        CHECK(transpose(transpose(A)) == A);
        CHECK(transpose(A).row[0] == Vec3{1, 2, 3});
        CHECK(rt::determinant(A) == doctest::Approx(-3.0));
        CHECK(rt::determinant(Mat3::scaling(2, 3, 4)) == doctest::Approx(24.0));
    }

    TEST_CASE("the inverse undoes the matrix") {
        const Mat3 A = Mat3::columns({1, 2, 3}, {4, 5, 6}, {7, 8, 10});
        CHECK(near(inverse(A) * A, Mat3{}));
        CHECK(near(A * inverse(A), Mat3{}));
        CHECK(near(inverse(Mat3::scaling(2, 4, 0.5)), Mat3::scaling(0.5, 0.25, 2)));
    }

    TEST_CASE("a rotation keeps lengths and angles: its inverse is its transpose") {
        const Mat3 R = Mat3::rotation({1, 2, 2}, 0.7);
        CHECK(near(transpose(R) * R, Mat3{}));
        CHECK(rt::determinant(R) == doctest::Approx(1.0));
        const Mat3 quarter = Mat3::rotation({0, 0, 1}, 0.5 * rt::pi);  // x to y, counter-clockwise
        const Vec3 y = quarter * Vec3{1, 0, 0};
        CHECK(y.x == doctest::Approx(0.0));
        CHECK(y.y == doctest::Approx(1.0));
    }

    TEST_CASE("Transformed refuses a map without inverse and numbers that are not finite") {
        const rt::Sphere unit({0, 0, 0}, 1.0);
        CHECK_THROWS_WITH_AS(rt::Transformed(unit, Mat3::scaling(1, 0, 1), {0, 0, 0}),
                             doctest::Contains("has no inverse"), rt::SceneError);
        CHECK_THROWS_AS(rt::Transformed(unit, Mat3{}, {0, rt::inf, 0}), rt::SceneError);
        const rt::Transformed egg(unit, Mat3::scaling(2, 1, 1), {5, 0, 1});
        CHECK(near(egg.A_inv, Mat3::scaling(0.5, 1, 1)));
    }
}
