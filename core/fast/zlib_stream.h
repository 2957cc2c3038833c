// A zlib stream (RFC 1950) of a block of bytes, compressed by several threads.
//
// stb_image_write builds the PNG (rows, filters, chunks, checksums) and hands
// the filtered rows to a zlib-style compressor; this is that compressor. The
// data are cut into pieces of at least a megabyte, each piece is deflated on
// its own thread, and the pieces are joined into one stream, as pigz does:
// every piece but the last ends on a byte boundary (a "sync flush"), so the
// compressed pieces can simply be put one after the other. Any zlib or PNG
// reader decodes the result; it is only a little larger than a stream made in
// one go, because a piece cannot refer back into the piece before it.
#pragma once

#include <cstddef>
#include <vector>

namespace rt {

// The zlib stream of data[0 .. size), at zlib's fastest level, using up to
// `threads` threads (0: all cores). Throws std::bad_alloc or ImageError.
std::vector<unsigned char> zlib_compress(const unsigned char* data, std::size_t size, int threads = 0);

}  // namespace rt
