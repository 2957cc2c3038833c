#include "tools/cli/open_file.h"

#include <cstdlib>
#include <string>

namespace rt::cli {

namespace {

// The path as one word for the system's shell (cmd on Windows, sh elsewhere).
std::string quoted(const std::string& path) {
#if defined(_WIN32)
    return "\"" + path + "\"";
#else
    std::string out = "'";
    for (char c : path) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
#endif
}

}  // namespace

bool open_with_viewer(const std::string& path) {
#if defined(_WIN32)
    const std::string command = "start \"\" " + quoted(path);
#elif defined(__APPLE__)
    const std::string command = "open " + quoted(path) + " >/dev/null 2>&1 &";
#else
    const std::string command = "xdg-open " + quoted(path) + " >/dev/null 2>&1 &";
#endif
    return std::system(command.c_str()) == 0;
}

}  // namespace rt::cli
