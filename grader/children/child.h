// The unit-check child: the grader starts itself again with an internal
// option for each exercise's unit checks (a doctest suite: ex02, ex04, ...),
// so that the exercises are checked side by side. It holds no student code
// either: each check's calls go to a worker of its own (worker/link.h). The
// child writes what happened as records (protocol.h).
#pragma once

#include <string>
#include <vector>

#include "grader/worker/worker_process.h"

namespace rt::grader {

// The names of the checks of an exercise's suite, in the order they run.
// Lists them without running them (safe in the grader itself).
std::vector<std::string> list_checks(const std::string& exercise_id);

// Runs the checks `only` (names) of the suite, each with a fresh worker
// (the program `worker`, with `limits`). Records:
//   start NAME | timing NAME FUNCTION CALLS SECONDS STUB_ANSWERS | output NAME TEXT DROPPED |
//   pass NAME | fail NAME HINT DETAILS | exception NAME WHAT |
//   trouble NAME KIND FUNCTION DETAIL | done
// result_path: a file, or "fd:N" for an inherited pipe (run_child's channel).
int run_unit_child(const std::string& exercise_id, const std::vector<std::string>& only, const std::string& result_path,
                   const std::string& worker, const WorkerLimits& limits);

}  // namespace rt::grader
