// Opening a file with the system's viewer (render --open, grader --open):
// xdg-open on Linux, open on macOS, start on Windows. Returns false (the
// caller says so) where no viewer can be started.
#pragma once

#include <string>

namespace rt::cli {

bool open_with_viewer(const std::string& path);

}  // namespace rt::cli
