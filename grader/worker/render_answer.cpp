#include "grader/worker/render_answer.h"

#include "grader/worker/wire.h"

namespace rt::grader::wire {

std::string encode_render(const CheckedRender& r) {
    Writer out;
    out.u8(std::uint8_t(Status::value));
    out.u32(std::uint32_t(r.image.width)), out.u32(std::uint32_t(r.image.height));
    out.u64(std::uint64_t(r.nan_pixels)), out.u64(std::uint64_t(r.infinite_pixels));
    out.i32(r.first_bad_row), out.i32(r.first_bad_column);
    out.vec(r.first_bad_colour);
    for (long long c : r.coverage) out.u64(std::uint64_t(c));
    return out.bytes() + std::string(reinterpret_cast<const char*>(r.image.rgb.data()), r.image.rgb.size());
}

std::string encode_render_exception(std::string_view what) {
    Writer out;
    out.u8(std::uint8_t(Status::exception));
    out.text(what.substr(0, max_message));
    return out.bytes();
}

RenderAnswer decode_render(std::string_view bytes, int width, int height) {
    Reader in(bytes);
    RenderAnswer answer;
    const std::uint8_t status = in.u8();
    if (status == std::uint8_t(Status::exception)) {
        answer.exception = in.text();
        if (answer.exception.size() > max_message) answer.exception.resize(max_message);
        in.expect_end();
        return answer;
    }
    if (status != std::uint8_t(Status::value)) throw WireError("an unknown answer");
    if (in.u32() != std::uint32_t(width) || in.u32() != std::uint32_t(height)) throw WireError("a picture of the wrong size");
    CheckedRender r;
    const long long pixels = (long long)width * height;
    r.nan_pixels = (long long)in.u64(), r.infinite_pixels = (long long)in.u64();
    r.first_bad_row = in.i32(), r.first_bad_column = in.i32();
    r.first_bad_colour = in.vec();
    long long covered = 0;
    for (long long& c : r.coverage) {
        c = (long long)in.u64();
        if (c < 0 || c > pixels) throw WireError("a pixel count out of range");
        covered += c;
    }
    if (covered != pixels || r.nan_pixels < 0 || r.nan_pixels > pixels || r.infinite_pixels < 0 ||
        r.infinite_pixels > pixels || r.first_bad_row < -1 || r.first_bad_row >= height || r.first_bad_column < -1 ||
        r.first_bad_column >= width)
        throw WireError("the counts of the picture do not add up");
    r.image = Image(width, height);
    // The pixels are what is left: exactly width * height * 3 bytes.
    const std::size_t header = 1 + 4 + 4 + 8 + 8 + 4 + 4 + 24 + object_kinds * 8;
    if (bytes.size() != header + r.image.rgb.size()) throw WireError("the picture has the wrong number of bytes");
    std::copy(bytes.begin() + std::ptrdiff_t(header), bytes.end(), r.image.rgb.begin());
    answer.render = std::move(r);
    return answer;
}

}  // namespace rt::grader::wire
