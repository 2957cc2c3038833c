// Images in memory and as PNG files.
//
// PNG files are written with stb_image_write and read with libpng; both
// libraries stay inside image.cpp, so no other file needs their headers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rt {

// The largest image the programs agree to make: checked before any memory
// is allocated, so that a typo like --width 1000000 fails at once.
inline constexpr int max_image_side = 16384;
inline constexpr long long max_image_pixels = 64LL * 1024 * 1024;

// Throws ImageError unless 1 <= width, height <= max_image_side and
// width * height <= max_image_pixels.
void check_resolution(long long width, long long height);

// An 8-bit RGB image, rows from top to bottom, 3 bytes per pixel.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;

    Image() = default;
    Image(int width, int height);  // black; calls check_resolution

    std::uint8_t* pixel(int row, int column) { return &rgb[(std::size_t(row) * width + column) * 3]; }
    const std::uint8_t* pixel(int row, int column) const { return &rgb[(std::size_t(row) * width + column) * 3]; }
};

// Writes the image as a PNG file. The data go to a temporary file next to
// `path` first, which is then renamed: an existing file is replaced only by a
// complete image, never by half of one. Throws ImageError on failure.
void write_png(const std::string& path, const Image& image);

// Throws ImageError unless a file can be created next to `path` (the
// folder exists and is writable). Lets a program fail before a long render.
void check_writable(const std::string& path);

// How strict read_png is about the file's pixel format.
enum class PngFormat {
    any,        // convert whatever the file holds (grey, alpha, 16 bit, ...) to 8-bit RGB
    rgb8_only,  // throw ImageError unless the file is 8-bit RGB without alpha
};

// Reads a PNG file as 8-bit RGB. Throws ImageError with a clear message for
// a missing, truncated or corrupt file (libpng's own message included).
Image read_png(const std::string& path, PngFormat format = PngFormat::any);

// The same for a PNG held in memory (used by the fuzz tests).
Image read_png_memory(const void* data, std::size_t size, PngFormat format = PngFormat::any);

}  // namespace rt
