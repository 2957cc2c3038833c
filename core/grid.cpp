// The given parts of sheet 13's grid: choosing its cells (make_grid), the
// slab test for its box, and the switch that makes nearest_obstacle use it.
#include "core/grid.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace rt {

namespace {

// The most cells along one axis: a scene of a million objects gets no more
// than 256³ (16.7 million) cells, which still fit in memory.
constexpr int max_cells_per_axis = 256;
// Cells per object: about two (exercise 26 asks why neither 1/10 nor 100).
constexpr double cells_per_object = 2.0;

thread_local const Scene* active_scene = nullptr;
thread_local const Grid* active_grid = nullptr;

}  // namespace

Grid empty_grid(const Scene& scene) {
    Grid grid;
    std::size_t bounded = 0;
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const std::optional<Bounds> b = bounds_of(scene.objects[k]);
        if (!b || b->empty() || !is_finite(b->lower) || !is_finite(b->upper)) {
            grid.unbounded.push_back(int(k));
            continue;
        }
        grid.box.extend(*b);
        ++bounded;
    }
    if (bounded == 0) grid.box = Bounds{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}};
    // Cubes of side s with (size.x / s) (size.y / s) (size.z / s) = cells_per_object * N,
    // as far as the box is not flat; a flat side gets one cell.
    const Vec3 size = grid.box.size();
    const double largest = std::max({size.x, size.y, size.z});
    Vec3 extent = size;
    for (int i = 0; i < 3; ++i) extent[i] = std::max(extent[i], 1e-3 * largest);  // flat sides: a thin slab of cells
    const double volume = extent.x * extent.y * extent.z;
    const double side = std::cbrt(volume / (cells_per_object * double(std::max<std::size_t>(bounded, 1))));
    int* counts[3] = {&grid.nx, &grid.ny, &grid.nz};
    for (int i = 0; i < 3; ++i) {
        const double n = std::ceil(extent[i] / side);
        *counts[i] = size[i] > 0.0 && std::isfinite(n) ? int(std::clamp(n, 1.0, double(max_cells_per_axis))) : 1;
        grid.cell_size[i] = size[i] > 0.0 ? size[i] / *counts[i] : 1.0;  // a flat box: any size, one cell
    }
    grid.cells.assign(std::size_t(grid.nx) * grid.ny * grid.nz, {});
    return grid;
}

Grid make_grid(const Scene& scene) {
    Grid grid = empty_grid(scene);
    fill_grid(grid, scene);
    return grid;
}

bool ray_through_box(const Bounds& box, const Vec3& v, const Vec3& w, double& t_in, double& t_out) {
    t_in = -inf, t_out = inf;
    for (int i = 0; i < 3; ++i) {
        if (w[i] == 0.0) {
            if (!(box.lower[i] <= v[i] && v[i] <= box.upper[i])) return false;  // beside the slab, parallel to it
            continue;
        }
        const double t0 = (box.lower[i] - v[i]) / w[i], t1 = (box.upper[i] - v[i]) / w[i];
        if (std::isnan(t0) || std::isnan(t1)) return false;
        t_in = std::max(t_in, std::min(t0, t1));
        t_out = std::min(t_out, std::max(t0, t1));
    }
    return t_in <= t_out;
}

UseGrid::UseGrid(const Scene& scene, const Grid* grid) : previous_scene_(active_scene), previous_grid_(active_grid) {
    active_scene = &scene;
    active_grid = grid;
}

UseGrid::~UseGrid() {
    active_scene = previous_scene_;
    active_grid = previous_grid_;
}

const Grid* grid_for(const Scene& scene) { return active_scene == &scene ? active_grid : nullptr; }

}  // namespace rt
