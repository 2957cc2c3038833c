// The renderer: one ray per pixel (or several, see samples_per_pixel), the
// nearest obstacle colours the pixel.
#pragma once

#include <cstdint>
#include <functional>

#include "core/camera.h"
#include "core/image.h"
#include "core/scene.h"
#include "core/shading.h"
#include "core/vec3.h"

namespace rt {

struct RenderOptions {
    int threads = 0;  // 0 = one per processor core
    // Rays per pixel. 1 (the course, and the grader): through the pixel's
    // centre. More: stratified jitter (core/sampler.h), averaged.
    int samples_per_pixel = 1;
    std::uint64_t seed = 1;  // of the jitter; the same seed gives the same image
    // How many mirror reflections in a row the shader may follow.
    int max_depth = max_recursion_depth;
    // false: ask every object for every ray (the plain scan of tracer.cpp).
    // With one thread this is the "brute-force path" the benchmarks compare
    // with; the image is the same either way.
    bool accelerate = true;
    // true: search with your grid of sheet 13 (make_grid, grid_nearest)
    // instead of the engine's own search (render --grid). The image is the
    // same if the grid is right.
    bool student_grid = false;
    // Called now and then with the number of finished rows (from one thread
    // at a time); for progress bars. May be empty.
    std::function<void(int rows_done, int rows_total)> progress;
};

// What the renderer noticed while rendering.
struct RenderStats {
    long long nan_pixels = 0;  // pixels whose colour was NaN (drawn magenta)
    // How many times the objects' intersect was called, for every ray of
    // the picture (camera, shadow and mirror rays): the work of the search.
    std::uint64_t intersect_calls = 0;
};

// The colour the ray sees before exposure: the shader of the nearest
// obstacle, allowing `depth` more reflections, or black.
Vec3 trace_ray(const Scene& scene, const Ray& ray, int depth);

// The colour of the pixel in row i, column j, before exposure: the shader of
// the nearest obstacle with the full recursion depth, or black.
Vec3 trace_pixel(const Scene& scene, int i, int j);

// The camera ray through the point (i, j) of the image plane, in pixels:
// Camera::ray() for whole i and j, and the points between pixel centres.
Ray camera_ray(const Camera& camera, double i, double j);

// The photo exposure curve 1 - exp(-x * exposure) on every channel, which
// brings any brightness x >= 0 into [0, 1). exposure 0 leaves x unchanged.
Vec3 expose(const Vec3& color, double photo_exposure);

// A channel in [0, 1] as an 8-bit value: floor(x * 255), clamped to 0..255.
unsigned char to_8bit(double x);

// Renders the whole image at the camera's resolution. The image is the
// same for every number of threads. Throws std::invalid_argument for
// samples_per_pixel < 1 or max_depth < 0.
Image render(const Scene& scene, const RenderOptions& options = {}, RenderStats* stats = nullptr);

}  // namespace rt
