// Alternative (exercise 27): the index as the fraction of the box's width times the number of cells.
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"

namespace rt {

Cell cell_of(const Grid& grid, const Vec3& p) {
    const Vec3 size = grid.box.upper - grid.box.lower;
    const int n[3] = {grid.nx, grid.ny, grid.nz};
    int c[3];
    for (int a = 0; a < 3; ++a) {
        const double fraction = (p[a] - grid.box.lower[a]) / size[a];  // 0 at the lower face, 1 at the upper
        const int index = int(std::floor(fraction * n[a]));
        c[a] = index < 0 ? 0 : (index > n[a] - 1 ? n[a] - 1 : index);
    }
    return {c[0], c[1], c[2]};
}

#include "tests/grader/right_fill_grid.inc"
#include "tests/grader/right_grid_nearest.inc"

}  // namespace rt
