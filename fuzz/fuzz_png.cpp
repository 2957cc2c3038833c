// Fuzz target: the PNG reader must turn any bytes into an image or an
// ImageError, never a crash, a hang or a leak (libFuzzer; see tools/fuzz.sh).
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "core/image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    for (const rt::PngFormat format : {rt::PngFormat::any, rt::PngFormat::rgb8_only}) {
        try {
            const rt::Image image = rt::read_png_memory(data, size, format);
            // A decoded image is exactly as large as it says.
            if (image.rgb.size() != std::size_t(image.width) * std::size_t(image.height) * 3) __builtin_trap();
        } catch (const rt::ImageError&) {
            // the expected answer to a broken file
        }
    }
    return 0;
}
