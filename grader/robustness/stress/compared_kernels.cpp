#include "grader/robustness/stress/compared_kernels.h"

#include <limits>
#include <string>

#include "grader/robustness/stress/naive_kernels.h"
#include "grader/robustness/stress/robust_kernels.h"
#include "grader/robustness/stress/vec.h"

namespace rt::stress {

namespace {

// The kernels as std::functions over the objects, for a precision T.
template <typename T, typename Family>
Kernels make_kernels(const std::string& name, Family) {
    Kernels k;
    k.name = name;
    k.digits = std::numeric_limits<T>::digits;
    k.sphere = [](const Sphere& s, const Vec3& v, const Vec3& w) {
        return double(Family::sphere(as<T>(v), as<T>(w), as<T>(s.m), T(s.r)));
    };
    k.plane = [](const Plane& p, const Vec3& v, const Vec3& w) {
        return double(Family::plane(as<T>(v), as<T>(w), as<T>(p.n), T(p.d)));
    };
    k.box = [](const Box& b, const Vec3& v, const Vec3& w) {
        return double(Family::box(as<T>(v), as<T>(w), as<T>(b.lower), as<T>(b.upper)));
    };
    k.box_normal = [](const Box& b, const Vec3& p) {
        return to_vec3(Family::box_normal(as<T>(p), as<T>(b.lower), as<T>(b.upper)));
    };
    return k;
}

template <typename T> struct NaiveFamily {
    static T sphere(const V3<T>& v, const V3<T>& w, const V3<T>& m, T r) { return naive::sphere(v, w, m, r); }
    static T plane(const V3<T>& v, const V3<T>& w, const V3<T>& n, T d) { return naive::plane(v, w, n, d); }
    static T box(const V3<T>& v, const V3<T>& w, const V3<T>& a, const V3<T>& b) { return naive::box(v, w, a, b); }
    static V3<T> box_normal(const V3<T>& p, const V3<T>& a, const V3<T>& b) { return naive::box_normal(p, a, b); }
};
template <typename T> struct RobustFamily {
    static T sphere(const V3<T>& v, const V3<T>& w, const V3<T>& m, T r) { return robust::sphere(v, w, m, r); }
    static T plane(const V3<T>& v, const V3<T>& w, const V3<T>& n, T d) { return robust::plane(v, w, n, d); }
    static T box(const V3<T>& v, const V3<T>& w, const V3<T>& a, const V3<T>& b) { return robust::box(v, w, a, b); }
    static V3<T> box_normal(const V3<T>& p, const V3<T>& a, const V3<T>& b) { return robust::box_normal(p, a, b); }
};

}  // namespace

Kernels naive_kernels(int digits) {
    if (digits <= 24) return make_kernels<float>("naive float", NaiveFamily<float>{});
    if (digits <= 53) return make_kernels<double>("naive double", NaiveFamily<double>{});
    return make_kernels<long double>("naive long double", NaiveFamily<long double>{});
}

Kernels robust_kernels(int digits) {
    if (digits <= 24) return make_kernels<float>("robust float", RobustFamily<float>{});
    if (digits <= 53) return make_kernels<double>("robust double", RobustFamily<double>{});
    return make_kernels<long double>("robust long double", RobustFamily<long double>{});
}

}  // namespace rt::stress
