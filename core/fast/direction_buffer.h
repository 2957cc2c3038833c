// For rays that all start at one point: which objects can a ray from there
// meet at all, depending on its direction?
//
// Every camera ray starts at the camera, every shadow ray at its light. Put
// a cube around that point and cut each of its six faces into a grid of
// cells: the rays through one cell form a narrow pyramid, and only the
// objects whose boxes reach into that pyramid can be hit by those rays.
// A ray then asks only the objects listed for its cell, usually one or two
// instead of all of them. (POV-Ray's "light buffer" and "vista buffer" are
// the same idea.)
//
// The lists err on the side of too many objects, never too few: the answers
// stay exactly those of the plain scan.
#pragma once

#include <cstdint>
#include <vector>

#include "core/fast/bounds.h"
#include "core/scene.h"
#include "core/vec3.h"

namespace rt {

class DirectionBuffer {
public:
    static constexpr int resolution = 32;  // cells along each edge of a cube face

    // The objects that may be hit, in list order.
    struct Candidates {
        const SceneObject* const* begin = nullptr;
        const SceneObject* const* end = nullptr;
        bool known = false;  // false: this cell lists too many; search the whole scene instead
    };

    // origin: where the rays start. boxes[k]: the (padded) box of
    // scene.objects[k], or an empty Bounds for a plane. Cells with more than
    // `longest_list` objects are not listed (known == false).
    DirectionBuffer(const Vec3& origin, const Scene& scene, const std::vector<Bounds>& boxes, std::size_t longest_list);

    const Vec3& origin() const { return origin_; }

    // The objects a ray from origin() in the direction w can meet.
    Candidates candidates(const Vec3& w) const;

private:
    static int cell_of(double u) {  // u in [-1, 1]
        const int k = int((u + 1.0) * (0.5 * resolution));
        return k < 0 ? 0 : (k >= resolution ? resolution - 1 : k);
    }

    // Calls cell(c) for every cell whose rays may meet the box, or the plane.
    template <class Cell>
    void box_cells(const Bounds& box, Cell&& cell) const;
    template <class Cell>
    void plane_cells(const Plane& plane, Cell&& cell) const;

    Vec3 origin_;
    std::vector<std::uint32_t> first_;          // cell c lists entries_[first_[c] .. first_[c+1])
    std::vector<const SceneObject*> entries_;
    std::vector<std::uint8_t> too_long_;        // per cell: 1 if not listed
};

}  // namespace rt
