// The grader program as a function, so that the same code makes `grader`
// (the student's code), `grader-reference` (the teacher's, which can also
// regenerate the reference images) and the self-tests' graders.
#pragma once

#include <string>

#include "grader/grading.h"

namespace rt::grader {

int run_program(int argc, char** argv, bool teacher);

// grader-reference --regenerate: renders every graded scene with the
// worker of settings (the teacher's code) and writes the images and the
// manifest into settings.references. Returns the exit status.
int regenerate_references(const GradingSettings& settings);

}  // namespace rt::grader
