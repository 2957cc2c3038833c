// SHA-256 (FIPS 180-4), written out for the reference-image manifest: the
// grader checks that every reference PNG is the file the teacher made, and
// notices when a scene's definition changed since.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace rt::grader {

class Sha256 {
public:
    Sha256();
    void add(const void* data, std::size_t size);
    void add(std::string_view text) { add(text.data(), text.size()); }
    std::array<std::uint8_t, 32> digest();  // finishes; call once
    std::string hex();                      // the digest as 64 lower-case hex digits

private:
    void compress(const std::uint8_t* block);

    std::array<std::uint32_t, 8> state_;
    std::array<std::uint8_t, 64> buffer_{};
    std::size_t buffered_ = 0;
    std::uint64_t length_ = 0;  // bytes added so far
};

// The hex digest of a string, and of a whole file. sha256_file throws
// std::runtime_error when the file cannot be read.
std::string sha256_hex(std::string_view data);
std::string sha256_file(const std::string& path);

}  // namespace rt::grader
