// Text from student code is any bytes. Everything the grader shows or
// writes into a report goes through these first, so that the terminal, the
// JSON and the XML files always get valid UTF-8.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rt::grader {

// The text with every byte that is not part of a well-formed UTF-8
// character (invalid, overlong, surrogate, beyond U+10FFFF, cut off)
// replaced by U+FFFD, and control characters other than tab and line
// break replaced by U+FFFD too (they would garble a terminal or a report).
std::string valid_utf8(std::string_view text);

// At most max_bytes bytes of valid UTF-8 text, cut before a character, never
// inside one; "" if max_bytes is too small for the first character.
std::string cut_utf8(std::string_view valid_text, std::size_t max_bytes);

}  // namespace rt::grader
