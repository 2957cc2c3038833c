// `grader --robustness`: the numerical stress cases (grader/robustness/stress,
// library rt_stress) run on the student's code, and a lesson about where and
// why their formulas lose digits. A lesson, not a check: it never changes
// the grade (the exit status says only whether the code crashed or hung).
//
// The cases come in four groups, each measured in a child process of its own
// (the grader's time and memory limits, crash reports):
//   sphere   exercise 2: Sphere::intersect against the exact oracle
//   plane    exercise 7: Plane::intersect
//   box      exercise 8: Box::get_normal (Box::intersect is given)
//   scenes   shadows and mirrors through every exercise and the given shader
//            (asked for with exercise 4, 5, 9 or 10, or with all)
// A group is measured only when the unit checks of its exercises pass: a
// formula that is wrong for ordinary rays has nothing to teach here.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "grader/robustness/stress/stress.h"
#include "grader/grading.h"

namespace rt::grader {

// Rays per case: the library's default is 20 000; half of it keeps the whole
// lesson at about a second and still shows every effect the bench measures.
inline constexpr long long robustness_trials = 10000;

// Why an exercise of a group was not measured.
enum class Readiness { ready, not_implemented, failing, crashed };

struct LessonGroup {
    std::string id;              // "sphere", "plane", "box", "scenes"
    std::vector<int> exercises;  // whose code it measures
    enum class State { measured, not_ready, crashed, timed_out, no_oracle } state = State::measured;
    std::vector<std::pair<int, Readiness>> not_ready;  // State::not_ready: which exercise, and why
    std::string message;                    // State::crashed / timed_out: what happened, with a hint
    std::vector<stress::CaseResult> cases;  // State::measured: the cases that judge this group's code

    int fragile() const;  // cases that did not pass
};

struct RobustnessReport {
    std::vector<LessonGroup> groups;
    long long trials = robustness_trials;
    std::uint64_t seed = 1;
    std::string oracle;  // the oracle's number type, "__float128" or "long double"
    double seconds = 0.0;
    bool crashed() const;  // the student code crashed or hung somewhere
};

// The parent: the unit checks of the groups' exercises, then the stress
// cases of each ready group in a child. Throws std::runtime_error when no
// child can be started.
RobustnessReport run_robustness(const GradingSettings& settings);


// ---- the lesson (lesson.cpp) ---------------------------------------------------------------
// The whole lesson for the terminal (`colour`: ANSI colours).
void print_lesson(std::FILE* out, const RobustnessReport& report, bool colour);
// "exercise 2" or "shadows and mirrors"
std::string group_name(const LessonGroup& group);
// One case: its title, and its figures with, for a fragile case, why and
// the robust way (for results.json and JUnit).
std::string case_title(const stress::CaseResult& c);
std::string case_lesson(const stress::CaseResult& c);
// Why a group was not measured, or how it crashed.
std::string group_status(const LessonGroup& group);
// Whether the lesson knows the case of this name (the self-tests ask it for
// every case the stress library runs), and whether a case is deliberately
// left out because it measures the core, not the student's code.
bool has_lesson(std::string_view case_name);
bool core_only_case(std::string_view case_name);

}  // namespace rt::grader
