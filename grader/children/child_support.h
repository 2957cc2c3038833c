// What the grader needs around its child processes, for the grading run and
// for `grader --robustness` alike: a private folder for their records, and
// how a child ended, in words for the student (the current language).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "grader/children/process.h"
#include "grader/worker/link.h"
#include "grader/worker/worker_process.h"

namespace rt::grader {

// A private folder for the children's records and pixels, removed at the end.
class WorkFolder {
public:
    WorkFolder();
    ~WorkFolder();
    WorkFolder(const WorkFolder&) = delete;
    WorkFolder& operator=(const WorkFolder&) = delete;
    std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

// The details, then "Hint: ..." with the catalogue text of `hint` (if any).
std::string with_hint(const std::string& details, std::string_view hint);
// The hint for a crash or a time-out (kind "crash" or "timeout") in an
// exercise: its own, if the catalogue has one, else the common one.
std::string trouble_hint(std::string_view exercise_id, std::string_view kind);
// "\nYour program printed: ..." with the start of what the student's code
// printed (valid UTF-8, at most a few hundred bytes); "" if it printed nothing.
std::string printed_output(const WorkerOutput& output);
std::string printed_output(const std::string& text, std::size_t dropped);

// A worker's trouble in words: the message (what happened, and in which
// function) and the hint; timed_out for the two time limits.
struct TroubleText {
    bool timed_out = false;
    bool not_run = false;
    std::string hint;     // catalogue key
    std::string message;  // with the hint
};
// `exercise_id` chooses an exercise's own hint for crashes and time-outs.
// Throws std::runtime_error for a worker that could not be started at all
// (a fault of the grader's installation, not of the student).
TroubleText trouble_text(const WorkerTrouble& trouble, std::string_view exercise_id, const ChildLimits& limits);

// The limits of a worker from the grader's --timeout and --memory: the
// time limit is processor time (it does not depend on how busy the machine
// is); the real-time limit only catches a worker that waits or sleeps.
WorkerLimits worker_limits(const ChildLimits& limits);
// "the program crashed: SIGSEGV, segmentation fault: ..."
std::string crash_text(const ChildOutcome& outcome);
// "your code threw an exception: ...", or the memory limit for std::bad_alloc.
std::string exception_text(const std::string& what, const ChildLimits& limits);
std::string seconds_text(double seconds);

}  // namespace rt::grader
