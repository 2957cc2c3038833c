#include "core/fast/zlib_stream.h"

#include "core/parallel.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <new>
#include <system_error>

#include "core/error.h"

namespace rt {

namespace {

// Below this a piece is not worth a thread of its own.
constexpr std::size_t min_piece = std::size_t(1) << 20;

// Raw deflate data (no zlib header or checksum) of one piece. `last`: the
// piece ends the stream (Z_FINISH); otherwise it ends with a sync flush, an
// empty stored block that brings the output to a byte boundary.
//
// Z_RLE looks for repeats only at a distance of one byte: after the PNG
// "Up" filter a render is mostly runs of zeros (flat colour) and this finds
// them in a fraction of the time of the full search, with smaller files.
std::vector<unsigned char> deflate_piece(const unsigned char* data, std::size_t size, bool last) {
    z_stream stream{};
    if (deflateInit2(&stream, Z_BEST_SPEED, Z_DEFLATED, -15, 8, Z_RLE) != Z_OK)
        throw ImageError("zlib could not start compressing (out of memory?)");
    // Room for the worst case, left uninitialised: a render compresses to a
    // few per cent, and only the pages written to are ever touched.
    const std::size_t capacity = deflateBound(&stream, uLong(size)) + 16;
    const std::unique_ptr<unsigned char[]> buffer(new (std::nothrow) unsigned char[capacity]);
    if (!buffer) {
        deflateEnd(&stream);
        throw std::bad_alloc();
    }
    stream.next_in = const_cast<unsigned char*>(data);
    stream.avail_in = uInt(size);
    stream.next_out = buffer.get();
    stream.avail_out = uInt(capacity);
    const int result = deflate(&stream, last ? Z_FINISH : Z_SYNC_FLUSH);
    const bool ok = last ? result == Z_STREAM_END : (result == Z_OK && stream.avail_in == 0);
    const std::size_t written = capacity - stream.avail_out;
    deflateEnd(&stream);
    if (!ok) throw ImageError("zlib failed to compress the image data");
    return std::vector<unsigned char>(buffer.get(), buffer.get() + written);
}

}  // namespace

std::vector<unsigned char> zlib_compress(const unsigned char* data, std::size_t size, int threads) {
    if (size > 0x40000000u) throw ImageError("zlib_compress: more than 1 GiB of data");
    const std::size_t pieces = std::clamp<std::size_t>(size / min_piece, 1, std::size_t(thread_count(1 << 20, threads)));
    const std::size_t piece_size = (size + pieces - 1) / pieces;

    // Piece k: data[begin(k) .. begin(k) + length(k)).
    auto begin = [&](std::size_t k) { return std::min(size, k * piece_size); };
    auto length = [&](std::size_t k) { return std::min(size, begin(k) + piece_size) - begin(k); };

    std::vector<std::vector<unsigned char>> compressed(pieces);
    std::vector<uLong> checksums(pieces);
    parallel_for(int(pieces), threads, [&](int k, int) {
        compressed[std::size_t(k)] = deflate_piece(data + begin(std::size_t(k)), length(std::size_t(k)), std::size_t(k) + 1 == pieces);
        checksums[std::size_t(k)] = adler32(adler32(0, nullptr, 0), data + begin(std::size_t(k)), uInt(length(std::size_t(k))));
    });

    // The stream: a two-byte header (deflate, 32 KiB window, fastest level),
    // the pieces, and the Adler-32 checksum of all the data, high byte first.
    uLong checksum = checksums[0];
    for (std::size_t k = 1; k < pieces; ++k) checksum = adler32_combine(checksum, checksums[k], z_off_t(length(k)));
    std::size_t total = 2 + 4;
    for (const auto& piece : compressed) total += piece.size();
    std::vector<unsigned char> stream;
    stream.reserve(total);
    stream.push_back(0x78);
    stream.push_back(0x01);
    for (const auto& piece : compressed) stream.insert(stream.end(), piece.begin(), piece.end());
    for (int shift = 24; shift >= 0; shift -= 8) stream.push_back(static_cast<unsigned char>(checksum >> shift));
    return stream;
}

}  // namespace rt
