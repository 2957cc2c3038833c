// Axis-parallel bounding boxes: the simplest shape that encloses an object.
//
// The acceleration structure (bvh.h) sorts objects by their bounding boxes.
// A ray that misses a box misses everything inside it, so the objects in it
// need not be asked at all.
#pragma once

#include <algorithm>
#include <optional>

#include "core/scene_object.h"
#include "core/vec3.h"

namespace rt {

struct Bounds {
    Vec3 lower{inf, inf, inf};     // empty: lower > upper
    Vec3 upper{-inf, -inf, -inf};

    void extend(const Bounds& b) {
        lower = {std::min(lower.x, b.lower.x), std::min(lower.y, b.lower.y), std::min(lower.z, b.lower.z)};
        upper = {std::max(upper.x, b.upper.x), std::max(upper.y, b.upper.y), std::max(upper.z, b.upper.z)};
    }
    void extend(const Vec3& p) { extend(Bounds{p, p}); }
    Vec3 centre() const { return 0.5 * (lower + upper); }
    Vec3 size() const { return upper - lower; }
    bool empty() const { return !(lower.x <= upper.x && lower.y <= upper.y && lower.z <= upper.z); }

    // Half the surface area: what the chance of a random ray hitting the box
    // is proportional to (the build's cost model needs only ratios).
    double half_area() const {
        if (empty()) return 0.0;
        const Vec3 s = size();
        return s.x * s.y + s.y * s.z + s.z * s.x;
    }
};

// The box around a sphere or a box; nothing for a plane, which is unbounded.
std::optional<Bounds> bounds_of(const SceneObject& object);

// The box grown by `margin` on every side.
Bounds padded(const Bounds& b, double margin);

}  // namespace rt
