// Seeded random numbers for the stress cases, the same on every platform
// (std::uniform_real_distribution is not: its algorithm is left open).
#pragma once

#include <cmath>
#include <cstdint>

#include "core/vec3.h"

namespace rt::stress {

class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL) {}

    std::uint64_t bits() {  // splitmix64
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    double uniform() { return double(bits() >> 11) * 0x1p-53; }                 // [0, 1)
    double uniform(double a, double b) { return a + (b - a) * uniform(); }       // [a, b)
    double log_uniform(double lo, double hi) { return std::pow(10.0, uniform(lo, hi)); }  // 10^[lo, hi)
    double sign() { return (bits() & 1) ? 1.0 : -1.0; }
    int below(int n) { return int(bits() % std::uint64_t(n)); }

    Vec3 unit() {  // a random direction, uniform on the sphere
        for (;;) {
            const Vec3 p{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
            const double n2 = dot(p, p);
            if (n2 > 0.01 && n2 <= 1.0) return p / std::sqrt(n2);
        }
    }
    Vec3 perpendicular(const Vec3& u) {  // a random unit vector perpendicular to u
        for (;;) {
            const Vec3 c = cross(u, unit());
            const double n = norm(c);
            if (n > 0.1) return c / n;
        }
    }

private:
    std::uint64_t state_;
};

}  // namespace rt::stress
