// rt-same-pixels A.png B.png: exit 0 if both pictures have the same size and
// the same pixels, 1 (with where they first differ) if not, 2 if one cannot
// be read. The files themselves may differ: an encoder may compress the same
// pixels differently.
#include <cstdio>
#include <exception>

#include "core/image.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s A.png B.png\n", argv[0]);
        return 2;
    }
    rt::Image a, b;
    try {
        a = rt::read_png(argv[1]);
        b = rt::read_png(argv[2]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    if (a.width != b.width || a.height != b.height) {
        std::printf("%s is %d x %d, %s is %d x %d\n", argv[1], a.width, a.height, argv[2], b.width, b.height);
        return 1;
    }
    for (std::size_t k = 0; k < a.rgb.size(); ++k) {
        if (a.rgb[k] != b.rgb[k]) {
            const std::size_t pixel = k / 3;
            std::printf("%s and %s differ first at pixel (%zu, %zu)\n", argv[1], argv[2],
                        pixel % std::size_t(a.width), pixel / std::size_t(a.width));
            return 1;
        }
    }
    return 0;
}
