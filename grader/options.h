// The grader's command line.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grader/messages/messages.h"

namespace rt::grader {

struct Options {
    std::vector<int> exercises;  // empty = all code exercises
    bool list = false;
    bool help = false;
    bool version = false;
    bool open = false;  // --open: show grader-output/index.html with the system's viewer
    bool verbose = false;
    bool regenerate = false;  // grader-reference only
    bool robustness = false;  // the stress cases' lesson (grader --robustness)
    std::string json, junit;  // report files, "" = none
    std::string output = "grader-output";
    std::string references;   // default: the course's grader/references
    std::optional<Language> language;
    double timeout_seconds = 5.0;
    long long memory_mb = 2048;
    std::optional<std::uint64_t> seed;  // --seed; without it a graded run draws a fresh one
    std::string worker;       // --worker: the program that runs the student's code
    std::string points;       // --points: the teacher's points file ("" = the defaults)

    // The internal child mode (--internal-child unit ex02).
    std::string child_kind, child_target, result;
    std::vector<std::string> only;
};

// Throws std::invalid_argument with a message for the user (current language).
// `teacher`: the reference build, which also knows --regenerate.
Options parse_options(int argc, char** argv, bool teacher);

// The language asked for with --lang, looked up before anything else is said.
std::optional<Language> language_option(int argc, char** argv);

}  // namespace rt::grader
