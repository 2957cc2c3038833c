// A three-component vector of any floating-point type, for the kernels of
// the stress suite (float, double, long double and the oracle's Wide).
#pragma once

#include <cmath>

#include "core/vec3.h"

namespace rt::stress {

template <typename T>
struct V3 {
    T x{}, y{}, z{};
    T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

template <typename T> V3<T> operator+(const V3<T>& a, const V3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <typename T> V3<T> operator-(const V3<T>& a, const V3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <typename T> V3<T> operator*(T s, const V3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <typename T> T dot(const V3<T>& a, const V3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A Vec3 rounded to T (or widened, for the oracle).
template <typename T> V3<T> as(const Vec3& a) { return {T(a.x), T(a.y), T(a.z)}; }
template <typename T> Vec3 to_vec3(const V3<T>& a) { return {double(a.x), double(a.y), double(a.z)}; }

}  // namespace rt::stress
