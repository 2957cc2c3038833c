// Anti-aliasing: where in a pixel its rays go.
//
// One sample goes through the pixel's centre, as in the course. With n > 1
// samples the pixel is cut into a grid of n cells (columns x rows = n, as
// square as n allows) and one ray goes through a random point of each cell
// ("stratified jitter"): the samples spread evenly but without the pattern
// of a regular grid, so edges get smooth instead of stair-stepped.
#pragma once

#include <cstdint>

namespace rt {

struct PixelOffset {
    double di;  // rows down from the pixel centre, in [-0.5, 0.5)
    double dj;  // columns right of the pixel centre, in [-0.5, 0.5)
};

class PixelSampler {
public:
    // samples >= 1. The same seed gives the same offsets, on every thread.
    PixelSampler(int samples, std::uint64_t seed);

    int count() const { return samples_; }

    // Where sample s of the pixel in row i, column j lies: (0, 0) if count() is 1.
    PixelOffset offset(int i, int j, int s) const;

private:
    int samples_;
    int columns_, rows_;
    std::uint64_t seed_;
};

}  // namespace rt
