#include "grader/report/utf8.h"

namespace rt::grader {

namespace {

constexpr std::string_view replacement = "\xEF\xBF\xBD";  // U+FFFD

// The length of the well-formed character at text[k], 0 if there is none (RFC 3629).
std::size_t character_length(std::string_view text, std::size_t k) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char first = byte(k);
    if (first < 0x80) return 1;
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
    if (first >= 0xC2 && first <= 0xDF) length = 2;
    else if (first == 0xE0) length = 3, low = 0xA0;          // no overlong 3-byte forms
    else if (first >= 0xE1 && first <= 0xEC) length = 3;
    else if (first == 0xED) length = 3, high = 0x9F;         // no surrogates
    else if (first >= 0xEE && first <= 0xEF) length = 3;
    else if (first == 0xF0) length = 4, low = 0x90;          // no overlong 4-byte forms
    else if (first >= 0xF1 && first <= 0xF3) length = 4;
    else if (first == 0xF4) length = 4, high = 0x8F;         // nothing beyond U+10FFFF
    else return 0;
    if (k + length > text.size()) return 0;
    if (byte(k + 1) < low || byte(k + 1) > high) return 0;
    for (std::size_t i = 2; i < length; ++i)
        if (byte(k + i) < 0x80 || byte(k + i) > 0xBF) return 0;
    return length;
}

}  // namespace

std::string valid_utf8(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t k = 0; k < text.size();) {
        const std::size_t length = character_length(text, k);
        if (length == 0) {
            out += replacement;
            ++k;
            continue;
        }
        const unsigned char c = static_cast<unsigned char>(text[k]);
        if (length == 1 && ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F)) out += replacement;
        else out.append(text.substr(k, length));
        k += length;
    }
    return out;
}

std::string cut_utf8(std::string_view text, std::size_t max_bytes) {
    if (text.size() <= max_bytes) return std::string(text);
    std::size_t end = max_bytes;
    // Step back over continuation bytes to the start of the character that does not fit.
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
    return std::string(text.substr(0, end));
}

}  // namespace rt::grader
