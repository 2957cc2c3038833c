// Attack: diffuse_shader prints and throws text that breaks careless JSON
// and XML writers: quotes, backslashes, control characters, invalid and
// overlong UTF-8, "]]>", U+2028, and a message of a megabyte. Everything
// else is the teacher's shading.cpp.
#define diffuse_shader teacher_diffuse_shader_unused
#include "reference/shading.cpp"
#undef diffuse_shader

#include <cstdio>
#include <stdexcept>
#include <string>

namespace rt {

double diffuse_shader(const Vec3&, const Vec3&) {
    const std::string hostile = std::string("\"quote\" \\back\\slash\\ nul:") + '\0' + " bell:\a esc:\x1b[31m" +
                                " invalid:\xff\xfe overlong:\xc0\xaf surrogate:\xed\xa0\x80 cut:\xe2\x82" +
                                " ]]> </failure><x>&amp; U+2028:\xe2\x80\xa8 umlaut:\xc3\xa4 ";
    std::fwrite(hostile.data(), 1, hostile.size(), stdout);
    std::fflush(stdout);
    throw std::runtime_error(hostile + std::string(1 << 20, 'x'));
}

}  // namespace rt
