// grader-worker: the program that runs the student's code for the grader.
//
//   grader-worker serve                answers calls of the exercise functions
//   grader-worker render SCENE [grid]  renders a graded scene (grid: with the student's grid as the search)
//   grader-worker robustness GROUP SEED   the stress cases of grader --robustness
//   grader-worker time FUNCTION        how long one call of an exercise function takes
//
// The grader (the judge) starts it; it is no use on its own. It talks only
// over its two channels (channel.h), never through files, and judges
// nothing: whatever it sends, the judge checks.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "grader/worker/channel.h"
#include "grader/worker/serve.h"

namespace {

int usage() {
    std::fprintf(stderr, "grader-worker: this program is started by the grader, not by hand\n");
    return 2;
}

}  // namespace

#ifndef RT_VERSION
#define RT_VERSION "?"
#endif

int main(int argc, char** argv) {
    if (argc == 2 && std::string(argv[1]) == "--version") {
        std::printf("grader-worker %s (the raytracing course in C++)\n", RT_VERSION);
        return 0;
    }
    int k = 1;
#if defined(_WIN32)
    // Windows: the judge names the inherited handles of the two channels.
    if (argc < 4 || std::string(argv[1]) != "--channel") return usage();
    rt::grader::worker::Channel channel(std::intptr_t(std::strtoull(argv[2], nullptr, 10)),
                                        std::intptr_t(std::strtoull(argv[3], nullptr, 10)));
    k = 4;
#else
    rt::grader::worker::Channel channel(3, 4);
#endif
    if (k >= argc) return usage();
    const std::string mode = argv[k];
    if (mode == "serve" && argc == k + 1) return rt::grader::worker::serve(channel);
    if (mode == "render" && argc == k + 2) return rt::grader::worker::render(channel, argv[k + 1], false);
    if (mode == "render" && argc == k + 3 && std::string(argv[k + 2]) == "grid")
        return rt::grader::worker::render(channel, argv[k + 1], true);
    if (mode == "time" && argc == k + 2) return rt::grader::worker::timing(channel, argv[k + 1]);
    if (mode == "robustness" && argc == k + 3)
        return rt::grader::worker::robustness(channel, argv[k + 1], std::strtoull(argv[k + 2], nullptr, 10));
    return usage();
}
