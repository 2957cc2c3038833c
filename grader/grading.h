// The grading run: unit checks and image checks of the requested
// exercises, each in a child process, and what came out of them.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "grader/exercises.h"
#include "grader/children/process.h"
#include "grader/images/render_check.h"
#include "grader/worker/link.h"

namespace rt::grader {

enum class Outcome {
    passed,
    failed,     // a wrong answer or a wrong picture
    blocked,    // depends on an exercise that does not pass yet ("needs exercise N first")
    crashed,    // the student code crashed or threw
    timed_out,  // ... or ran too long
    not_run,    // given up after repeated time-outs
};
std::string_view outcome_name(Outcome outcome);  // "passed", "failed", ... (for files and tests)

struct CheckResult {
    std::string id;       // "ex02.head_on" (a unit check) or "ex02.image.example1"
    std::string title;    // in the current language
    Outcome outcome = Outcome::not_run;
    std::string hint;     // catalogue key of the hint, "" if none
    std::string message;  // what was wrong, with the hint; empty if passed
    std::vector<int> blocked_by;
    bool image = false;
    std::vector<std::string> pictures;  // for image checks: render, difference, strip
    std::string printed;                // what the student's code printed during the check ("" if nothing)
    std::vector<int> swapped;           // checked with the teacher's code of these exercises (swap-in)
    bool counted = true;                // false: left out of the score (it needs another exercise, no swap-in)
};

struct ExerciseResult {
    const Exercise* exercise = nullptr;
    std::vector<CheckResult> checks;  // the unit checks, then the image checks
    bool not_implemented = false;     // every answer of its function was the stub's
    std::map<std::string, CallTiming> calls;  // of each function during the unit checks

    int count(bool images, bool passed_only) const;
    bool passed() const;
    // Every check that counts passes: those left out of the score (they wait
    // for another exercise, without swap-in) do not make it fail.
    bool judged_passed() const;
    bool unit_checks_passed() const;
    bool unit_checks_crashed() const;  // a crash or a time-out in the unit checks
    bool unit_checks_blocked() const;  // some wait for another exercise
};

struct GradingSettings {
    std::vector<int> exercises;  // what to grade; empty = all
    std::string program;         // this program (started again for the unit-check children)
    std::string worker;          // the program that runs the student's code (grader-worker)
    // The swap-in workers WORKER-swap-N, by exercise, where the build has them
    // (Linux): the student's function of exercise N with the teacher's code
    // for everything else. Empty: no swap-in.
    std::map<int, std::string> swap_workers;
    std::string student_folder;  // the files the worker was built from ("" for another worker: --worker)
    std::string reference_worker;  // the teacher's worker, to compare speeds with ("" if the build has none)
    // The SHA-256 the manifest of the references must have ("" = any): the
    // build's own references are checked against the digest taken when the
    // grader was built, so that nobody can swap them between two runs.
    std::string expected_manifest;
    std::string references;      // folder of the reference images
    std::string output;          // folder for the pictures
    ChildLimits limits;
    std::uint64_t seed = 1;
};

struct GradedFile {
    std::string name;    // "sphere.cpp"
    std::string sha256;  // of its content when it was graded ("" if unreadable)
    bool newer_than_worker = false;  // changed after the worker was built: not what was graded
};

struct GradingReport {
    std::vector<ExerciseResult> exercises;  // the requested ones, in the order of the sheets
    std::vector<std::string> warnings;
    std::vector<std::string> errors;        // the grade is not to be trusted (stale reference images, ...)
    std::string output;
    std::uint64_t seed = 0;  // of the random checks
    double seconds = 0.0;
    // What produced the grade.
    std::string manifest_sha256;      // of the reference images' manifest
    std::vector<GradedFile> files;    // the student's files (when the worker is the build's own)
    bool swap_in = false;
    bool all_passed() const;
    bool judged_passed() const;  // the exit status: every counted check of every exercise passes
};

// A graded scene rendered by a worker (grader-worker render SCENE) at the
// grading size; when !ok, the student's code failed there, and outcome,
// hint and message say how. Throws std::runtime_error if no worker starts.
struct WorkerRender {
    bool ok = false;
    Outcome outcome = Outcome::crashed;  // when !ok
    std::string hint;                    // when !ok
    std::string message;                 // when !ok
    std::string printed;                 // what the student's code printed while rendering
    CheckedRender render;
};
// `program`: the worker to use (settings.worker, or a swap-in worker).
WorkerRender render_in_worker(const GradingSettings& settings, const std::string& scene, const std::string& program);

// The student's files of settings.student_folder with their SHA-256.
std::vector<GradedFile> graded_files(const GradingSettings& settings);

// The swap-in workers next to `worker`, if all of them are there.
std::map<int, std::string> find_swap_workers(const std::string& worker);

// Throws ReferenceError when the reference images are unusable and
// std::runtime_error when the work cannot be done at all (no child starts,
// the picture folder cannot be written).
GradingReport grade(const GradingSettings& settings);

// The unit checks alone, without pictures, of settings.exercises (empty =
// all) and of the exercises they depend on, by number (grader --robustness
// asks them first: a formula that is wrong for ordinary rays is not measured).
std::map<int, ExerciseResult> check_units(const GradingSettings& settings);

}  // namespace rt::grader
