// Mutant: the cells counted from the origin, not from the grid's corner (exercise 27).
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"

namespace rt {

Cell cell_of(const Grid& grid, const Vec3& p) {
    const int n[3] = {grid.nx, grid.ny, grid.nz};
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(std::floor(p[a] / grid.cell_size[a])), 0, n[a] - 1);  // MISTAKE: lower forgotten
    return {c[0], c[1], c[2]};
}

#include "tests/grader/right_fill_grid.inc"
#include "tests/grader/right_grid_nearest.inc"

}  // namespace rt
