// A grid of one's own: the faster search for the nearest obstacle that the
// tutorial suggests (sheet 13).
//
// The plain search asks every object of the scene for every ray. A regular
// grid divides the box around the objects into cells of equal size and
// notes, for each cell, the objects that reach into it. A ray then walks
// from cell to cell in the order it passes them (the 3D-DDA of Amanatides
// and Woo, 1987) and asks only the objects of the cells it passes; it stops
// at the first cell in which it meets something.
//
// This header is the contract for exercises 27, 28 and 29. The functions are
// defined in student/grid.cpp (your solution) and reference/grid.cpp (the
// teacher's). `render SCENE --grid` renders with your grid instead of the
// engine's own search and says how many objects each ray asked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/fast/bounds.h"
#include "core/scene.h"
#include "core/tracer.h"

namespace rt {

// A cell of the grid by its three indices: 0 .. nx - 1 along x, and so on.
struct Cell {
    int i = 0, j = 0, k = 0;
};

struct Grid {
    Bounds box;                 // the box around every bounded object of the scene
    int nx = 1, ny = 1, nz = 1; // how many cells along x, y and z
    Vec3 cell_size;             // the size of one cell: (box.upper - box.lower) / (nx, ny, nz)
    // For each cell, the places in scene.objects of the objects that reach
    // into it (cell (i, j, k) is cells[index(i, j, k)]).
    std::vector<std::vector<int>> cells;
    // The objects without bounds (planes): in no cell, asked for every ray.
    std::vector<int> unbounded;

    std::size_t index(const Cell& c) const { return (std::size_t(c.k) * ny + c.j) * nx + c.i; }
    std::vector<int>& objects_in(const Cell& c) { return cells[index(c)]; }
    const std::vector<int>& objects_in(const Cell& c) const { return cells[index(c)]; }
};

// Given: the empty grid for a scene. It takes the box around the bounded
// objects, chooses the number of cells (about twice as many cells as
// objects, cut into cubes as far as the box allows; sheet 13, exercise 26)
// and notes the unbounded objects; every cell is still empty.
Grid empty_grid(const Scene& scene);

// Given: empty_grid, then fill_grid: the grid render --grid searches with.
Grid make_grid(const Scene& scene);

// Given: where the ray v + t*w is inside the box: from t_in to t_out
// (t_in may be negative when v lies inside). False if it misses the box.
// The slab test of sheet 6, for a box that is not an object of the scene.
bool ray_through_box(const Bounds& box, const Vec3& v, const Vec3& w, double& t_in, double& t_out);

// Exercise 27: the cell that holds the point p. A point outside the grid
// gets the nearest cell: each index is kept between 0 and n - 1.
Cell cell_of(const Grid& grid, const Vec3& p);

// Exercise 28: enter every bounded object of the scene into each cell that
// its bounding box (bounds_of) reaches into, its own corners' cells and
// every cell between them. Unbounded objects are already in grid.unbounded.
void fill_grid(Grid& grid, const Scene& scene);

// Exercise 29: the nearest obstacle on the ray v + t*w, the same answer as
// the plain search (core/tracer.h) gives: the smallest t, and on a tie the
// object listed first. Ask the unbounded objects, then walk the ray from
// cell to cell and stop at the first cell that holds a hit.
Obstacle grid_nearest(const Grid& grid, const Scene& scene, const Vec3& v, const Vec3& w);

// ---- rendering with your grid ------------------------------------------------------
// While a UseGrid lives, nearest_obstacle(scene, ...) on this thread asks
// grid_nearest(*grid, scene, ...) (render --grid, the grader's pictures of
// sheet 13). With grid == nullptr the engine's own search is used.
class UseGrid {
public:
    UseGrid(const Scene& scene, const Grid* grid);
    ~UseGrid();
    UseGrid(const UseGrid&) = delete;
    UseGrid& operator=(const UseGrid&) = delete;

private:
    const Scene* previous_scene_;
    const Grid* previous_grid_;
};

// The grid in use for `scene` on this thread, or nullptr.
const Grid* grid_for(const Scene& scene);

}  // namespace rt
