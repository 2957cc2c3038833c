// What the student reads: the table of exercises and the details of what
// failed, on the terminal; and the same results as files for Gradescope
// (results.json) and for CI (JUnit XML).
#pragma once

#include <cstdio>
#include <string>

#include "grader/grading.h"

namespace rt::grader {

struct PrintStyle {
    bool colour = false;   // ANSI colours (only on a terminal, never with NO_COLOR)
    bool verbose = false;  // every check, also those that passed
};

void print_report(std::FILE* out, const GradingReport& report, const PrintStyle& style);

struct RobustnessReport;

// A problem that stopped the grading: what kind ("reference images",
// "grading") and what happened. Empty text: none.
struct GradingError {
    std::string kind;
    std::string text;
};

// Gradescope's autograder results.json. `error`, if not empty, is a problem
// that stopped the grading (the file is written anyway, with score 0).
// Throws std::runtime_error if the file cannot be written.
// `lesson` (grader --robustness), if given, adds one test per stress case,
// worth 0 of 0 points: information that never changes the score.
void write_gradescope_json(const std::string& path, const GradingReport* report, const GradingError& error,
                           const RobustnessReport* lesson = nullptr);
// JUnit XML; the lesson's cases form a suite "robustness" of their own, which
// fails only where the student code crashed or hung.
void write_junit_xml(const std::string& path, const GradingReport* report, const GradingError& error,
                     const RobustnessReport* lesson = nullptr);

}  // namespace rt::grader
