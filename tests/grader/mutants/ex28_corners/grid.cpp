// Mutant: each object only in the cells of its two corners (exercise 28).
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"

namespace rt {

#include "tests/grader/right_cell_of.inc"

void fill_grid(Grid& grid, const Scene& scene) {
    for (std::size_t place = 0; place < scene.objects.size(); ++place) {
        const std::optional<Bounds> box = bounds_of(scene.objects[place]);
        if (!box) continue;
        const Cell low = cell_of(grid, box->lower), high = cell_of(grid, box->upper);
        grid.objects_in(low).push_back(int(place));  // MISTAKE: the cells between are left out
        if (grid.index(high) != grid.index(low)) grid.objects_in(high).push_back(int(place));
    }
}

#include "tests/grader/right_grid_nearest.inc"

}  // namespace rt
