// Exercise 29: grid_nearest(grid, scene, v, w), the walk of a ray through
// the grid (3D-DDA): the same nearest obstacle as the plain search, found by
// asking only the objects of the cells the ray passes, up to the first cell
// that holds a hit.
//
// The grids here are filled by the judge (exercise 28's answer is not
// used); the walk calls cell_of (27) and the objects' intersect: boxes
// (given), spheres (2) and planes (7). The expected answers are the plain
// search's, nearest_obstacle over every object. The work is the number of
// intersect calls, counted by the core in the worker.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/grid.h"
#include "core/scene.h"
#include "core/scene_registry.h"
#include "core/tracer.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

Scene empty_scene() { return Scene(Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * pi)); }

// The grid of the scene, filled here: every object in the block of cells
// from its lower to its upper corner (the teacher's exercise 28).
void judge_fill(Grid& g, const Scene& scene) {
    for (std::size_t place = 0; place < scene.objects.size(); ++place) {
        const std::optional<Bounds> b = bounds_of(scene.objects[place]);
        if (!b) continue;
        const Cell low = judge_cell_of(g, b->lower), high = judge_cell_of(g, b->upper);
        for (int k = low.k; k <= high.k; ++k)
            for (int j = low.j; j <= high.j; ++j)
                for (int i = low.i; i <= high.i; ++i) g.objects_in({i, j, k}).push_back(int(place));
    }
}

Grid judge_grid(const Scene& scene) {
    Grid g = empty_grid(scene);
    judge_fill(g, scene);
    return g;
}

std::string show_hit(const Scene& scene, const Obstacle& hit) {
    if (!hit) return tr("ex29.nothing");
    return tr("ex29.object", {{"object", std::to_string(hit.object - scene.objects.data())}, {"t", show_number(hit.t)}});
}

bool same_hit(const Obstacle& got, const Obstacle& expected) {
    if (!expected) return !got;
    return got.object == expected.object && got.t == expected.t;
}

// The plain search's answer without the unbounded objects, or without the
// cells' order (the first hit of the first cell that has one, wherever it lies).
Obstacle without_unbounded(const Scene& scene, const Grid& g, const std::vector<double>& t) {
    Obstacle best;
    for (std::size_t place = 0; place < t.size(); ++place) {
        if (std::find(g.unbounded.begin(), g.unbounded.end(), int(place)) != g.unbounded.end()) continue;
        if (t[place] < best.t) best = {&scene.objects[place], t[place]};
    }
    return best;
}

// The plain search, as nearest_obstacle does it: the smallest t, on a tie
// the object listed first, from the objects' answers t.
Obstacle plain_search(const Scene& scene, const std::vector<double>& t) {
    Obstacle best;
    for (std::size_t place = 0; place < t.size(); ++place)
        if (t[place] < best.t) best = {&scene.objects[place], t[place]};
    return best;
}

// Compares grid_nearest's answer with the plain search's; `t` are the
// objects' answers for this ray (all_intersections), asked for once.
void expect_hit(const Scene& scene, const Grid& g, const Vec3& v, const Vec3& w, const std::vector<double>& t,
                std::string_view scene_key, const std::string& which) {
    const Obstacle expected = plain_search(scene, t);
    const Obstacle got = grid_nearest(g, scene, v, w);
    if (same_hit(got, expected)) return;
    std::string_view hint = "ex29.hint.wrong";
    if (got && !is_finite(Vec3{got.t, 0, 0})) hint = "ex29.hint.nan";
    else if (!g.unbounded.empty() && same_hit(got, without_unbounded(scene, g, t))) hint = "ex29.hint.unbounded";
    else if (!got) hint = "ex29.hint.missed";
    else if (expected && got.object != expected.object && got.t == expected.t) hint = "ex29.hint.tie";
    else if (expected && got.t > expected.t) hint = "ex29.hint.stopped_early";
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(hint, prefix + tr("ex29.given", {{"v", show_vector(v)}, {"w", show_vector(w)}, {"scene", tr(std::string(scene_key))}}) +
                         ": " + expected_got(show_hit(scene, expected), show_hit(scene, got)));
}

void expect_hit(const Scene& scene, const Grid& g, const Vec3& v, const Vec3& w, std::string_view scene_key,
                const std::string& which = {}) {
    expect_hit(scene, g, v, w, all_intersections(scene, v, w), scene_key, which);
}

// A row of eight unit boxes along x, and a long thin box over all of them
// whose top lies higher; for the trap of a hit that lies in a later cell.
Scene row_scene() {
    Scene scene = empty_scene();
    for (int k = 0; k < 8; ++k) scene.add(Box({k * 2.0, 0, 0}, {k * 2.0 + 1, 1, 1}));
    scene.add(Box({0, 0, 1.5}, {15, 1, 1.8}));  // place 8: the long box
    return scene;
}

// How many objects the teacher's walk asks on this ray (each cell's objects,
// up to the first cell whose nearest hit lies before the ray leaves it),
// worked out here from the objects' answers t.
long long walk_calls(const Grid& g, const Vec3& v, const Vec3& w, const std::vector<double>& t) {
    long long calls = static_cast<long long>(g.unbounded.size());
    double best = inf;
    for (int place : g.unbounded) best = std::min(best, t[std::size_t(place)]);
    double t_in, t_out;
    if (!ray_through_box(g.box, v, w, t_in, t_out) || !(t_out > 0.0) || std::max(t_in, 0.0) > best) return calls;
    const Cell start = judge_cell_of(g, v + std::max(t_in, 0.0) * w);
    int cell[3] = {start.i, start.j, start.k}, step[3];
    const int n[3] = {g.nx, g.ny, g.nz};
    double t_next[3], t_delta[3];
    for (int a = 0; a < 3; ++a) {
        step[a] = w[a] > 0.0 ? 1 : (w[a] < 0.0 ? -1 : 0);
        t_next[a] = step[a] == 0 ? inf : (g.box.lower[a] + (cell[a] + (step[a] > 0)) * g.cell_size[a] - v[a]) / w[a];
        t_delta[a] = step[a] == 0 ? inf : g.cell_size[a] / std::fabs(w[a]);
    }
    for (;;) {
        for (int place : g.objects_in({cell[0], cell[1], cell[2]})) ++calls, best = std::min(best, t[std::size_t(place)]);
        int a = 0;
        if (t_next[1] < t_next[a]) a = 1;
        if (t_next[2] < t_next[a]) a = 2;
        if (best < std::min(t_next[a], t_out) || t_next[a] >= t_out) return calls;
        cell[a] += step[a];
        if (cell[a] < 0 || cell[a] >= n[a]) return calls;
        t_next[a] += t_delta[a];
    }
}

// The camera's rays through the scene: every answer compared with the plain
// search's, and the intersect calls per ray at most a tenth of the plain
// search's (one per object) and at most twice the teacher's walk's, plus one.
void check_work(const Scene& scene, std::string_view scene_key) {
    const Grid g = judge_grid(scene);
    std::vector<std::pair<Vec3, Vec3>> rays;
    for (int i = 0; i < scene.camera.pixels_y(); ++i)
        for (int j = 0; j < scene.camera.pixels_x(); ++j) {
            const Ray ray = scene.camera.ray(i, j);
            rays.push_back({ray.v, ray.w});
        }
    // All rays in one call to grid_nearest, and each ray's objects in one more.
    const std::vector<GridAnswer> answers = grid_nearest_for_rays(g, scene, rays);
    const std::vector<std::vector<double>> all_t = all_intersections(scene, rays);
    std::uint64_t calls = 0;
    long long teacher = 0;
    for (std::size_t k = 0; k < rays.size(); ++k) {
        const auto& [v, w] = rays[k];
        const std::vector<double>& t = all_t[k];
        const Obstacle expected = plain_search(scene, t);
        const GridAnswer& a = answers[k];
        const Obstacle got = a.place < 0 ? Obstacle{} : Obstacle{&scene.objects[std::size_t(a.place)], a.t};
        if (!same_hit(got, expected)) expect_hit(scene, g, v, w, t, scene_key, {});  // asks once more, and says what is wrong
        calls += a.calls;
        teacher += walk_calls(g, v, w, t);
    }
    const double per_ray = double(calls) / double(rays.size()), plain = double(scene.objects.size());
    const double allowed = std::min(plain / 10.0, 2.0 * double(teacher) / double(rays.size()) + 1.0);
    if (per_ray <= allowed) return;
    auto rounded = [](double x) { return show_number(std::round(x * 10) / 10); };
    fail_check("ex29.hint.work", tr(std::string(scene_key)) + ": " +
                                     tr("ex29.work", {{"mine", rounded(per_ray)}, {"plain", show_number(plain)},
                                                      {"teacher", rounded(double(teacher) / double(rays.size()))},
                                                      {"allowed", rounded(allowed)}}));
}

}  // namespace

TEST_SUITE("ex29") {
    TEST_CASE("ex29.implemented") {
        const Scene scene = row_scene();
        const Grid g = judge_grid(scene);
        for (const Vec3& v : {Vec3{0.5, 0.5, 5}, Vec3{4.5, 0.5, 5}})
            if (grid_nearest(g, scene, v, {0, 0, -1})) return;
        fail_check("ex29.hint.not_implemented", tr("ex29.stub_answer"));
    }

    TEST_CASE("ex29.straight_down") {
        // Rays parallel to the z axis (w.x = w.y = 0): the walk steps along z only.
        const Scene scene = row_scene();
        const Grid g = judge_grid(scene);
        for (double x : {0.5, 2.5, 3.5, 14.5, 15.5}) expect_hit(scene, g, {x, 0.5, 5}, {0, 0, -1}, "ex29.row_scene");
    }

    TEST_CASE("ex29.along_the_row") {
        // Along x under the long box: the first unit box, then through the gaps.
        const Scene scene = row_scene();
        const Grid g = judge_grid(scene);
        expect_hit(scene, g, {-5, 0.5, 0.5}, {1, 0, 0}, "ex29.row_scene");
        expect_hit(scene, g, {20, 0.5, 0.5}, {-1, 0, 0}, "ex29.row_scene");
        expect_hit(scene, g, {-5, 0.5, 1.2}, {1, 0, 0}, "ex29.row_scene");    // between the row and the long box: nothing
        expect_hit(scene, g, {1.5, 0.5, 0.5}, {1, 0, 0}, "ex29.row_scene");   // from a gap inside the grid
    }

    TEST_CASE("ex29.hit_in_a_later_cell") {
        // Slanting down under the long box: the long box is asked in the first
        // cell already, but the ray meets it only far on; a unit box in a
        // cell between comes first.
        const Scene scene = row_scene();
        const Grid g = judge_grid(scene);
        expect_hit(scene, g, {-1, 0.5, 1.4}, normalize(Vec3{1, 0, -0.05}), "ex29.row_scene");
        expect_hit(scene, g, {15.5, 0.5, 2.5}, normalize(Vec3{-1, 0, -0.12}), "ex29.row_scene");
        expect_hit(scene, g, {0.5, 0.5, 1.6}, normalize(Vec3{1, 0, -0.04}), "ex29.row_scene");  // from inside the long box
    }

    TEST_CASE("ex29.nearer_in_a_later_cell") {
        // A long flat box (object 0) reaches into the ray's first cell, but
        // the ray meets it only far on; a tall box (object 1) in a cell
        // between is met first. Returning the long box's hit from the first
        // cell is the classic mistake.
        Scene scene = empty_scene();
        scene.add(Box({0, 0, 2.1}, {15, 1, 2.3}));
        scene.add(Box({6, 0, 0}, {7, 1, 4}));
        const Grid g = judge_grid(scene);
        expect_hit(scene, g, {0.2, 0.5, 3.0}, normalize(Vec3{1, 0, -0.1}), "ex29.trap_scene");
        expect_hit(scene, g, {14.8, 0.5, 3.0}, normalize(Vec3{-1, 0, -0.1}), "ex29.trap_scene");
    }

    TEST_CASE("ex29.planes") {
        // A floor without bounds: in no cell, asked for every ray; nearer than the grid or beyond it.
        Scene scene = row_scene();
        scene.add(Plane({0, 0, 1}, 0.5));  // z = -0.5, below the row
        scene.add(Plane({0, 0, -1}, 3));   // z = 3, above it, facing down
        const Grid g = judge_grid(scene);
        expect_hit(scene, g, {2.5, 0.5, 5}, {0, 0, -1}, "ex29.planes_scene");       // the ceiling plane first
        expect_hit(scene, g, {2.5, 0.5, 1.2}, {0, 0, -1}, "ex29.planes_scene");     // through a gap onto the floor
        expect_hit(scene, g, {30, 0.5, 0.8}, normalize(Vec3{1, 0, -0.1}), "ex29.planes_scene");  // beside the grid
    }

    TEST_CASE("ex29.ties") {
        // Two boxes in the same place (objects 1 and 3): the plain search
        // keeps the one listed first.
        Scene scene = empty_scene();
        scene.add(Box({5, 5, 5}, {6, 6, 6}));
        scene.add(Box({0, 0, 0}, {1, 1, 1}));
        scene.add(Box({3, 0, 0}, {4, 1, 1}));
        scene.add(Box({0, 0, 0}, {1, 1, 1}));
        const Grid g = judge_grid(scene);
        expect_hit(scene, g, {0.5, 0.5, 4}, {0, 0, -1}, "ex29.tie_scene");
        expect_hit(scene, g, {-3, 0.3, 0.7}, {1, 0, 0}, "ex29.tie_scene");

        // A tie on a cell wall: both tops are met at t = 1, at x = 1 on the
        // wall between two cells. Object 0 begins at that wall and so lies
        // only in the next cell; object 1 reaches into both and is met first.
        // The walk must not stop before it has asked the next cell too.
        Scene wall = empty_scene();
        wall.add(Box({1, 0, 0}, {2, 1, 1}));
        wall.add(Box({-0.5, 0, 0}, {1.5, 1, 1}));
        Grid cells;
        cells.box = Bounds{{-1, 0, 0}, {3, 1, 2}};
        cells.nx = 4, cells.ny = 1, cells.nz = 2;
        cells.cell_size = {1, 1, 1};
        cells.cells.assign(8, {});
        judge_fill(cells, wall);
        expect_hit(wall, cells, {0, 0.5, 2}, {1, 0, -1}, "ex29.wall_tie_scene");
    }

    TEST_CASE("ex29.random_rays") {
        // Random spheres and boxes on a floor, random rays from outside and inside the grid.
        Random rng("ex29.random_rays");
        for (int n = 0; n < 3; ++n) {
            Scene scene = empty_scene();
            scene.add(Plane({0, 0, 1}, 30));
            for (int k = 0; k < 40; ++k) {
                const Vec3 centre = rng.in_cube(15.0);
                const double size = rng.log_uniform(0.2, 4.0);
                if (k % 2 == 0) scene.add(Sphere(centre, size));
                else scene.add(Box(centre, centre + Vec3{size * rng.uniform(0.2, 1), size * rng.uniform(0.2, 1), size}));
            }
            const Grid g = judge_grid(scene);
            const int count = 40;
            for (int k = 0; k < count; ++k) {
                const Vec3 v = k % 3 == 0 ? rng.in_cube(15.0) : 40.0 * rng.unit_vector();
                Vec3 w = rng.in_cube(15.0) - v;
                if (k % 7 == 0) w.y = 0.0;  // parallel to a wall of the cells
                if (k % 11 == 0) w.x = w.z = 0.0;
                if (!(norm(w) > 0.0)) continue;
                expect_hit(scene, g, v, w, "ex29.random_scene", random_case(n * count + k, 3 * count));
            }
        }
    }

    TEST_CASE("ex29.work_saved") {
        // example5's chessboard (its hundred boxes) seen by example5's camera,
        // 16 x 12 rays: the plain search asks 100 objects for each; the grid
        // must ask at most a tenth of that.
        Scene scene(Camera({-7.5, -4.3, 3.0}, {0.0, 0.0, 1.0}, 0.25 * pi, 16, 12));
        for (int i = 0; i < 10; ++i)
            for (int j = 0; j < 10; ++j) scene.add(Box({5.0 - i, 5.0 - j, -1.0}, {6.0 - i, 6.0 - j, 0.0}));
        check_work(scene, "ex29.chessboard");
    }

    TEST_CASE("ex29.work_deep") {
        // The random boxes of grid_random (its spheres left out: their
        // intersect is exercise 2, and a slow one would be charged here),
        // whose grid is many cells deep along the rays: a walk that does not
        // stop at the first cell with a hit asks the objects of every cell behind it too.
        Scene scene = find_scene("grid_random")->make({});
        std::erase_if(scene.objects, [](const SceneObject& o) { return std::holds_alternative<Sphere>(o.shape()); });
        scene.camera = scene.camera.with_resolution(16, 12);
        check_work(scene, "ex29.random_400");
    }
}

}  // namespace rt::grader
