// Measuring tool for the image tolerance (bench/grader_tolerance.sh): how
// far a render (raw 8-bit RGB at the grading size, as the grader's render
// child writes it) is from a reference PNG.
//   grader-image-diff RENDER.rgb REFERENCE.png
// prints: pixels differing by more than 0, 1, 2, 4, 8, 16, 64 levels, and the largest difference.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "core/image.h"
#include "grader/exercises.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s RENDER.rgb REFERENCE.png\n", argv[0]);
        return 2;
    }
    const rt::Image reference = rt::read_png(argv[2], rt::PngFormat::rgb8_only);
    rt::Image render(rt::grader::grading_width, rt::grader::grading_height);
    std::ifstream in(argv[1], std::ios::binary);
    in.read(reinterpret_cast<char*>(render.rgb.data()), std::streamsize(render.rgb.size()));
    if (!in || reference.rgb.size() != render.rgb.size()) {
        std::fprintf(stderr, "%s: cannot read the render, or the sizes differ\n", argv[0]);
        return 1;
    }
    const int levels[] = {0, 1, 2, 4, 8, 16, 64};
    long long counts[7] = {};
    int largest = 0;
    for (std::size_t k = 0; k < render.rgb.size(); k += 3) {
        int d = 0;
        for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(int(render.rgb[k + c]) - int(reference.rgb[k + c])));
        largest = std::max(largest, d);
        for (int i = 0; i < 7; ++i)
            if (d > levels[i]) ++counts[i];
    }
    for (long long c : counts) std::printf("%lld ", c);
    std::printf("%d\n", largest);
    return 0;
}
