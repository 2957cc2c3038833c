// No memory is allocated per pixel: the number of allocations a render
// makes does not grow with the number of pixels.
//
// This file replaces the global operator new of the test program (only of
// rt_perf_tests) by one that counts.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "core/renderer.h"
#include "tests/perf/plain_tracer.h"

namespace {
std::atomic<long long> allocations{0};
}

void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size > 0 ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

long long allocations_of_render(const std::string& name, int width, int samples, long long count = 1000) {
    const rt::Scene scene = rt::test::scene_at(name, width, width * 3 / 4, {.count = count, .seed = 2});
    rt::RenderOptions options;
    options.threads = 2;
    options.samples_per_pixel = samples;
    const long long before = allocations;
    const rt::Image image = rt::render(scene, options);
    return allocations - before;
}

}  // namespace

TEST_SUITE("allocations") {
    TEST_CASE("a render allocates as often for 64 as for 65536 pixels") {
        for (const std::string name : {"main", "example5", "random"})
            for (const int samples : {1, 4}) {
                CAPTURE(name);
                CAPTURE(samples);
                const long long small = allocations_of_render(name, 32, samples);
                const long long large = allocations_of_render(name, 256, samples);
                CHECK(small > 0);  // the counter works: the image itself is one
                CHECK(large == small);
            }
    }
}
