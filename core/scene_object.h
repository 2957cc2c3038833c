// One object of a scene: a sphere, a plane, a box, a cylinder, a cone, or
// any of them under an affine map (Transformed).
//
// The engine keeps the objects of a scene in one list. Each entry holds one
// of the shapes (a std::variant) and passes every question on to it:
// obj.intersect(v, w) calls Sphere::intersect, Plane::intersect, ...,
// whichever obj holds. This is the Python course's "every
// object has intersect, get_normal and shader", without virtual functions.
#pragma once

#include <cstdint>
#include <variant>

#include "core/box.h"
#include "core/cone.h"
#include "core/cylinder.h"
#include "core/plane.h"
#include "core/sphere.h"
#include "core/transformed.h"
#include "core/vec3.h"

namespace rt {

struct Scene;

// How many times SceneObject::intersect has been called on this thread: the
// work of a search, as `render --grid` and the grader's checks of sheet 13
// count it. Only SceneObject counts; nobody else can change the number.
class IntersectCounter {
public:
    static std::uint64_t calls() { return calls_; }

private:
    friend class SceneObject;
    static inline thread_local std::uint64_t calls_ = 0;
};

class SceneObject {
public:
    // The order is part of the grader's wire format and reference manifest:
    // new shapes go at the end.
    using Shape = std::variant<Sphere, Plane, Box, Cylinder, Cone, Transformed>;

    SceneObject(const Sphere& s) : shape_(s) {}
    SceneObject(const Plane& p) : shape_(p) {}
    SceneObject(const Box& b) : shape_(b) {}
    SceneObject(const Cylinder& c) : shape_(c) {}
    SceneObject(const Cone& c) : shape_(c) {}
    SceneObject(const Transformed& t) : shape_(t) {}

    // The nearest t > 0 at which the ray v + t*w enters this object, or rt::inf.
    double intersect(const Vec3& v, const Vec3& w) const {
        ++IntersectCounter::calls_;
        return std::visit([&](const auto& s) { return s.intersect(v, w); }, shape_);
    }

    // The outward unit normal at the point p on this object.
    Vec3 get_normal(const Vec3& p) const {
        return std::visit([&](const auto& s) { return s.get_normal(p); }, shape_);
    }

    // Colour and weights (color, ambient, diffuse, reflection).
    const Object& look() const {
        return std::visit([](const auto& s) -> const Object& { return s; }, shape_);
    }

    // The colour seen at the point p of this object when looking along -c
    // (c points back to where the ray came from). depth is how many more
    // mirror reflections may follow. Defined in shading.cpp.
    Vec3 shader(const Vec3& p, const Vec3& c, const Scene& scene, int depth) const;

    const Shape& shape() const { return shape_; }

private:
    Shape shape_;
};

}  // namespace rt
