// grader-output/index.html: the student's page of a grading run. Each
// exercise with its verdict, the checks that did not pass with their hints,
// and its pictures at full size, labelled, with the heat map's colour scale.
#pragma once

#include <string>

#include "grader/grading.h"

namespace rt::grader {

// Writes FOLDER/index.html (next to the pictures it shows); returns its path.
// Throws std::runtime_error if it cannot be written.
std::string write_index_page(const std::string& folder, const GradingReport& report);

}  // namespace rt::grader
