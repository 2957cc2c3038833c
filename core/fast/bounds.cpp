#include "core/fast/bounds.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

namespace rt {

namespace {

// The box around two discs with the same unit normal a (the lids of a
// cylinder, the tip and base of a cone): a disc of radius r reaches
// r * sqrt(1 - a_i²) from its centre along axis i.
Bounds disc_pair(const Vec3& centre0, double r0, const Vec3& centre1, double r1, const Vec3& a) {
    Bounds b{centre0, centre0};
    for (int i = 0; i < 3; ++i) {
        const double across = std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
        b.lower[i] = std::min(centre0[i] - r0 * across, centre1[i] - r1 * across);
        b.upper[i] = std::max(centre0[i] + r0 * across, centre1[i] + r1 * across);
    }
    return b;
}

}  // namespace

std::optional<Bounds> bounds_of(const SceneObject& object) {
    return std::visit(
        [](const auto& shape) -> std::optional<Bounds> {
            using Shape = std::decay_t<decltype(shape)>;
            if constexpr (std::is_same_v<Shape, Sphere>) {
                const Vec3 r{shape.r, shape.r, shape.r};
                return Bounds{shape.m - r, shape.m + r};
            } else if constexpr (std::is_same_v<Shape, Box>) {
                return Bounds{shape.lower, shape.upper};
            } else if constexpr (std::is_same_v<Shape, Cylinder>) {
                return disc_pair(shape.c + shape.h0 * shape.a, shape.r, shape.c + shape.h1 * shape.a, shape.r, shape.a);
            } else if constexpr (std::is_same_v<Shape, Cone>) {
                return disc_pair(shape.apex, 0.0, shape.apex + shape.height * shape.a, shape.base_radius(), shape.a);
            } else if constexpr (std::is_same_v<Shape, Transformed>) {
                // The box around the eight mapped corners of the shape's own box.
                const std::optional<Bounds> inner = bounds_of(*shape.shape);
                if (!inner) return std::nullopt;
                Bounds b{shape.b + shape.A * inner->lower, shape.b + shape.A * inner->lower};
                for (int corner = 0; corner < 8; ++corner) {
                    const Vec3 x{(corner & 1) ? inner->upper.x : inner->lower.x, (corner & 2) ? inner->upper.y : inner->lower.y,
                                 (corner & 4) ? inner->upper.z : inner->lower.z};
                    const Vec3 y = shape.A * x + shape.b;
                    for (int i = 0; i < 3; ++i) b.lower[i] = std::min(b.lower[i], y[i]), b.upper[i] = std::max(b.upper[i], y[i]);
                }
                return b;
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
