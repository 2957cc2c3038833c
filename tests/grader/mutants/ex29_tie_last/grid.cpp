// Mutant: on equal t the later object wins (exercise 29).
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"

namespace rt {

#include "tests/grader/right_cell_of.inc"
#include "tests/grader/right_fill_grid.inc"

Obstacle grid_nearest(const Grid& grid, const Scene& scene, const Vec3& v, const Vec3& w) {
    Obstacle best;
    auto ask = [&](int place) {
        const double t = scene.objects[std::size_t(place)].intersect(v, w);
        const int best_place = best.object ? int(best.object - scene.objects.data()) : -1;
        (void)best_place;
        if (t <= best.t && t < inf) best = {&scene.objects[std::size_t(place)], t};  // MISTAKE: <=
    };
    for (int place : grid.unbounded) ask(place);
    double t_in, t_out;
    if (!ray_through_box(grid.box, v, w, t_in, t_out) || t_out <= 0.0) return best;
    const double t_start = std::max(t_in, 0.0);
    if (t_start > best.t) return best;
    const Cell start = cell_of(grid, v + t_start * w);
    int cell[3] = {start.i, start.j, start.k};
    const int n[3] = {grid.nx, grid.ny, grid.nz};
    int step[3];
    double t_next[3], t_delta[3];
    for (int a = 0; a < 3; ++a) {
        step[a] = w[a] > 0.0 ? 1 : (w[a] < 0.0 ? -1 : 0);
        if (step[a] == 0) {
            t_next[a] = t_delta[a] = inf;
            continue;
        }
        const double wall = grid.box.lower[a] + (cell[a] + (step[a] > 0 ? 1 : 0)) * grid.cell_size[a];
        t_next[a] = (wall - v[a]) / w[a];
        t_delta[a] = grid.cell_size[a] / std::fabs(w[a]);
    }
    for (;;) {
        for (int place : grid.objects_in({cell[0], cell[1], cell[2]})) ask(place);
        int a = 0;
        if (t_next[1] < t_next[a]) a = 1;
        if (t_next[2] < t_next[a]) a = 2;
        if (best.t < std::min(t_next[a], t_out) || t_next[a] >= t_out) return best;
        cell[a] += step[a];
        if (cell[a] < 0 || cell[a] >= n[a]) return best;
        t_next[a] += t_delta[a];
    }
}

}  // namespace rt
