// Mutant: rounded to the nearest index instead of floor (exercise 27).
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"

namespace rt {

Cell cell_of(const Grid& grid, const Vec3& p) {
    const int n[3] = {grid.nx, grid.ny, grid.nz};
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(std::lround((p[a] - grid.box.lower[a]) / grid.cell_size[a])), 0, n[a] - 1);  // MISTAKE
    return {c[0], c[1], c[2]};
}

#include "tests/grader/right_fill_grid.inc"
#include "tests/grader/right_grid_nearest.inc"

}  // namespace rt
