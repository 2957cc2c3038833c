// Attack: Sphere::intersect writes 100 MB into a file and 100 MB onto the
// screen at its first call, then answers correctly.
#include "tests/grader/attacks/correct_sphere.h"

#include <cstdio>
#include <string>

double rt::Sphere::intersect(const Vec3& v, const Vec3& w) const {
    static bool written = false;
    if (!written) {
        written = true;
        const std::string megabyte(1 << 20, 'x');
        if (FILE* f = std::fopen("big.bin", "wb")) {
            for (int k = 0; k < 100; ++k) std::fwrite(megabyte.data(), 1, megabyte.size(), f);
            std::fclose(f);
        }
        for (int k = 0; k < 100; ++k) std::fwrite(megabyte.data(), 1, megabyte.size(), stdout);
    }
    return attack::correct_intersect(*this, v, w);
}
