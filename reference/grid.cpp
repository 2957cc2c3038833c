// Reference solution of exercises 27, 28 and 29: a regular grid and the
// walk of a ray through it (3D-DDA, Amanatides and Woo 1987).
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"

namespace rt {

namespace {

// The index along one axis of the cell that holds the coordinate x, kept
// inside 0 .. n - 1 (also for NaN, which no comparison lets through).
int index_along(double x, double lower, double size, int n) {
    const double cells = std::floor((x - lower) / size);
    if (!(cells >= 0.0)) return 0;
    if (!(cells < double(n))) return n - 1;
    return int(cells);
}

// (t, place) before (t', place')? The plain search's order: the smaller t,
// and on a tie the object listed first.
bool before(double t, int place, const Obstacle& best, const Scene& scene) {
    if (t != best.t) return t < best.t;
    return best.object != nullptr && place < best.object - scene.objects.data();
}

void ask(const Scene& scene, int place, const Vec3& v, const Vec3& w, Obstacle& best) {
    const SceneObject& object = scene.objects[std::size_t(place)];
    const double t = object.intersect(v, w);
    if (t < inf && before(t, place, best, scene)) best = {&object, t};
}

}  // namespace

// Exercise 27. Along each axis the cells are cell_size wide from box.lower:
// the point lies in cell floor((p - lower) / size), the indices kept in the grid.
Cell cell_of(const Grid& grid, const Vec3& p) {
    return {index_along(p.x, grid.box.lower.x, grid.cell_size.x, grid.nx),
            index_along(p.y, grid.box.lower.y, grid.cell_size.y, grid.ny),
            index_along(p.z, grid.box.lower.z, grid.cell_size.z, grid.nz)};
}

// Exercise 28. An object's bounding box reaches from the cell of its lower
// corner to the cell of its upper corner along each axis: every cell of
// that block gets the object.
void fill_grid(Grid& grid, const Scene& scene) {
    for (std::size_t place = 0; place < scene.objects.size(); ++place) {
        const std::optional<Bounds> b = bounds_of(scene.objects[place]);
        if (!b) continue;  // unbounded: in grid.unbounded already
        const Cell low = cell_of(grid, b->lower), high = cell_of(grid, b->upper);
        for (int k = low.k; k <= high.k; ++k)
            for (int j = low.j; j <= high.j; ++j)
                for (int i = low.i; i <= high.i; ++i) grid.objects_in({i, j, k}).push_back(int(place));
    }
}

// Exercise 29. The unbounded objects first; then the ray's part inside the
// grid's box, cell by cell. In each cell the ray is inside from one t to
// the next t at which it crosses a cell wall (t_next per axis, which grows
// by t_delta = cell size / |w_axis| from wall to wall). A hit found in a
// cell counts only if it lies before the ray leaves the cell: an object
// reaching into several cells may be hit further on, where a nearer object
// of a later cell could still come first.
//
// The answer is the plain search's for every ray but one kind: a ray that
// passes exactly through an edge of the cells steps into one of the two
// cells beside the edge first and may miss a box that it only grazes at
// that edge (sheet 13, exercise 30). No scene of the course has such a ray.
Obstacle grid_nearest(const Grid& grid, const Scene& scene, const Vec3& v, const Vec3& w) {
    Obstacle best;
    for (int place : grid.unbounded) ask(scene, place, v, w, best);

    double t_in, t_out;
    if (!ray_through_box(grid.box, v, w, t_in, t_out) || !(t_out > 0.0)) return best;
    const double t_start = std::max(t_in, 0.0);
    if (t_start > best.t) return best;  // a plane comes before the grid

    Cell cell = cell_of(grid, v + t_start * w);
    int* index[3] = {&cell.i, &cell.j, &cell.k};
    const int count[3] = {grid.nx, grid.ny, grid.nz};
    int step[3];
    double t_next[3], t_delta[3];
    for (int a = 0; a < 3; ++a) {
        if (w[a] > 0.0) {
            step[a] = 1;
            t_next[a] = (grid.box.lower[a] + (*index[a] + 1) * grid.cell_size[a] - v[a]) / w[a];
            t_delta[a] = grid.cell_size[a] / w[a];
        } else if (w[a] < 0.0) {
            step[a] = -1;
            t_next[a] = (grid.box.lower[a] + *index[a] * grid.cell_size[a] - v[a]) / w[a];
            t_delta[a] = -grid.cell_size[a] / w[a];
        } else {
            step[a] = 0;
            t_next[a] = inf;
            t_delta[a] = inf;
        }
    }
    for (;;) {
        for (int place : grid.objects_in(cell)) ask(scene, place, v, w, best);
        const int a = t_next[0] <= t_next[1] ? (t_next[0] <= t_next[2] ? 0 : 2) : (t_next[1] <= t_next[2] ? 1 : 2);
        const double t_leave = std::min(t_next[a], t_out);
        // Nothing in a later cell can come before it. (Strictly before: a hit
        // exactly on the wall may tie with an object that begins at the wall
        // and so lies only in the next cell; there both are asked.)
        if (best.t < t_leave) return best;
        if (!(t_next[a] < t_out)) return best;  // the last cell of the ray
        *index[a] += step[a];
        if (*index[a] < 0 || *index[a] >= count[a]) return best;
        t_next[a] += t_delta[a];
    }
}

}  // namespace rt
