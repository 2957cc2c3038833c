#include "tools/cli/terminal.h"

#include <cstdlib>

#if defined(_WIN32)
#include <io.h>
#define RT_ISATTY _isatty
#define RT_FILENO _fileno
#else
#include <unistd.h>
#define RT_ISATTY isatty
#define RT_FILENO fileno
#endif

namespace rt::cli {

bool is_terminal(std::FILE* stream) { return RT_ISATTY(RT_FILENO(stream)) != 0; }

bool use_colour(std::FILE* stream) {
    // https://no-color.org: any non-empty NO_COLOR switches colour off.
    const char* no_colour = std::getenv("NO_COLOR");
    if (no_colour != nullptr && no_colour[0] != '\0') return false;
    return is_terminal(stream);
}

}  // namespace rt::cli
