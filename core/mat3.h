// A 3 x 3 matrix for the affine maps of sheet 11: x -> A x + b turns,
// stretches and shears an object (A) and moves it (b).
//
//   Mat3 A = Mat3::rotation({0, 0, 1}, 0.5);   A * x         the matrix times a vector
//   A * B            the product (first B, then A)
//   transpose(A)     rows and columns swapped
//   inverse(A)       A⁻¹, given: it undoes A (A⁻¹ A x = x)
//
// The inverse is given, not an exercise: inverting a 3 x 3 matrix by hand is
// arithmetic (Cramer's rule), and a slip there would hide the geometry the
// sheet is about. Its formula is below, to read.
#pragma once

#include <cmath>

#include "core/vec3.h"

namespace rt {

struct Mat3 {
    // The three rows: A * x = (row[0]·x, row[1]·x, row[2]·x).
    Vec3 row[3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};  // the identity unless given

    constexpr double operator()(int i, int k) const { return row[i][k]; }
    constexpr double& operator()(int i, int k) { return row[i][k]; }

    // The matrix whose columns are the images of the unit vectors e1, e2, e3.
    static constexpr Mat3 columns(const Vec3& c1, const Vec3& c2, const Vec3& c3) {
        return {{{c1.x, c2.x, c3.x}, {c1.y, c2.y, c3.y}, {c1.z, c2.z, c3.z}}};
    }
    // Stretching by sx, sy, sz along the axes.
    static constexpr Mat3 scaling(double sx, double sy, double sz) { return {{{sx, 0, 0}, {0, sy, 0}, {0, 0, sz}}}; }
    // Turning by `angle` (radians) about the unit vector `axis`, counter-clockwise
    // seen from its tip (Rodrigues' formula).
    static Mat3 rotation(const Vec3& axis, double angle) {
        const Vec3 k = normalize(axis);
        const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
        return {{{t * k.x * k.x + c, t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y},
                 {t * k.x * k.y + s * k.z, t * k.y * k.y + c, t * k.y * k.z - s * k.x},
                 {t * k.x * k.z - s * k.y, t * k.y * k.z + s * k.x, t * k.z * k.z + c}}};
    }
};

constexpr Vec3 operator*(const Mat3& A, const Vec3& x) { return {dot(A.row[0], x), dot(A.row[1], x), dot(A.row[2], x)}; }

constexpr Mat3 transpose(const Mat3& A) {
    return {{{A(0, 0), A(1, 0), A(2, 0)}, {A(0, 1), A(1, 1), A(2, 1)}, {A(0, 2), A(1, 2), A(2, 2)}}};
}

constexpr Mat3 operator*(const Mat3& A, const Mat3& B) {
    const Mat3 Bt = transpose(B);
    Mat3 C;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) C(i, k) = dot(A.row[i], Bt.row[k]);
    return C;
}

constexpr bool operator==(const Mat3& A, const Mat3& B) {
    return A.row[0] == B.row[0] && A.row[1] == B.row[1] && A.row[2] == B.row[2];
}

// det A = row0 · (row1 × row2): the volume factor of the map.
constexpr double determinant(const Mat3& A) { return dot(A.row[0], cross(A.row[1], A.row[2])); }

// A⁻¹ by Cramer's rule: its columns are row1 × row2, row2 × row0 and
// row0 × row1, divided by det A. Every entry is NaN when det A is 0 (no
// inverse): the Transformed object refuses such a map before it gets here.
inline Mat3 inverse(const Mat3& A) {
    const double det = determinant(A);
    return Mat3::columns(cross(A.row[1], A.row[2]) / det, cross(A.row[2], A.row[0]) / det,
                         cross(A.row[0], A.row[1]) / det);
}

}  // namespace rt
