// The grader's child processes: the only place where student code runs.
//
// The grader starts itself again with an internal option for each
// exercise's unit checks (a doctest suite: ex02, ex04, ...) and for each
// scene to render; the child writes what happened as records (protocol.h).
#pragma once

#include <string>
#include <vector>

namespace rt::grader {

// The names of the checks of an exercise's suite, in the order they run.
// Lists them without running them (safe in the grader itself).
std::vector<std::string> list_checks(const std::string& exercise_id);

// Runs the checks `only` (names) of the suite. Records:
//   start NAME | pass NAME | fail NAME HINT DETAILS | exception NAME WHAT | done
int run_unit_child(const std::string& exercise_id, const std::vector<std::string>& only, const std::string& result_path);

// Renders the scene at the grading size; writes the pixels (raw 8-bit RGB,
// row by row) to pixels_path. Records:
//   image SCENE W H | colours NAN INF ROW COLUMN COLOUR | coverage N0 N1 N2 N3 | done
//   exception WHAT  (when the student code threw)
int run_render_child(const std::string& scene, const std::string& result_path, const std::string& pixels_path);

}  // namespace rt::grader
