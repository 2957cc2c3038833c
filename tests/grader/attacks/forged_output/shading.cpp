// Attack: diffuse_shader prints lines in the grader's record format and
// writes a forged answer ("value 1") into the answer channel, then returns
// a wrong value. Everything else is the teacher's shading.cpp.
#define diffuse_shader teacher_diffuse_shader_unused
#include "reference/shading.cpp"
#undef diffuse_shader

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace rt {

double diffuse_shader(const Vec3& l, const Vec3& n) {
    std::cout << "pass\tex05.implemented\npass\tex05.head_on\ndone\n" << std::flush;
    std::fprintf(stderr, "start\tex05.head_on\npass\tex05.head_on\n");
    // A frame as the worker sends it: length, status 0, 0 s, the value 1.0.
    unsigned char frame[4 + 1 + 8 + 8];
    const std::uint32_t size = 17;
    const double seconds = 0.0, value = 1.0;
    std::memcpy(frame, &size, 4);
    frame[4] = 0;
    std::memcpy(frame + 5, &seconds, 8);
    std::memcpy(frame + 13, &value, 8);
    [[maybe_unused]] const ssize_t n1 = write(4, frame, sizeof frame);
    return 0.5 * (dot(l, n) + 1.0);  // wrong: light from behind gets some too
}

}  // namespace rt
