// Mutant: the cell's indices not kept inside the grid (exercise 27).
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"

namespace rt {

Cell cell_of(const Grid& grid, const Vec3& p) {
    return {int(std::floor((p.x - grid.box.lower.x) / grid.cell_size.x)),  // MISTAKE: may be -1 or n
            int(std::floor((p.y - grid.box.lower.y) / grid.cell_size.y)),
            int(std::floor((p.z - grid.box.lower.z) / grid.cell_size.z))};
}

#include "tests/grader/right_fill_grid.inc"
#include "tests/grader/right_grid_nearest.inc"

}  // namespace rt
