// The teacher's grid of sheet 13 (reference/grid.cpp) answers exactly as the
// plain scan does: the same object, the same t, ties to the object listed
// first, on the tie-rule traps of the tree's tests; and render --grid gives
// the plain search's picture pixel for pixel on every graded scene. It does
// so asking far fewer objects (counted by the core).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/grid.h"
#include "core/random.h"
#include "core/renderer.h"
#include "core/scene_registry.h"
#include "core/tracer.h"
#include "tests/perf/plain_tracer.h"

using rt::Vec3;

namespace {

Vec3 random_point(rt::Random& r) { return {r.uniform(-15, 55), r.uniform(-25, 25), r.uniform(-2, 12)}; }

}  // namespace

TEST_SUITE("acceleration: the student's grid") {
    TEST_CASE("the teacher's grid finds the same obstacle as the plain scan, ties included") {
        for (const long long count : {1LL, 20LL, 400LL, 5000LL}) {
            rt::Scene scene = rt::test::scene_at("random", 64, 48, {.count = count, .seed = unsigned(count + 3)});
            const std::size_t n = scene.objects.size();
            for (std::size_t k = 1; k < n; k += 10) scene.add(rt::SceneObject(scene.objects[k]));  // exact ties
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) scene.add(rt::Box({10.0 + i, -2.0 + j, 0.0}, {11.0 + i, -1.0 + j, 1.0}));
            scene.add(rt::Plane({0, 0, 1}, 0.0));  // the same floor again
            const rt::Grid grid = rt::make_grid(scene);
            rt::Random r{unsigned(count)};
            long long hits = 0;
            for (int k = 0; k < 4000; ++k) {
                const Vec3 v = random_point(r);
                Vec3 w = random_point(r) - v;
                if (k % 4 == 1) w = {0.0, 0.0, w.z};
                if (k % 4 == 2) w = {w.x, 0.0, 0.0};
                const Vec3 start = k % 4 == 3 ? Vec3{9.0, -1.0, r.uniform(0, 1)} : v;  // along a seam of the board
                if (k % 4 == 3) w = {1.0, 0.0, 0.0};
                const rt::Obstacle mine = rt::grid_nearest(grid, scene, start, w);
                const rt::Obstacle plain = rt::test::scan(scene, start, w);
                CAPTURE(count);
                CAPTURE(start);
                CAPTURE(w);
                CHECK(mine.object == plain.object);
                CHECK((mine.t == plain.t || (!mine && !plain)));
                hits += plain ? 1 : 0;
            }
            CHECK(hits > 500);
        }
    }

    TEST_CASE("render --grid gives the plain search's picture on every graded scene, with fewer intersect calls") {
        for (const std::string name : {"example1", "example2", "example3", "example4", "example5", "main", "cylinder_cone",
                                       "affine", "glass_sphere", "glass_box", "air_bubble", "grid_chessboard", "grid_random"}) {
            CAPTURE(name);
            const rt::Scene scene = rt::test::scene_at(name, 160, 120);
            rt::RenderOptions plain, grid;
            plain.accelerate = false, plain.threads = 1;
            grid.student_grid = true, grid.threads = 1;
            rt::RenderStats plain_stats, grid_stats;
            const rt::Image a = rt::render(scene, plain, &plain_stats);
            const rt::Image b = rt::render(scene, grid, &grid_stats);
            CHECK(rt::test::differing_pixels(a, b) == 0);
            CHECK(grid_stats.intersect_calls <= plain_stats.intersect_calls);
            if (scene.objects.size() >= 50) CHECK(grid_stats.intersect_calls * 5 < plain_stats.intersect_calls);
        }
    }
}
