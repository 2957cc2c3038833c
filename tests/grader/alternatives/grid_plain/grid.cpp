// Alternative (exercises 27 to 29): the file as the sheet's worked solutions write it, the walk recomputing each wall's t.
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"

namespace rt {

Cell cell_of(const Grid& grid, const Vec3& p) {
    int i = int(std::floor((p.x - grid.box.lower.x) / grid.cell_size.x));
    int j = int(std::floor((p.y - grid.box.lower.y) / grid.cell_size.y));
    int k = int(std::floor((p.z - grid.box.lower.z) / grid.cell_size.z));
    i = std::max(0, std::min(i, grid.nx - 1));
    j = std::max(0, std::min(j, grid.ny - 1));
    k = std::max(0, std::min(k, grid.nz - 1));
    return {i, j, k};
}

void fill_grid(Grid& grid, const Scene& scene) {
    for (int place = 0; place < int(scene.objects.size()); ++place) {
        const std::optional<Bounds> box = bounds_of(scene.objects[place]);
        if (!box) continue;
        const Cell a = cell_of(grid, box->lower), b = cell_of(grid, box->upper);
        for (int i = a.i; i <= b.i; ++i)
            for (int j = a.j; j <= b.j; ++j)
                for (int k = a.k; k <= b.k; ++k) grid.objects_in({i, j, k}).push_back(place);
    }
}

// The t at which the ray crosses the next wall of cell `c` along `axis`.
double next_wall(const Grid& grid, const Vec3& v, const Vec3& w, const Cell& c, int axis) {
    const int index = axis == 0 ? c.i : (axis == 1 ? c.j : c.k);
    if (w[axis] > 0.0) return (grid.box.lower[axis] + (index + 1) * grid.cell_size[axis] - v[axis]) / w[axis];
    if (w[axis] < 0.0) return (grid.box.lower[axis] + index * grid.cell_size[axis] - v[axis]) / w[axis];
    return inf;
}

Obstacle grid_nearest(const Grid& grid, const Scene& scene, const Vec3& v, const Vec3& w) {
    Obstacle best;
    int best_place = -1;
    auto ask = [&](int place) {
        const double t = scene.objects[place].intersect(v, w);
        if (t < best.t || (t == best.t && t < inf && place < best_place)) {
            best = {&scene.objects[place], t};
            best_place = place;
        }
    };
    for (int place : grid.unbounded) ask(place);
    double t_in, t_out;
    if (!ray_through_box(grid.box, v, w, t_in, t_out) || t_out <= 0.0) return best;
    if (std::max(t_in, 0.0) > best.t) return best;
    Cell c = cell_of(grid, v + std::max(t_in, 0.0) * w);
    while (true) {
        for (int place : grid.objects_in(c)) ask(place);
        const double tx = next_wall(grid, v, w, c, 0), ty = next_wall(grid, v, w, c, 1), tz = next_wall(grid, v, w, c, 2);
        const double t_leave = std::min({tx, ty, tz});
        if (best.t < std::min(t_leave, t_out) || t_leave >= t_out) return best;
        if (tx == t_leave) c.i += w.x > 0.0 ? 1 : -1;
        else if (ty == t_leave) c.j += w.y > 0.0 ? 1 : -1;
        else c.k += w.z > 0.0 ? 1 : -1;
        if (c.i < 0 || c.i >= grid.nx || c.j < 0 || c.j >= grid.ny || c.k < 0 || c.k >= grid.nz) return best;
    }
}

}  // namespace rt
