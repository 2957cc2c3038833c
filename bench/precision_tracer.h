// A second, bench-only tracer for the time-against-error study: the
// course's shading with the number type (float or double) and the kernels
// (naive = the course's formulas, robust = the numerically stable ones) as
// template parameters. One thread, the plain scan: the time differences
// between its variants come from the arithmetic alone.
//
// The robust kernels here are this benchmark's own stand-ins (the stable
// quadratic formula, a shadow tolerance that scales with the precision);
// the numerics issue puts robust kernels into reference/, and the "fast"
// configurations of the study measure whatever reference/ holds.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/image.h"
#include "core/renderer.h"
#include "core/scene.h"

namespace rt::bench {

template <typename T>
struct V3 {
    T x, y, z;
    V3 operator+(const V3& b) const { return {x + b.x, y + b.y, z + b.z}; }
    V3 operator-(const V3& b) const { return {x - b.x, y - b.y, z - b.z}; }
    V3 operator-() const { return {-x, -y, -z}; }
    V3 operator*(T s) const { return {x * s, y * s, z * s}; }
    V3 operator*(const V3& b) const { return {x * b.x, y * b.y, z * b.z}; }
    V3 operator/(T s) const { return {x / s, y / s, z / s}; }
    T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};
template <typename T>
T dot(const V3<T>& a, const V3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <typename T>
V3<T> unit(const V3<T>& a) { return a / std::sqrt(dot(a, a)); }  // as rt::normalize
template <typename T>
V3<T> cast(const Vec3& a) { return {T(a.x), T(a.y), T(a.z)}; }

template <typename T, bool robust>
class PrecisionTracer {
public:
    explicit PrecisionTracer(const Scene& scene) : scene_(scene) {
        for (const SceneObject& o : scene.objects) objects_.push_back(flatten(o));
        for (const Vec3& l : scene.lights) lights_.push_back(cast<T>(l));
    }

    Image render() const {
        const Camera& camera = scene_.camera;
        Image image(camera.pixels_x(), camera.pixels_y());
        for (int i = 0; i < image.height; ++i)
            for (int j = 0; j < image.width; ++j) {
                const Ray ray = camera.ray(i, j);
                const V3<T> c = trace(cast<T>(ray.v), cast<T>(ray.w), max_recursion_depth);
                const Vec3 e = expose(Vec3{double(c.x), double(c.y), double(c.z)}, scene_.photo_exposure);
                std::uint8_t* out = image.pixel(i, j);
                out[0] = to_8bit(e.x), out[1] = to_8bit(e.y), out[2] = to_8bit(e.z);
            }
        return image;
    }

private:
    static constexpr T inf_t = std::numeric_limits<T>::infinity();
    enum class Kind { sphere, plane, box };
    struct Flat {
        Kind kind;
        V3<T> a, b;  // sphere: centre, -; plane: n, -; box: lower, upper
        T r;         // sphere: radius; plane: d
        V3<T> color;
        T ambient, diffuse, reflection;
    };

    static Flat flatten(const SceneObject& o) {
        const Object& look = o.look();
        Flat f{Kind::sphere, {}, {}, T(0), cast<T>(look.color), T(look.ambient), T(look.diffuse), T(look.reflection)};
        if (const auto* s = std::get_if<Sphere>(&o.shape())) f.kind = Kind::sphere, f.a = cast<T>(s->m), f.r = T(s->r);
        if (const auto* p = std::get_if<Plane>(&o.shape())) f.kind = Kind::plane, f.a = cast<T>(p->n), f.r = T(p->d);
        if (const auto* b = std::get_if<Box>(&o.shape())) f.kind = Kind::box, f.a = cast<T>(b->lower), f.b = cast<T>(b->upper);
        return f;
    }

    static T sphere(const Flat& s, const V3<T>& v, const V3<T>& w) {
        const V3<T> mv = v - s.a;
        const T a = dot(w, w);
        T t0, t1;
        if constexpr (robust) {
            // Half b, and the discriminant from the distance of the line to
            // the centre: no cancellation of two large, nearly equal terms.
            const T bh = dot(w, mv);
            const V3<T> f = mv - w * (bh / a);
            const T disc = a * (s.r * s.r - dot(f, f));
            if (disc < T(0)) return inf_t;
            const T q = -(bh + std::copysign(std::sqrt(disc), bh));
            const T c = dot(mv, mv) - s.r * s.r;
            t0 = q / a, t1 = c / q;
            if (t1 < t0) std::swap(t0, t1);
        } else {
            const T b = T(2) * dot(w, mv);
            const T c = dot(mv, mv) - s.r * s.r;
            const T disc = b * b - T(4) * a * c;
            if (disc < T(0)) return inf_t;
            t0 = (-b - std::sqrt(disc)) / (T(2) * a);
            t1 = (-b + std::sqrt(disc)) / (T(2) * a);
        }
        if (t0 > T(0) && dot(v + w * t0 - s.a, w) < T(0)) return t0;
        if (t1 > T(0) && dot(v + w * t1 - s.a, w) < T(0)) return t1;
        return inf_t;
    }

    static T plane(const Flat& p, const V3<T>& v, const V3<T>& w) {
        const T nw = dot(p.a, w);
        if (nw < T(0)) {
            const T s = -(p.r + dot(p.a, v)) / nw;
            if (s > T(0)) return s;
        }
        return inf_t;
    }

    static T box(const Flat& b, const V3<T>& v, const V3<T>& w) {
        T tmin = -inf_t, tmax = inf_t;
        for (int i = 0; i < 3; ++i) {
            if (w[i] == T(0)) {
                if (v[i] <= b.a[i] || b.b[i] <= v[i]) return inf_t;
                continue;
            }
            const T tp = (b.a[i] - v[i]) / w[i], tq = (b.b[i] - v[i]) / w[i];
            tmin = std::max(tmin, std::min(tp, tq));
            tmax = std::min(tmax, std::max(tp, tq));
        }
        return tmin <= tmax && T(0) < tmin ? tmin : inf_t;
    }

    static T intersect(const Flat& o, const V3<T>& v, const V3<T>& w) {
        switch (o.kind) {
            case Kind::sphere: return sphere(o, v, w);
            case Kind::plane: return plane(o, v, w);
            default: return box(o, v, w);
        }
    }

    static V3<T> normal(const Flat& o, const V3<T>& p) {
        if (o.kind == Kind::sphere) return unit(p - o.a);
        if (o.kind == Kind::plane) return unit(o.a);
        const V3<T> c = (o.a + o.b) * T(0.5), e = o.b - o.a;
        const V3<T> q{(p.x - c.x) / e.x, (p.y - c.y) / e.y, (p.z - c.z) / e.z};
        int k = 0;
        for (int i = 1; i < 3; ++i)
            if (std::fabs(q[i]) > std::fabs(q[k])) k = i;
        V3<T> n{T(0), T(0), T(0)};
        const T sign = q[k] > T(0) ? T(1) : (q[k] < T(0) ? T(-1) : T(0));
        (k == 0 ? n.x : (k == 1 ? n.y : n.z)) = sign;
        return n;
    }

    struct Hit {
        const Flat* object = nullptr;
        T t = std::numeric_limits<T>::infinity();
    };

    Hit nearest(const V3<T>& v, const V3<T>& w) const {
        Hit best;
        for (const Flat& o : objects_) {
            const T t = intersect(o, v, w);
            if (t < best.t) best = {&o, t};
        }
        return best;
    }

    bool reaches(const V3<T>& light, const V3<T>& p, const Flat& self) const {
        const Hit first = nearest(light, p - light);
        if (first.object != &self) return false;
        // naive: the course's fixed 1e-10; robust: a tolerance that grows
        // with the rounding of the number type and with how far from the
        // origin the scene lies compared with the light's distance.
        if constexpr (robust) {
            const T reach = std::sqrt(dot(p - light, p - light));
            const T size = std::sqrt(dot(light, light)) + std::sqrt(dot(p, p));
            return first.t > T(1) - T(64) * std::numeric_limits<T>::epsilon() * (T(1) + size / reach);
        } else {
            return first.t + T(1e-10) > T(1);
        }
    }

    V3<T> shade(const Flat& o, const V3<T>& p, const V3<T>& c_in, int depth) const {
        const V3<T> c = unit(c_in), n = normal(o, p);
        V3<T> color = o.color * o.ambient;
        if (o.diffuse > T(0))
            for (const V3<T>& light : lights_) {
                if (!reaches(light, p, o)) continue;
                const V3<T> l = -unit(p - light);
                color = color + o.color * (o.diffuse * std::max(T(0), dot(n, l)));
            }
        if (o.reflection > T(0) && depth > 0) {
            const V3<T> r = n * (T(2) * dot(n, c)) - c;
            color = color + (trace(p, r, depth - 1) * o.reflection) * o.color;  // the shader's order
        }
        return color;
    }

    V3<T> trace(const V3<T>& v, const V3<T>& w, int depth) const {
        const Hit hit = nearest(v, w);
        if (!hit.object) return {T(0), T(0), T(0)};
        return shade(*hit.object, v + w * hit.t, -w, depth);
    }

    const Scene& scene_;
    std::vector<Flat> objects_;
    std::vector<V3<T>> lights_;
};

}  // namespace rt::bench
