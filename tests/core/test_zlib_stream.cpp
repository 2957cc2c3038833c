#include <doctest/doctest.h>
#include <zlib.h>

#include <cstdint>
#include <random>
#include <vector>

#include "core/fast/zlib_stream.h"

namespace {

// What zlib's own decoder makes of the stream: it checks the header, every
// block and the Adler-32 checksum at the end.
std::vector<unsigned char> inflate_all(const std::vector<unsigned char>& stream, std::size_t expected_size) {
    std::vector<unsigned char> out(expected_size + 1);  // one byte more: a too long result shows
    uLongf size = uLongf(out.size());
    const int result = uncompress(out.data(), &size, stream.data(), uLong(stream.size()));
    REQUIRE(result == Z_OK);
    out.resize(size);
    return out;
}

// Like a filtered render: long runs of one byte, and some noise.
std::vector<unsigned char> sample_data(std::size_t size, unsigned seed) {
    std::mt19937 random(seed);
    std::vector<unsigned char> data(size);
    for (std::size_t k = 0; k < size;) {
        const std::size_t run = std::min<std::size_t>(size - k, 1 + random() % 3000);
        const unsigned char value = static_cast<unsigned char>(random());
        const bool noisy = random() % 4 == 0;
        for (std::size_t e = k + run; k < e; ++k) data[k] = noisy ? static_cast<unsigned char>(random()) : value;
    }
    return data;
}

}  // namespace

TEST_SUITE("image") {
    TEST_CASE("zlib_compress: zlib decodes every stream to the original bytes, for any number of threads") {
        const std::size_t mega = std::size_t(1) << 20;
        for (const std::size_t size : {std::size_t(0), std::size_t(1), std::size_t(1000), mega - 1, mega, 2 * mega + 3,
                                       5 * mega + 12345}) {
            const std::vector<unsigned char> data = sample_data(size, unsigned(size));
            for (const int threads : {1, 2, 3, 8}) {
                CAPTURE(size);
                CAPTURE(threads);
                const std::vector<unsigned char> stream = rt::zlib_compress(data.data(), data.size(), threads);
                REQUIRE(stream.size() >= 6);
                CHECK((stream[0] * 256 + stream[1]) % 31 == 0);  // the header's own check
                CHECK(inflate_all(stream, size) == data);
            }
        }
    }

    TEST_CASE("zlib_compress: the pieces cost little: within 1 % of one stream, and runs shrink a lot") {
        const std::vector<unsigned char> data = sample_data(std::size_t(8) << 20, 7);
        const std::vector<unsigned char> one = rt::zlib_compress(data.data(), data.size(), 1);
        const std::vector<unsigned char> eight = rt::zlib_compress(data.data(), data.size(), 8);
        CHECK(double(eight.size()) <= 1.01 * double(one.size()));
        const std::vector<unsigned char> zeros(std::size_t(4) << 20, 0);
        CHECK(rt::zlib_compress(zeros.data(), zeros.size(), 2).size() < zeros.size() / 100);
    }
}
