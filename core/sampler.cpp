#include "core/sampler.h"

#include <stdexcept>

#include "core/random.h"

namespace rt {

PixelSampler::PixelSampler(int samples, std::uint64_t seed) : samples_(samples), seed_(seed) {
    if (samples < 1) throw std::invalid_argument("PixelSampler: at least one sample per pixel");
    // columns: the largest divisor of n with columns^2 <= n (1 for a prime n: n strips).
    columns_ = 1;
    for (int c = 1; c * c <= samples; ++c)
        if (samples % c == 0) columns_ = c;
    rows_ = samples / columns_;
}

PixelOffset PixelSampler::offset(int i, int j, int s) const {
    if (samples_ == 1) return {0.0, 0.0};
    // One hash per (seed, pixel, sample); its two halves jitter the two axes.
    const std::uint64_t key = mix64(mix64(mix64(seed_) ^ std::uint64_t(std::uint32_t(i))) ^
                                    (std::uint64_t(std::uint32_t(j)) << 32 | std::uint32_t(s)));
    const double u = unit_interval(key);
    const double v = unit_interval(mix64(key));
    const int column = s % columns_, row = s / columns_;
    return {(row + u) / rows_ - 0.5, (column + v) / columns_ - 0.5};
}

}  // namespace rt
