#include "grader/images/render_check.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <vector>

#include "core/parallel.h"
#include "core/grid.h"
#include "core/renderer.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt::grader {

namespace {

struct RowStats {
    long long nan = 0, infinite = 0;
    int bad_row = -1, bad_column = -1;
    Vec3 bad_colour;
    std::array<long long, object_kinds> coverage{};
};

// One row, pixel by pixel as rt::trace_pixel does it, keeping the object hit.
void render_row(const Scene& scene, int i, Image& image, RowStats& stats) {
    for (int j = 0; j < image.width; ++j) {
        const Ray ray = scene.camera.ray(i, j);
        const Obstacle hit = nearest_obstacle(scene, ray.v, ray.w);
        Vec3 colour{0.0, 0.0, 0.0};
        if (hit) {
            colour = hit.object->shader(ray.v + hit.t * ray.w, -ray.w, scene, max_recursion_depth);
            ++stats.coverage[1 + hit.object->shape().index()];
        } else {
            ++stats.coverage[nothing];
        }
        std::uint8_t* out = image.pixel(i, j);
        const bool nan = std::isnan(colour.x) || std::isnan(colour.y) || std::isnan(colour.z);
        if (nan || !is_finite(colour)) {
            ++(nan ? stats.nan : stats.infinite);
            if (stats.bad_row < 0) stats.bad_row = i, stats.bad_column = j, stats.bad_colour = colour;
        }
        if (nan) {
            out[0] = 255, out[1] = 0, out[2] = 255;  // magenta, like rt::render
            continue;
        }
        const Vec3 exposed = expose(colour, scene.photo_exposure);
        out[0] = to_8bit(exposed.x);
        out[1] = to_8bit(exposed.y);
        out[2] = to_8bit(exposed.z);
    }
}

void merge(CheckedRender& total, const RowStats& part) {
    total.nan_pixels += part.nan;
    total.infinite_pixels += part.infinite;
    for (int k = 0; k < object_kinds; ++k) total.coverage[std::size_t(k)] += part.coverage[std::size_t(k)];
    const bool earlier = part.bad_row >= 0 &&
                         (total.first_bad_row < 0 || part.bad_row < total.first_bad_row ||
                          (part.bad_row == total.first_bad_row && part.bad_column < total.first_bad_column));
    if (earlier) {
        total.first_bad_row = part.bad_row;
        total.first_bad_column = part.bad_column;
        total.first_bad_colour = part.bad_colour;
    }
}

}  // namespace

CheckedRender render_checked(const Scene& scene, int threads, bool student_grid) {
    CheckedRender result;
    const std::optional<Grid> grid = student_grid ? std::optional<Grid>(make_grid(scene)) : std::nullopt;
    result.image = Image(scene.camera.pixels_x(), scene.camera.pixels_y());
    const int rows = result.image.height;
    std::vector<RowStats> stats(std::size_t(thread_count(rows, threads)));  // one per thread
    parallel_for(rows, threads, [&](int i, int thread) {
        const UseGrid use(scene, grid ? &*grid : nullptr);
        render_row(scene, i, result.image, stats[std::size_t(thread)]);
    });
    for (const RowStats& part : stats) merge(result, part);
    return result;
}

}  // namespace rt::grader
