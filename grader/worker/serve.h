// The worker's modes (grader/worker/main.cpp): answering calls, rendering a
// scene, running the stress cases of grader --robustness.
#pragma once

#include <cstdint>
#include <string>

#include "grader/worker/channel.h"

namespace rt::grader::worker {

// Answers calls until the judge closes the request channel. Returns the
// exit status (0; 3 if the judge sent something malformed).
int serve(Channel& channel);

// Renders the scene at the grading size with the plain search (exact for
// any student function), or with the student's grid of sheet 13 as the
// search, and sends one answer (render_answer.h).
int render(Channel& channel, const std::string& scene, bool student_grid);

// Times one exercise function ("Sphere::intersect", ...) on ordinary inputs
// and sends "CALLS SECONDS" (processor time).
int timing(Channel& channel, const std::string& function);

// Runs a group of stress cases and sends their records as one text frame.
int robustness(Channel& channel, const std::string& group, std::uint64_t seed);

}  // namespace rt::grader::worker
