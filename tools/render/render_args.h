// The render program's command line, parsed into a struct: a function of its
// own so that tests and the fuzzer (fuzz/) can call it without a process.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scene_registry.h"
#include "core/vec3.h"

namespace rt::cli {

struct RenderArgs {
    std::string scene;
    std::string output;  // default: SCENE.png
    std::optional<int> width, height;
    int threads = 0;
    int samples_per_pixel = 1;  // --spp
    bool brute_force = false;   // --brute-force: the benchmarks' plain search
    bool grid = false;          // --grid: your grid of sheet 13 as the search
    bool compare = false;       // --compare: beside the teacher's picture of the scene
    bool open = false;          // --open: show the picture with the system's viewer
    double scale = 1.0;
    Vec3 offset{0.0, 0.0, 0.0};
    SceneParams params;
    bool list = false;
    bool help = false;
    bool version = false;
};

// args without the program name. Throws std::invalid_argument with a message
// for the user ("--width needs a value", "unknown option '--x' (see --help)").
RenderArgs parse_render_args(const std::vector<std::string>& args);

}  // namespace rt::cli
