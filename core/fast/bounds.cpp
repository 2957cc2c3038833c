#include "core/fast/bounds.h"

#include <type_traits>
#include <variant>

namespace rt {

std::optional<Bounds> bounds_of(const SceneObject& object) {
    return std::visit(
        [](const auto& shape) -> std::optional<Bounds> {
            using Shape = std::decay_t<decltype(shape)>;
            if constexpr (std::is_same_v<Shape, Sphere>) {
                const Vec3 r{shape.r, shape.r, shape.r};
                return Bounds{shape.m - r, shape.m + r};
            } else if constexpr (std::is_same_v<Shape, Box>) {
                return Bounds{shape.lower, shape.upper};
            } else {
                return std::nullopt;  // a plane reaches to infinity
            }
        },
        object.shape());
}

Bounds padded(const Bounds& b, double margin) {
    const Vec3 m{margin, margin, margin};
    return {b.lower - m, b.upper + m};
}

}  // namespace rt
