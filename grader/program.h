// The grader program as a function, so that the same code makes `grader`
// (the student's code), `grader-reference` (the teacher's, which can also
// regenerate the reference images) and the self-tests' graders.
#pragma once

#include <string>

namespace rt::grader {

int run_program(int argc, char** argv, bool teacher);

// grader-reference --regenerate: renders every graded scene with the code
// linked into this program and writes the images and the manifest into
// `folder`. Returns the exit status.
int regenerate_references(const std::string& folder);

}  // namespace rt::grader
