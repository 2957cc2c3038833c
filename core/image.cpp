#include "core/image.h"

#include <png.h>
#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>

#include "core/error.h"
#include "core/fast/zlib_stream.h"

// stb_image_write is a single-header library: exactly one file of a program
// compiles its implementation, this one. STBIW_STATIC keeps its functions
// private to this file, so they cannot clash with another copy of stb.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
// stb writes the PNG (rows, filters, chunks, checksums) and leaves the
// compression to a zlib-style function. Its own one is simple and slow (about
// 90 ms for a 1920 x 1440 render); zlib, which libpng needs anyway, on all
// cores (core/fast/zlib_stream.h) takes a fraction of that.
static unsigned char* rt_zlib_compress(unsigned char* data, int size, int* out_size, int quality);
#define STBIW_ZLIB_COMPRESS rt_zlib_compress
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#endif
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

// The compressed data in memory from malloc (stb frees it with free()), or
// nullptr on failure, which makes stb report the write as failed.
static unsigned char* rt_zlib_compress(unsigned char* data, int size, int* out_size, int /*quality*/) {
    try {
        const std::vector<unsigned char> stream = rt::zlib_compress(data, std::size_t(size));
        auto* out = static_cast<unsigned char*>(std::malloc(stream.size()));
        if (out == nullptr) return nullptr;
        std::memcpy(out, stream.data(), stream.size());
        *out_size = int(stream.size());
        return out;
    } catch (...) {
        return nullptr;  // no exception may cross stb's C code
    }
}

namespace rt {

void check_resolution(long long width, long long height) {
    if (width < 1 || height < 1) {
        std::ostringstream message;
        message << "the image size must be at least 1 x 1 pixels, got " << width << " x " << height;
        throw ImageError(message.str());
    }
    if (width > max_image_side || height > max_image_side || width * height > max_image_pixels) {
        std::ostringstream message;
        message << "an image of " << width << " x " << height << " pixels is too large: each side may have at most "
                << max_image_side << " pixels and the whole image at most " << max_image_pixels << " pixels";
        throw ImageError(message.str());
    }
}

Image::Image(int width, int height) : width(width), height(height) {
    check_resolution(width, height);
    rgb.assign(std::size_t(width) * std::size_t(height) * 3, 0);
}

namespace {

// stb hands the encoded bytes to this callback piece by piece.
void append_to_stream(void* context, void* data, int size) {
    static_cast<std::ofstream*>(context)->write(static_cast<const char*>(data), size);
}

std::string temporary_name_for(const std::filesystem::path& path) {
    std::random_device random;
    std::ostringstream name;
    name << path.filename().string() << ".tmp-" << std::hex << random() << random();
    return (path.parent_path() / name.str()).string();
}

}  // namespace

void check_writable(const std::string& path) {
    const std::string temporary = temporary_name_for(path);
    std::ofstream probe(temporary, std::ios::binary | std::ios::trunc);
    if (!probe) throw ImageError("cannot write '" + path + "': the folder does not exist or is not writable");
    probe.close();
    std::remove(temporary.c_str());
    if (std::filesystem::is_directory(path)) throw ImageError("cannot write '" + path + "': it is a folder");
}

void write_png(const std::string& path, const Image& image) {
    if (image.width < 1 || image.height < 1 || image.rgb.size() != std::size_t(image.width) * image.height * 3)
        throw ImageError("write_png: the image is empty or its pixel buffer has the wrong size");
    if (std::filesystem::is_directory(path)) throw ImageError("cannot write '" + path + "': it is a folder");
    // stb's default tries all five PNG row filters on every row; one fixed
    // filter is faster. "Up" stores each byte as its difference to the byte
    // above: a render's flat areas and smooth gradients become runs of
    // zeros and small numbers, which the run-length compression of
    // zlib_stream.h packs smaller than Paeth does, in less time (measured:
    // 1920 x 1440 main, 192 KB instead of 257 KB).
    stbi_write_force_png_filter = 2;
    const std::string temporary = temporary_name_for(path);
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw ImageError("cannot write '" + path + "': the folder does not exist or is not writable");
        const int ok = stbi_write_png_to_func(append_to_stream, &out, image.width, image.height, 3, image.rgb.data(),
                                              image.width * 3);
        out.close();
        if (!ok || !out) {
            std::remove(temporary.c_str());
            throw ImageError("cannot write '" + path + "': writing the PNG data failed (disk full?)");
        }
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);  // replaces `path` in one step
    if (error) {
        std::remove(temporary.c_str());
        throw ImageError("cannot write '" + path + "': " + error.message());
    }
}

namespace {

// libpng's simplified API reports every error in image.message and never
// longjmps through our frames; png_image_free releases what it allocated.
struct PngReader {
    png_image png{};
    PngReader() { png.version = PNG_IMAGE_VERSION; }
    ~PngReader() { png_image_free(&png); }
    PngReader(const PngReader&) = delete;
    PngReader& operator=(const PngReader&) = delete;
};

Image finish_reading(PngReader& reader, const std::string& what, PngFormat format) {
    png_image& png = reader.png;
    if (format == PngFormat::rgb8_only && png.format != PNG_FORMAT_RGB) {
        std::ostringstream message;
        message << what << " is not an 8-bit RGB PNG without alpha (";
        message << ((png.format & PNG_FORMAT_FLAG_COLOR) ? "colour" : "grey");
        if (png.format & PNG_FORMAT_FLAG_ALPHA) message << " with alpha";
        if (png.format & PNG_FORMAT_FLAG_LINEAR) message << ", 16 bit";
        if (png.format & PNG_FORMAT_FLAG_COLORMAP) message << ", palette";
        message << ")";
        throw ImageError(message.str());
    }
    try {
        check_resolution(png.width, png.height);
    } catch (const ImageError& error) {
        throw ImageError(what + ": " + error.what());
    }
    Image image(int(png.width), int(png.height));
    png.format = PNG_FORMAT_RGB;
    if (!png_image_finish_read(&png, nullptr, image.rgb.data(), int(png.width) * 3, nullptr))
        throw ImageError(what + " is damaged or truncated (libpng: " + png.message + ")");
    return image;
}

}  // namespace

Image read_png(const std::string& path, PngFormat format) {
    // Read the file ourselves: libpng's FILE* interface does not handle
    // non-ASCII paths on Windows, and a missing file gets a clear message.
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ImageError("cannot read '" + path + "': no such file, or it is not readable");
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw ImageError("cannot read '" + path + "': reading the file failed");
    try {
        return read_png_memory(bytes.data(), bytes.size(), format);
    } catch (const ImageError& error) {
        throw ImageError("'" + path + "': " + error.what());
    }
}

Image read_png_memory(const void* data, std::size_t size, PngFormat format) {
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size < 8 || std::memcmp(data, signature, 8) != 0) throw ImageError("the data are not a PNG image");
    PngReader reader;
    if (!png_image_begin_read_from_memory(&reader.png, data, size))
        throw ImageError(std::string("the PNG header is damaged (libpng: ") + reader.png.message + ")");
    return finish_reading(reader, "the PNG image", format);
}

}  // namespace rt
