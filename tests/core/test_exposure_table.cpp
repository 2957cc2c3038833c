#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/fast/exposure_table.h"
#include "core/renderer.h"

namespace {

unsigned char by_formula(double x, double exposure) {
    return rt::to_8bit(rt::expose(rt::Vec3{x, 0.0, 0.0}, exposure).x);
}

}  // namespace

TEST_SUITE("renderer") {
    TEST_CASE("ExposureTable: the same 8-bit value as expose() and to_8bit(), next to every threshold and anywhere") {
        std::mt19937_64 random(2026);
        // Down to subnormal exposures (where even the largest double stays
        // below level 254) and up to the largest double.
        for (const double exposure : {1.0, 3.0, 0.5, 1e-3, 7.25, 1e3, 1e-200, 1e200, 2.5e-308, 1e-310,
                                      std::numeric_limits<double>::denorm_min(), 3e305,
                                      std::numeric_limits<double>::max()}) {
            CAPTURE(exposure);
            const rt::ExposureTable table(exposure);
            long long checked = 0, mismatches = 0;
            auto check = [&](double x) {
                ++checked;
                if (table.level(x) != by_formula(x, exposure)) ++mismatches;
            };
            // Around each level change of the formula itself, ulp by ulp.
            for (double x = std::numeric_limits<double>::denorm_min(); x < std::numeric_limits<double>::max();) {
                const unsigned char level = by_formula(x, exposure);
                if (level == 255) break;
                // Find the next change by doubling, then bisection.
                double low = x, high = x * 2.0;
                while (by_formula(high, exposure) == level) low = high, high *= 2.0;
                for (int step = 0; step < 200 && std::nextafter(low, high) < high; ++step) {
                    const double middle = 0.5 * (low + high);
                    if (by_formula(middle, exposure) == level) low = middle;
                    else high = middle;
                }
                double y = high;
                for (int k = 0; k < 40; ++k) y = std::nextafter(y, 0.0);
                for (int k = 0; k < 80; ++k, y = std::nextafter(y, 1e308)) check(y);
                x = high;
            }
            // Random brightness over the whole useful range, and special values.
            const double inf = std::numeric_limits<double>::infinity();
            std::uniform_real_distribution<double> uniform(0.0, 1.0);
            for (int k = 0; k < 200000; ++k) check(std::pow(10.0, -6.0 + 12.0 * uniform(random)) / exposure);
            for (const double x : {0.0, -0.0, -1.0, -1e300, 1e-320, 1e300, inf, -inf}) check(x);
            CHECK(checked > 200000);
            CHECK(mismatches == 0);
        }
    }

    TEST_CASE("ExposureTable: only for a positive, finite exposure") {
        CHECK(rt::ExposureTable::applies_to(1.0));
        CHECK_FALSE(rt::ExposureTable::applies_to(0.0));
        CHECK_FALSE(rt::ExposureTable::applies_to(-1.0));
        CHECK_FALSE(rt::ExposureTable::applies_to(INFINITY));
        CHECK_FALSE(rt::ExposureTable::applies_to(NAN));
        CHECK_THROWS_AS(rt::ExposureTable(0.0), std::invalid_argument);
    }
}
