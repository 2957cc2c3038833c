// Alternative (exercise 28): every cell tested against every object's box (slow to build, the same cells).
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"

namespace rt {

#include "tests/grader/right_cell_of.inc"

void fill_grid(Grid& grid, const Scene& scene) {
    for (int k = 0; k < grid.nz; ++k)
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i) {
                const Vec3 low{grid.box.lower.x + i * grid.cell_size.x, grid.box.lower.y + j * grid.cell_size.y,
                               grid.box.lower.z + k * grid.cell_size.z};
                const Vec3 high = low + grid.cell_size;
                for (std::size_t place = 0; place < scene.objects.size(); ++place) {
                    const std::optional<Bounds> box = bounds_of(scene.objects[place]);
                    if (!box) continue;
                    const bool overlaps = box->lower.x <= high.x && box->upper.x >= low.x && box->lower.y <= high.y &&
                                          box->upper.y >= low.y && box->lower.z <= high.z && box->upper.z >= low.z;
                    if (overlaps) grid.objects_in({i, j, k}).push_back(int(place));
                }
            }
}

#include "tests/grader/right_grid_nearest.inc"

}  // namespace rt
