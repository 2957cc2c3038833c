// Your solution of exercises 27, 28 and 29: a grid of your own, the faster
// search for the nearest obstacle.
// The sheet: exercises/en/13-grid.md (German: exercises/de/13-gitter.md).
// Try it with: render example5 --grid (your grid instead of the engine's search).
#include <cmath>  // std::floor

#include "core/grid.h"

namespace rt {

// Exercise 27 (Aufgabe 27) — check it with: grader 27
// Return the cell that holds the point p: along x the cells are
// grid.cell_size.x wide, starting at grid.box.lower.x, so p lies in cell
// floor((p.x - grid.box.lower.x) / grid.cell_size.x); the same along y and z.
// Keep every index inside the grid: below 0 becomes 0, from nx on nx - 1
// (and likewise for ny, nz).
Cell cell_of(const Grid& grid, const Vec3& p) {
    // TODO(ex27): replace this line with your code.
    return {0, 0, 0};  // every point in the first cell
}

// Exercise 28 (Aufgabe 28) — check it with: grader 28
// For every object of the scene that has a bounding box (bounds_of(object)
// gives one; planes have none and are in grid.unbounded already): find the
// cells of its lower and upper corner with cell_of, and add the object's
// place in scene.objects (0, 1, 2, ...) to every cell from the one to the
// other: grid.objects_in({i, j, k}).push_back(place).
void fill_grid(Grid& grid, const Scene& scene) {
    // TODO(ex28): replace this line with your code.
    // (Nothing yet: every cell stays empty.)
}

// Exercise 29 (Aufgabe 29) — check it with: grader 29
// Return the nearest obstacle on the ray v + t*w, exactly as
// nearest_obstacle (the plain search) finds it: the smallest t, and on a tie
// the object listed first. Ask the objects in grid.unbounded; then find
// where the ray is inside grid.box with ray_through_box(grid.box, v, w, t_in, t_out),
// start in the cell of the point at t = max(t_in, 0), and walk from cell to
// cell as the sheet shows, asking the objects of each cell
// (scene.objects[place].intersect(v, w)). Stop at the first cell in which
// the nearest hit so far lies before the ray leaves the cell.
// An Obstacle is {&scene.objects[place], t}; Obstacle{} means "nothing".
Obstacle grid_nearest(const Grid& grid, const Scene& scene, const Vec3& v, const Vec3& w) {
    // TODO(ex29): replace this line with your code.
    return Obstacle{};  // nothing hit: with --grid the picture stays black
}

}  // namespace rt
