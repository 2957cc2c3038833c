// The same image for every number of threads, and anti-aliasing that is
// seeded: the same seed gives the same image, on any number of threads.
#include <doctest/doctest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "core/renderer.h"
#include "core/sampler.h"
#include "tests/perf/plain_tracer.h"

namespace {

rt::Image render_with(const rt::Scene& scene, int threads, int samples = 1, unsigned seed = 1) {
    rt::RenderOptions options;
    options.threads = threads;
    options.samples_per_pixel = samples;
    options.seed = seed;
    return rt::render(scene, options);
}

}  // namespace

TEST_SUITE("threads") {
    TEST_CASE("every thread count gives the same image") {
        const rt::Scene scenes[] = {rt::test::scene_at("example5", 200, 150), rt::test::scene_at("main", 203, 97),
                                    rt::test::scene_at("random", 150, 110, {.count = 2000, .seed = 4})};
        for (const rt::Scene& scene : scenes)
            for (const int samples : {1, 4}) {
                const rt::Image one = render_with(scene, 1, samples);
                for (const int threads : {2, 3, 4, 7, 16}) {
                    CAPTURE(threads);
                    CAPTURE(samples);
                    CHECK(rt::test::differing_pixels(render_with(scene, threads, samples), one) == 0);
                }
            }
    }
}

TEST_SUITE("anti-aliasing") {
    TEST_CASE("one sample per pixel is the course's image: through the pixel centre") {
        const rt::Scene scene = rt::test::scene_at("main", 160, 120);
        CHECK(rt::test::differing_pixels(render_with(scene, 2, 1, 12345), rt::test::plain_render(scene)) == 0);
    }

    TEST_CASE("the same seed gives the same image; another seed another one") {
        const rt::Scene scene = rt::test::scene_at("example5", 120, 90);
        const rt::Image a = render_with(scene, 2, 4, 7);
        CHECK(rt::test::differing_pixels(render_with(scene, 3, 4, 7), a) == 0);
        CHECK(rt::test::differing_pixels(render_with(scene, 2, 4, 8), a) > 0);
    }

    TEST_CASE("edges get intermediate values; flat areas stay as they are") {
        // example1: a red sphere of ambient 1 on black, no exposure: with one
        // sample every pixel is pure red or black.
        const rt::Scene scene = rt::test::scene_at("example1", 160, 120);
        auto intermediate = [](const rt::Image& image) {
            long long n = 0;
            for (std::size_t k = 0; k < image.rgb.size(); k += 3) n += (image.rgb[k] != 0 && image.rgb[k] != 255);
            return n;
        };
        const rt::Image sharp = render_with(scene, 2, 1);
        const rt::Image smooth = render_with(scene, 2, 16);
        CHECK(intermediate(sharp) == 0);
        CHECK(intermediate(smooth) > 50);
        CHECK(smooth.pixel(60, 80)[0] == 255);  // the middle of the sphere
        CHECK(smooth.pixel(0, 0)[0] == 0);      // a corner of the sky
    }

    TEST_CASE("stratified: one sample in each cell of the pixel's grid") {
        for (const int n : {2, 3, 4, 6, 7, 9, 16, 64}) {
            CAPTURE(n);
            const rt::PixelSampler sampler(n, 3);
            int columns = 1;
            for (int c = 1; c * c <= n; ++c)
                if (n % c == 0) columns = c;
            const int rows = n / columns;
            std::set<std::pair<int, int>> cells;
            for (int s = 0; s < n; ++s) {
                const rt::PixelOffset o = sampler.offset(17, 5, s);
                CHECK(o.di >= -0.5);
                CHECK(o.di <= 0.5);
                CHECK(o.dj >= -0.5);
                CHECK(o.dj <= 0.5);
                cells.insert({int((o.di + 0.5) * rows), int((o.dj + 0.5) * columns)});
            }
            CHECK(int(cells.size()) == n);
        }
        const rt::PixelOffset centre = rt::PixelSampler(1, 3).offset(4, 4, 0);
        CHECK(centre.di == 0.0);
        CHECK(centre.dj == 0.0);
    }

    TEST_CASE("bad options are refused") {
        const rt::Scene scene = rt::test::scene_at("example1", 16, 12);
        rt::RenderOptions options;
        options.samples_per_pixel = 0;
        CHECK_THROWS_AS(rt::render(scene, options), std::invalid_argument);
        options.samples_per_pixel = 1;
        options.max_depth = -1;
        CHECK_THROWS_AS(rt::render(scene, options), std::invalid_argument);
    }
}
