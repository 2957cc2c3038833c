// Random numbers that are the same on every computer: the same seed gives
// the same scene and the same anti-aliasing samples with any compiler and
// standard library (std::uniform_real_distribution does not promise that).
#pragma once

#include <cstdint>

namespace rt {

// SplitMix64's mixing function: a different, well-scrambled 64-bit number
// for every input. Hashing (seed, pixel, sample) with it gives each sample
// its own random numbers, whatever thread computes it and in what order.
constexpr std::uint64_t mix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

// The top 53 bits as a double in [0, 1).
constexpr double unit_interval(std::uint64_t x) { return double(x >> 11) * 0x1.0p-53; }

// A stream of random numbers (SplitMix64) for generated scenes.
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}

    std::uint64_t next() {
        state_ += 0x9e3779b97f4a7c15ULL;
        return mix64(state_ - 0x9e3779b97f4a7c15ULL);
    }
    double uniform() { return unit_interval(next()); }                              // [0, 1)
    double uniform(double low, double high) { return low + (high - low) * uniform(); }  // [low, high)

private:
    std::uint64_t state_;
};

}  // namespace rt
