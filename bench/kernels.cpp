// Kernel timings with Google Benchmark: the three intersect() of the
// reference code, the nearest-obstacle search (plain scan against the
// prepared scene), the shadow test (nearest hit against any hit) and the
// build of the tree.
//
//   build/bin/rt-bench-kernels --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/fast/accel.h"
#include "core/random.h"
#include "core/scene_registry.h"
#include "core/tracer.h"

namespace {

// Rays from the camera through random pixels: the rays a render starts with.
std::vector<rt::Ray> camera_rays(const rt::Scene& scene, int count, unsigned seed) {
    rt::Random random(seed);
    std::vector<rt::Ray> rays;
    for (int k = 0; k < count; ++k)
        rays.push_back(scene.camera.ray(int(random.next() % unsigned(scene.camera.pixels_y())),
                                        int(random.next() % unsigned(scene.camera.pixels_x()))));
    return rays;
}

rt::Scene make_scene(const std::string& name, long long count = 1000) {
    return rt::find_scene(name)->make({.count = count, .seed = 1});
}

// Random rays towards a shape: about half of them hit.
template <typename Shape>
void intersect_kernel(benchmark::State& state, const Shape& shape, const rt::Vec3& target) {
    rt::Random random(7);
    std::vector<rt::Ray> rays;
    for (int k = 0; k < 1024; ++k) {
        const rt::Vec3 v{random.uniform(-10, -5), random.uniform(-3, 3), random.uniform(-3, 3)};
        const rt::Vec3 aim{target.x, target.y + random.uniform(-2, 2), target.z + random.uniform(-2, 2)};
        rays.push_back({v, aim - v});
    }
    std::size_t k = 0;
    for (auto _ : state) {
        const rt::Ray& ray = rays[k++ & 1023];
        benchmark::DoNotOptimize(shape.intersect(ray.v, ray.w));
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_sphere_intersect(benchmark::State& state) { intersect_kernel(state, rt::Sphere({0, 0, 0}, 1.0), {0, 0, 0}); }
void BM_plane_intersect(benchmark::State& state) { intersect_kernel(state, rt::Plane({-1, 0, 0.2}, 1.0), {0, 0, 0}); }
void BM_box_intersect(benchmark::State& state) { intersect_kernel(state, rt::Box({-1, -1, -1}, {1, 1, 1}), {0, 0, 0}); }
BENCHMARK(BM_sphere_intersect);
BENCHMARK(BM_plane_intersect);
BENCHMARK(BM_box_intersect);

// The nearest obstacle of camera rays: range(0) 0 = plain scan, 1 = prepared scene.
void nearest_kernel(benchmark::State& state, const rt::Scene& scene) {
    const std::vector<rt::Ray> rays = camera_rays(scene, 4096, 3);
    const rt::Accel accel(scene);
    const rt::UseAccel use(scene, state.range(0) ? &accel : nullptr);
    std::size_t k = 0;
    for (auto _ : state) {
        const rt::Ray& ray = rays[k++ & 4095];
        benchmark::DoNotOptimize(rt::nearest_obstacle(scene, ray.v, ray.w));
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(state.range(0) ? (accel.has_tree() ? "tree" : "list") : "plain scan");
}

void BM_nearest_main(benchmark::State& state) { nearest_kernel(state, make_scene("main")); }
void BM_nearest_example5(benchmark::State& state) { nearest_kernel(state, make_scene("example5")); }
void BM_nearest_random(benchmark::State& state) {
    const rt::Scene scene = make_scene("random", state.range(1));
    nearest_kernel(state, scene);
}
BENCHMARK(BM_nearest_main)->Arg(0)->Arg(1);
BENCHMARK(BM_nearest_example5)->Arg(0)->Arg(1);
BENCHMARK(BM_nearest_random)->Args({0, 10})->Args({1, 10})->Args({0, 1000})->Args({1, 1000})->Args({1, 100000})->Args({1, 1000000});

// Shadow rays from the lights to the points the camera sees: range(0)
// 0 = the nearest-hit rule with the plain scan, 1 = the any-hit test.
void shadow_kernel(benchmark::State& state, const rt::Scene& scene) {
    struct Query {
        rt::Vec3 light, p;
        const rt::SceneObject* self;
    };
    std::vector<Query> queries;
    for (const rt::Ray& ray : camera_rays(scene, 8192, 5)) {
        const rt::Obstacle hit = rt::nearest_obstacle(scene, ray.v, ray.w);
        if (hit) queries.push_back({scene.lights[queries.size() % scene.lights.size()], ray.v + hit.t * ray.w, hit.object});
        if (queries.size() == 4096) break;
    }
    const rt::Accel accel(scene);
    const rt::UseAccel use(scene, state.range(0) ? &accel : nullptr);
    std::size_t k = 0;
    for (auto _ : state) {
        const Query& q = queries[k++ % queries.size()];
        benchmark::DoNotOptimize(rt::light_reaches(scene, q.light, q.p, *q.self));
    }
    state.SetItemsProcessed(state.iterations());
}
void BM_shadow_main(benchmark::State& state) { shadow_kernel(state, make_scene("main")); }
void BM_shadow_example5(benchmark::State& state) { shadow_kernel(state, make_scene("example5")); }
void BM_shadow_random1000(benchmark::State& state) { shadow_kernel(state, make_scene("random", 1000)); }
BENCHMARK(BM_shadow_main)->Arg(0)->Arg(1);
BENCHMARK(BM_shadow_example5)->Arg(0)->Arg(1);
BENCHMARK(BM_shadow_random1000)->Arg(0)->Arg(1);

// Preparing a scene of N random objects (the tree's build, O(N log N)).
void BM_build(benchmark::State& state) {
    const rt::Scene scene = make_scene("random", state.range(0));
    for (auto _ : state) {
        const rt::Accel accel(scene);
        benchmark::DoNotOptimize(accel.has_tree());
    }
    state.SetComplexityN(state.range(0));
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_build)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);

}  // namespace

BENCHMARK_MAIN();
