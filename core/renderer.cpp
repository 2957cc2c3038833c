#include "core/renderer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "core/fast/accel.h"
#include "core/fast/exposure_table.h"
#include "core/grid.h"
#include "core/parallel.h"
#include "core/sampler.h"
#include "core/tracer.h"

namespace rt {

Vec3 trace_ray(const Scene& scene, const Ray& ray, int depth) {
    const Obstacle hit = nearest_obstacle(scene, ray.v, ray.w);
    if (!hit) return {0.0, 0.0, 0.0};
    return hit.object->shader(ray.v + hit.t * ray.w, -ray.w, scene, depth);
}

Vec3 trace_pixel(const Scene& scene, int i, int j) {
    return trace_ray(scene, scene.camera.ray(i, j), max_recursion_depth);
}

Ray camera_ray(const Camera& camera, double i, double j) {
    // The formula of Camera::ray, with i and j not necessarily whole.
    const Vec3 dy = ((i - 0.5 * (camera.pixels_y() - 1)) * camera.pixelsize()) * camera.height();
    const Vec3 dx = ((j - 0.5 * (camera.pixels_x() - 1)) * camera.pixelsize()) * camera.width();
    return {camera.position(), camera.direction() + dx + dy};
}

Vec3 expose(const Vec3& color, double photo_exposure) {
    if (!(photo_exposure > 0.0)) return color;
    return {1.0 - std::exp(-color.x * photo_exposure), 1.0 - std::exp(-color.y * photo_exposure),
            1.0 - std::exp(-color.z * photo_exposure)};
}

unsigned char to_8bit(double x) {
    // floor(x * 255) as the course's numpy astype(uint8); 1.0 itself gives 255.
    const double scaled = std::floor(x * 255.0);
    if (!(scaled > 0.0)) return 0;  // also NaN
    if (scaled >= 255.0) return 255;
    return static_cast<unsigned char>(scaled);
}

namespace {

// The image is cut into tiles of this size, handed out to the threads one
// after the other. A tile's rays run through nearby parts of the scene, so
// what one ray brought into the processor's cache serves the next.
constexpr int tile_width = 32;
constexpr int tile_height = 8;

struct Tile {
    int row, column, rows, columns;
};

class TileRenderer {
public:
    TileRenderer(const Scene& scene, const RenderOptions& options, Image& image)
        : scene_(scene), depth_(options.max_depth), sampler_(options.samples_per_pixel, options.seed),
          image_(image) {
        if (ExposureTable::applies_to(scene.photo_exposure)) exposure_.emplace(scene.photo_exposure);
    }

    // Renders one tile; returns how many of its pixels were NaN.
    long long render(const Tile& tile) const {
        long long nan_pixels = 0;
        for (int i = tile.row; i < tile.row + tile.rows; ++i)
            for (int j = tile.column; j < tile.column + tile.columns; ++j) nan_pixels += store(i, j, colour(i, j));
        return nan_pixels;
    }

private:
    // The average of the pixel's samples, before exposure.
    Vec3 colour(int i, int j) const {
        if (sampler_.count() == 1) return trace_ray(scene_, scene_.camera.ray(i, j), depth_);
        Vec3 sum{0.0, 0.0, 0.0};
        for (int s = 0; s < sampler_.count(); ++s) {
            const PixelOffset o = sampler_.offset(i, j, s);
            sum += trace_ray(scene_, camera_ray(scene_.camera, i + o.di, j + o.dj), depth_);
        }
        return sum / double(sampler_.count());
    }

    int store(int i, int j, const Vec3& raw) const {
        std::uint8_t* out = image_.pixel(i, j);
        // With the table (a positive exposure) the exposed colour is NaN
        // exactly when the raw one is, and the table gives the 8-bit values
        // of expose() and to_8bit() without three calls of exp().
        const Vec3 color = exposure_ ? raw : expose(raw, scene_.photo_exposure);
        if (std::isnan(color.x) || std::isnan(color.y) || std::isnan(color.z)) {
            // Magenta stands out in any scene: the grader and render report it too.
            out[0] = 255, out[1] = 0, out[2] = 255;
            return 1;
        }
        if (exposure_) {
            out[0] = exposure_->level(color.x);
            out[1] = exposure_->level(color.y);
            out[2] = exposure_->level(color.z);
        } else {
            out[0] = to_8bit(color.x);
            out[1] = to_8bit(color.y);
            out[2] = to_8bit(color.z);
        }
        return 0;
    }

    const Scene& scene_;
    int depth_;
    PixelSampler sampler_;
    Image& image_;
    std::optional<ExposureTable> exposure_;  // for a positive exposure
};

Tile tile_number(int k, const Image& image) {
    const int per_row = (image.width + tile_width - 1) / tile_width;
    const int row = (k / per_row) * tile_height, column = (k % per_row) * tile_width;
    return {row, column, std::min(tile_height, image.height - row), std::min(tile_width, image.width - column)};
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    if (options.samples_per_pixel < 1) throw std::invalid_argument("render: samples_per_pixel must be at least 1");
    if (options.max_depth < 0) throw std::invalid_argument("render: max_depth must not be negative");
    const Camera& camera = scene.camera;
    Image image(camera.pixels_x(), camera.pixels_y());
    const int tiles = ((image.width + tile_width - 1) / tile_width) * ((image.height + tile_height - 1) / tile_height);

    // Built once, before the threads start; read by all of them.
    const std::unique_ptr<const Grid> grid = options.student_grid ? std::make_unique<const Grid>(make_grid(scene)) : nullptr;
    const std::unique_ptr<const Accel> accel =
        options.accelerate && !grid ? std::make_unique<const Accel>(scene) : nullptr;
    const TileRenderer renderer(scene, options, image);
    const long long pixels = (long long)image.width * image.height;

    // Every pixel is computed on its own, so handing out tiles in any order
    // to any number of threads gives the same image.
    std::atomic<long long> pixels_done{0};
    std::atomic<long long> nan_pixels{0};
    std::atomic<std::uint64_t> intersect_calls{0};
    parallel_for(tiles, options.threads, [&](int k, int thread) {
        const UseAccel use(scene, accel.get());
        const UseGrid use_grid(scene, grid.get());
        const Tile tile = tile_number(k, image);
        const std::uint64_t calls_before = IntersectCounter::calls();
        nan_pixels += renderer.render(tile);
        intersect_calls += IntersectCounter::calls() - calls_before;
        const long long done = pixels_done += (long long)tile.rows * tile.columns;
        if (thread == 0 && options.progress) options.progress(int(done * image.height / pixels), image.height);
    });
    if (options.progress) options.progress(image.height, image.height);

    if (stats) {
        stats->nan_pixels = nan_pixels;
        stats->intersect_calls = intersect_calls;
    }
    return image;
}

}  // namespace rt
