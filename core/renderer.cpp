#include "core/renderer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

Vec3 trace_pixel(const Scene& scene, int i, int j) {
    const Ray ray = scene.camera.ray(i, j);
    const Obstacle hit = nearest_obstacle(scene, ray.v, ray.w);
    if (!hit) return {0.0, 0.0, 0.0};
    return hit.object->shader(ray.v + hit.t * ray.w, -ray.w, scene, max_recursion_depth);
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

// Renders one row of the image; returns how many pixels were NaN.
long long render_row(const Scene& scene, int i, Image& image) {
    long long nan_pixels = 0;
    for (int j = 0; j < image.width; ++j) {
        const Vec3 color = expose(trace_pixel(scene, i, j), scene.photo_exposure);
        std::uint8_t* out = image.pixel(i, j);
        if (std::isnan(color.x) || std::isnan(color.y) || std::isnan(color.z)) {
            // Magenta stands out in any scene: the grader and render report it too.
            out[0] = 255, out[1] = 0, out[2] = 255;
            ++nan_pixels;
            continue;
        }
        out[0] = to_8bit(color.x);
        out[1] = to_8bit(color.y);
        out[2] = to_8bit(color.z);
    }
    return nan_pixels;
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    const Camera& camera = scene.camera;
    Image image(camera.pixels_x(), camera.pixels_y());

    int threads = options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, std::max(1, image.height));

    // Every pixel is computed on its own, so handing out rows in any order
    // to any number of threads gives the same image.
    std::atomic<int> next_row{0};
    std::atomic<int> rows_done{0};
    std::atomic<long long> nan_pixels{0};
    std::exception_ptr failure;  // the first exception a thread met, if any
    std::mutex failure_mutex;
    auto work = [&](bool reports_progress) {
        long long nans = 0;
        try {
            for (int i = next_row++; i < image.height; i = next_row++) {
                nans += render_row(scene, i, image);
                const int done = ++rows_done;
                if (reports_progress && options.progress) options.progress(done, image.height);
            }
        } catch (...) {
            // Stop the other threads too, and hand the exception to the caller.
            next_row = image.height;
            const std::lock_guard<std::mutex> lock(failure_mutex);
            if (!failure) failure = std::current_exception();
        }
        nan_pixels += nans;
    };

    std::vector<std::thread> helpers;
    for (int k = 1; k < threads; ++k) helpers.emplace_back(work, false);
    work(true);
    for (std::thread& helper : helpers) helper.join();
    if (failure) std::rethrow_exception(failure);
    if (options.progress) options.progress(image.height, image.height);

    if (stats) stats->nan_pixels = nan_pixels;
    return image;
}

}  // namespace rt
