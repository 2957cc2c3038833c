// The little the programs need to know about the terminal they print to.
// The only platform-specific code of the project lives in terminal.cpp.
#pragma once

#include <cstdio>

namespace rt::cli {

// True if the stream is an interactive terminal (not a file or a pipe).
bool is_terminal(std::FILE* stream);

// True if coloured output suits the stream: a terminal, and NO_COLOR unset.
bool use_colour(std::FILE* stream);

}  // namespace rt::cli
