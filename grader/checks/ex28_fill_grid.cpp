// Exercise 28: fill_grid(grid, scene), every bounded object in each cell its
// bounding box reaches into.
//
// A cell must hold an object whose box reaches into the cell's inside; it
// may hold one whose box only touches one of its walls (which cell a point
// on a wall belongs to is a convention); it must not hold one whose box lies
// clearly elsewhere, nor an object twice, nor a plane (planes have no box).
// Filling calls cell_of (exercise 27): where that does not pass, these
// checks run with the teacher's (swap-in) or wait for it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "core/grid.h"
#include "core/scene.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

Scene empty_scene() { return Scene(Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * pi)); }

struct Extent {
    Vec3 lower, upper;
};
Extent cell_extent(const Grid& g, int i, int j, int k) {
    const Vec3 lower{g.box.lower.x + i * g.cell_size.x, g.box.lower.y + j * g.cell_size.y, g.box.lower.z + k * g.cell_size.z};
    return {lower, lower + g.cell_size};
}

// How the object's box b lies against the cell: 2 reaches into its inside,
// 1 touches it (at a wall, up to rounding), 0 lies clearly elsewhere.
int contact(const Bounds& b, const Extent& c, const Vec3& size) {
    int result = 2;
    for (int a = 0; a < 3; ++a) {
        const double slack = 1e-9 * size[a];
        if (b.lower[a] > c.upper[a] + slack || b.upper[a] < c.lower[a] - slack) return 0;
        const bool flat = b.upper[a] - b.lower[a] <= slack;
        const bool inside = flat ? (b.lower[a] > c.lower[a] + slack && b.lower[a] < c.upper[a] - slack)
                                 : (b.lower[a] < c.upper[a] - slack && b.upper[a] > c.lower[a] + slack);
        if (!inside) result = 1;
    }
    return result;
}

std::string show_cell(int i, int j, int k) {
    return "(" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) + ")";
}

// The cells (as indices) a mistaken filling gives an object with box b.
enum class Way { block, corners, exclusive_upper, centre };
std::set<std::size_t> cells_by(Way way, const Grid& g, const Bounds& b) {
    auto index = [&](const Vec3& p) { return judge_cell_of(g, p); };
    std::set<std::size_t> cells;
    const Cell low = index(b.lower), high = index(b.upper);
    switch (way) {
        case Way::corners: cells = {g.index(low), g.index(high)}; break;
        case Way::centre: cells = {g.index(index(b.centre()))}; break;
        case Way::block:
        case Way::exclusive_upper: {
            const int stop = way == Way::block ? 1 : 0;
            for (int k = low.k; k < high.k + stop; ++k)
                for (int j = low.j; j < high.j + stop; ++j)
                    for (int i = low.i; i < high.i + stop; ++i) cells.insert(g.index({i, j, k}));
            break;
        }
    }
    return cells;
}

// Checks the filled grid of `scene` (filled by the student's fill_grid).
void check_filling(const Scene& scene, const std::string& which) {
    Grid g = empty_grid(scene);
    const Grid empty = g;
    fill_grid(g, scene);
    const std::string scene_text = tr("ex28.given", {{"cells", std::to_string(g.nx) + " x " + std::to_string(g.ny) + " x " +
                                                                  std::to_string(g.nz)},
                                                      {"objects", std::to_string(scene.objects.size())}});
    const std::string prefix = (which.empty() ? std::string() : which + ": ") + scene_text;

    // Where each object is, as the student filled it.
    std::vector<std::set<std::size_t>> theirs(scene.objects.size());
    bool all_empty = true;
    for (std::size_t c = 0; c < g.cells.size(); ++c)
        for (int place : g.cells[c]) {
            all_empty = false;
            if (!theirs[std::size_t(place)].insert(c).second)
                fail_check("ex28.hint.twice", prefix + ": " + tr("ex28.twice", {{"object", std::to_string(place)}}));
        }
    if (all_empty && !scene.objects.empty()) fail_check("ex28.hint.empty", prefix + ": " + tr("ex28.all_empty"));
    if (g.unbounded != empty.unbounded) fail_check("ex28.hint.unbounded_changed", prefix + ": " + tr("ex28.unbounded_changed"));

    for (std::size_t place = 0; place < scene.objects.size(); ++place) {
        const std::optional<Bounds> b = bounds_of(scene.objects[place]);
        const std::string object = std::to_string(place);
        if (!b) {
            if (!theirs[place].empty()) fail_check("ex28.hint.plane", prefix + ": " + tr("ex28.plane", {{"object", object}}));
            continue;
        }
        // The cell the object must be in and is not, or is in and must not be.
        for (int k = 0; k < g.nz; ++k)
            for (int j = 0; j < g.ny; ++j)
                for (int i = 0; i < g.nx; ++i) {
                    const int how = contact(*b, cell_extent(g, i, j, k), g.cell_size);
                    const bool there = theirs[place].count(g.index({i, j, k})) > 0;
                    if ((how == 2 && there) || (how == 1) || (how == 0 && !there)) continue;
                    std::string_view hint = how == 2 ? "ex28.hint.missing" : "ex28.hint.too_many";
                    for (auto [way, key] : {std::pair{Way::corners, "ex28.hint.corners"},
                                            std::pair{Way::exclusive_upper, "ex28.hint.exclusive_upper"},
                                            std::pair{Way::centre, "ex28.hint.centre"}})
                        if (theirs[place] == cells_by(way, g, *b)) hint = key;
                    fail_check(hint, prefix + ": " +
                                         tr(how == 2 ? "ex28.missing" : "ex28.extra",
                                            {{"object", object}, {"cell", show_cell(i, j, k)},
                                             {"lower", show_vector(b->lower)}, {"upper", show_vector(b->upper)}}));
                }
    }
}

}  // namespace

TEST_SUITE("ex28") {
    TEST_CASE("ex28.implemented") {
        Scene scene = empty_scene();
        scene.add(Box({0, 0, 0}, {1, 1, 1}));
        scene.add(Box({3, 3, 3}, {4, 4, 4}));
        Grid g = empty_grid(scene);
        fill_grid(g, scene);
        for (const std::vector<int>& cell : g.cells)
            if (!cell.empty()) return;
        fail_check("ex28.hint.not_implemented", tr("ex28.stub_answer"));
    }

    TEST_CASE("ex28.two_boxes") {
        // Two small boxes in opposite corners: each in the cells around its corner only.
        Scene scene = empty_scene();
        scene.add(Box({0, 0, 0}, {1, 1, 1}));
        scene.add(Box({3, 3, 3}, {4, 4, 4}));
        check_filling(scene, {});
    }

    TEST_CASE("ex28.long_box") {
        // A long thin box through the middle reaches into a whole row of cells,
        // not only the cells of its two corners.
        Scene scene = empty_scene();
        for (int k = 0; k < 8; ++k) scene.add(Box({k * 1.0, 0, 0}, {k + 0.5, 0.5, 0.5}));
        scene.add(Box({0.2, 0.1, 0.1}, {7.3, 0.3, 0.2}));
        check_filling(scene, {});
    }

    TEST_CASE("ex28.spheres_and_a_plane") {
        // Spheres by their bounding boxes; the plane in no cell.
        Scene scene = empty_scene();
        scene.add(Plane({0, 0, 1}, 0));
        for (int k = 0; k < 6; ++k) scene.add(Sphere({k * 1.7, k % 2 * 2.0, 1.0 + k % 3}, 0.4 + 0.3 * k));
        check_filling(scene, {});
    }

    TEST_CASE("ex28.chessboard") {
        // example5's board: a hundred boxes side by side, their faces on the cells' walls or not.
        Scene scene = empty_scene();
        for (int i = 0; i < 10; ++i)
            for (int j = 0; j < 10; ++j) scene.add(Box({5.0 - i, 5.0 - j, -1.0}, {6.0 - i, 6.0 - j, 0.0}));
        scene.add(Sphere({0, 2, 1}, 1));
        scene.add(Sphere({0, -2, 1}, 1));
        check_filling(scene, {});
    }

    TEST_CASE("ex28.random_scenes") {
        Random rng("ex28.random_scenes");
        const int count = 10;
        for (int n = 0; n < count; ++n) {
            Scene scene = empty_scene();
            const int objects = int(rng.uniform(1, 60));
            for (int k = 0; k < objects; ++k) {
                const Vec3 centre = rng.in_cube(20.0);
                const double size = rng.log_uniform(0.05, 8.0);
                if (rng.uniform(0, 1) < 0.5) scene.add(Sphere(centre, size));
                else scene.add(Box(centre, centre + Vec3{size * rng.uniform(0.1, 1), size * rng.uniform(0.1, 1), size}));
            }
            check_filling(scene, random_case(n, count));
        }
    }
}

}  // namespace rt::grader
