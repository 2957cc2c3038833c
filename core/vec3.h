// Vectors in space: the one data type the whole ray tracer is built on.
//
// A Vec3 is three doubles. It stands for a point, a direction or a colour
// (red, green, blue in [0, 1]), exactly like the numpy arrays of the Python
// course. The operations are the ones of school vector geometry:
//
//   a + b, a - b, -a          sum, difference, opposite vector
//   s * a, a * s, a / s       multiplication / division by a number
//   a * b                     component-wise product (used to tint colours)
//   dot(a, b)                 scalar product  a·b
//   cross(a, b)               vector product  a×b
//   norm(a)                   length |a|
//   normalize(a)              a / |a|, the unit vector in the direction of a
//
// Every operation is written out component by component in a fixed order, so
// that the results are the same on every compiler and processor (the build
// also forbids fused multiply-add, see CMakeLists.txt).
#pragma once

#include <cmath>
#include <limits>
#include <ostream>

namespace rt {

// "No hit": intersect() returns this when a ray misses an object.
inline constexpr double inf = std::numeric_limits<double>::infinity();
inline constexpr double pi = 3.14159265358979323846;

struct Vec3 {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;

    // Component i (0 = x, 1 = y, 2 = z), for code that loops over the axes.
    constexpr double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }

    constexpr Vec3& operator+=(const Vec3& b) {
        x += b.x;
        y += b.y;
        z += b.z;
        return *this;
    }
    constexpr Vec3& operator-=(const Vec3& b) {
        x -= b.x;
        y -= b.y;
        z -= b.z;
        return *this;
    }
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vec3 operator/(const Vec3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }

// Component-wise product, as numpy's `*` on two arrays: (a.x*b.x, a.y*b.y, a.z*b.z).
constexpr Vec3 operator*(const Vec3& a, const Vec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

constexpr bool operator==(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// Scalar product a·b = |a| |b| cos(angle between a and b).
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Vector product a×b: perpendicular to a and b, right-handed.
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Length |a| = sqrt(a·a).
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// The unit vector a / |a|. The zero vector has no direction: the result is NaN.
inline Vec3 normalize(const Vec3& a) { return a / norm(a); }

// True if no component is NaN or infinite.
inline bool is_finite(const Vec3& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

// Prints (x, y, z): used by tests and error messages.
inline std::ostream& operator<<(std::ostream& out, const Vec3& a) {
    return out << '(' << a.x << ", " << a.y << ", " << a.z << ')';
}

}  // namespace rt
