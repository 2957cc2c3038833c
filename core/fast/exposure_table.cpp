#include "core/fast/exposure_table.h"

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/renderer.h"

namespace rt {

bool ExposureTable::applies_to(double photo_exposure) {
    return photo_exposure > 0.0 && std::isfinite(photo_exposure);
}

std::uint8_t ExposureTable::formula(double x) const {
    // Exactly expose() followed by to_8bit(), for one channel.
    return to_8bit(1.0 - std::exp(-x * exposure_));
}

ExposureTable::ExposureTable(double photo_exposure) : exposure_(photo_exposure) {
    if (!applies_to(photo_exposure)) throw std::invalid_argument("ExposureTable: the exposure must be positive and finite");
    constexpr double infinity = std::numeric_limits<double>::infinity();
    // Positive doubles are ordered like their bit patterns, so bisecting on
    // the bits finds the exact double where the level first reaches k.
    auto smallest_with_level = [&](int k) {
        std::uint64_t low = 0;                                   // +0: level 0 < k
        std::uint64_t high = std::bit_cast<std::uint64_t>(infinity);  // level 255 >= k
        while (high - low > 1) {
            const std::uint64_t middle = low + (high - low) / 2;
            if (formula(std::bit_cast<double>(middle)) >= k) high = middle;
            else low = middle;
        }
        return std::bit_cast<double>(high);
    };
    threshold_[0] = 0.0;
    for (int k = 1; k <= 255; ++k) threshold_[std::size_t(k)] = smallest_with_level(k);
    threshold_[256] = infinity;

    // For an extremely small exposure (below about 3e-308) even the largest
    // double stays below level 254, and for an extremely large one the scale
    // overflows: then one bucket, level 0, and the search from there does it.
    bucket_scale_ = double(bucket_count) / threshold_[254];
    if (!(bucket_scale_ > 0.0 && bucket_scale_ < infinity)) bucket_scale_ = 0.0;
    bucket_level_.assign(bucket_count, 0);
    int k = 0;
    for (std::size_t b = 0; bucket_scale_ > 0.0 && b < bucket_count; ++b) {
        const double left = double(b) / bucket_scale_;
        while (k < 255 && left >= threshold_[std::size_t(k) + 1]) ++k;
        bucket_level_[b] = std::uint8_t(k);
    }
}

}  // namespace rt
