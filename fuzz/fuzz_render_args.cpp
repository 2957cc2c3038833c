// Fuzz target: the render program's command line. The input is split at
// newlines into arguments; parsing must give options or a std::invalid_argument
// with a message, never a crash, and what it accepts must be in range.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/image.h"
#include "tools/render/render_args.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args(1);
    for (std::size_t k = 0; k < size; ++k) {
        if (data[k] == '\n') args.emplace_back();
        else args.back().push_back(char(data[k]));
    }
    try {
        const rt::cli::RenderArgs o = rt::cli::parse_render_args(args);
        const bool sane = (!o.width || (*o.width >= 1 && *o.width <= rt::max_image_side)) &&
                          (!o.height || (*o.height >= 1 && *o.height <= rt::max_image_side)) && o.threads >= 0 &&
                          o.threads <= 1024 && o.scale > 0.0 && std::isfinite(o.scale) && rt::is_finite(o.offset);
        if (!sane) __builtin_trap();
    } catch (const std::invalid_argument& e) {
        if (std::string(e.what()).empty()) __builtin_trap();  // every refusal says why
    }
    return 0;
}
