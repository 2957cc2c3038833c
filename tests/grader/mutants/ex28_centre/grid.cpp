// Mutant: each object only in the cell of its centre (exercise 28).
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"

namespace rt {

#include "tests/grader/right_cell_of.inc"

void fill_grid(Grid& grid, const Scene& scene) {
    for (std::size_t place = 0; place < scene.objects.size(); ++place) {
        const std::optional<Bounds> box = bounds_of(scene.objects[place]);
        if (box) grid.objects_in(cell_of(grid, box->centre())).push_back(int(place));  // MISTAKE
    }
}

#include "tests/grader/right_grid_nearest.inc"

}  // namespace rt
