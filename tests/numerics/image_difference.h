// How much two renders of the same scene differ, pixel by pixel.
#pragma once

#include <algorithm>
#include <cstdlib>

#include "core/image.h"

namespace rt::numerics_test {

struct Difference {
    long long pixels = 0;  // pixels with any channel different
    int largest = 0;       // largest channel difference, in 8-bit levels
};

inline Difference compare(const Image& a, const Image& b) {
    Difference d;
    for (std::size_t k = 0; k + 2 < a.rgb.size() && k + 2 < b.rgb.size(); k += 3) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a.rgb[k + c]) - int(b.rgb[k + c])));
        if (worst > 0) ++d.pixels;
        d.largest = std::max(d.largest, worst);
    }
    return d;
}

}  // namespace rt::numerics_test
