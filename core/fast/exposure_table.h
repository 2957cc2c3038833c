// The 8-bit value of one exposed colour channel, to_8bit(1 - exp(-x * e)),
// found in a table instead of calling exp() three times for every pixel.
//
// For a fixed exposure e the value only grows with x, so it is a staircase:
// level k for x between threshold[k] and threshold[k + 1]. The table holds
// the 255 thresholds, found once by bisection on the very expression the
// renderer would evaluate; a pixel then needs a multiplication, a lookup and
// a comparison or two.
//
// The answer is always exactly what the formula gives. exp() is not exact
// (it is within an ulp or so), so right next to a threshold the formula might
// not be quite monotonic; values of x that close to a threshold (within a
// relative 2^-40) are computed with the formula itself. Further away, the
// true values of exp differ by many ulps and rounding cannot reorder them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace rt {

class ExposureTable {
public:
    // photo_exposure must be positive and finite (else exposure is off or
    // the formula gives NaN: use expose() and to_8bit() directly).
    explicit ExposureTable(double photo_exposure);

    static bool applies_to(double photo_exposure);

    // to_8bit(1 - exp(-x * photo_exposure)); x must not be NaN.
    std::uint8_t level(double x) const {
        if (!(x > 0.0)) return 0;  // 1 - exp(-x e) <= 0
        // (Compared before the conversion: a double beyond size_t's range,
        // x = infinity for one, must not be converted.)
        const double position = x * bucket_scale_;
        const std::size_t bucket = position < double(bucket_count) ? std::size_t(position) : bucket_count - 1;
        int k = bucket_level_[bucket];
        while (k < 255 && x >= threshold_[k + 1]) ++k;
        while (x < threshold_[k]) --k;  // rounding of the bucket number (threshold_[0] = 0 < x)
        if (x < threshold_[k] * (1.0 + guard) || x > threshold_[k + 1] * (1.0 - guard)) return formula(x);
        return std::uint8_t(k);
    }

    // The expression itself (expose() and to_8bit() of renderer.h).
    std::uint8_t formula(double x) const;

private:
    static constexpr std::size_t bucket_count = 4096;
    static constexpr double guard = 0x1p-40;

    double exposure_;
    // threshold_[k], k = 1..255: the smallest x > 0 whose level is k or more;
    // threshold_[0] = 0 and threshold_[256] = infinity.
    std::array<double, 257> threshold_{};
    // Buckets of equal width between 0 and threshold_[254] (the levels above
    // are few and far apart): the level at each bucket's left end.
    std::vector<std::uint8_t> bucket_level_;
    double bucket_scale_ = 0.0;
};

}  // namespace rt
