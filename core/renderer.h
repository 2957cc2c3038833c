// The renderer: one ray per pixel, the nearest obstacle colours the pixel.
#pragma once

#include <functional>

#include "core/image.h"
#include "core/scene.h"
#include "core/vec3.h"

namespace rt {

struct RenderOptions {
    int threads = 0;  // 0 = one per processor core
    // Called now and then with the number of finished rows (from one thread
    // at a time); for progress bars. May be empty.
    std::function<void(int rows_done, int rows_total)> progress;
};

// What the renderer noticed while rendering.
struct RenderStats {
    long long nan_pixels = 0;  // pixels whose colour was NaN (drawn magenta)
};

// The colour of the pixel in row i, column j, before exposure: the shader of
// the nearest obstacle with the full recursion depth, or black.
Vec3 trace_pixel(const Scene& scene, int i, int j);

// The photo exposure curve 1 - exp(-x * exposure) on every channel, which
// brings any brightness x >= 0 into [0, 1). exposure 0 leaves x unchanged.
Vec3 expose(const Vec3& color, double photo_exposure);

// A channel in [0, 1] as an 8-bit value: floor(x * 255), clamped to 0..255.
unsigned char to_8bit(double x);

// Renders the whole image at the camera's resolution. The image is the
// same for every number of threads.
Image render(const Scene& scene, const RenderOptions& options = {}, RenderStats* stats = nullptr);

}  // namespace rt
