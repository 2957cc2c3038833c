// Points: what a grading run is worth, check by check.
//
// Every code exercise is worth 10 points: 6 for its unit checks and 4 for
// its pictures, shared equally among the checks of each kind (a teacher's
// points file may choose other numbers, below). Two rules
// make the points measure the work:
//   - an exercise that is not implemented yet (its function gave only the
//     stub's answers) earns 0, however many of its checks happen to pass;
//   - a check that is left out of the score (it needs another exercise that
//     does not pass, and the build has no swap-in to judge it alone) is worth
//     0 of 0; the exercise's other checks share its points meanwhile.
// Points are counted in 64ths, so that the points of the checks are exact
// binary fractions: added up by any program they give the total exactly.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "grader/grading.h"

namespace rt::grader {

inline constexpr int points_per_exercise = 10;
inline constexpr int point_parts = 64;  // points are counted in 64ths

// What a teacher chooses (grader --points FILE, a JSON file; see
// grader/points.json): the points of each exercise and the share of its
// pictures, which exercises count, the seed of the random checks for
// grading, and how visible each kind of check is in Gradescope.
struct ExercisePoints {
    double points = points_per_exercise;
    double pictures = 4.0;  // of `points`; the unit checks get the rest
    bool counts = true;     // false: graded and reported, worth 0 of 0
};
struct PointsPolicy {
    std::map<int, ExercisePoints> exercises;  // missing: the defaults above
    std::optional<std::uint64_t> seed;
    std::string checks_visibility = "visible";    // Gradescope: visible, after_due_date, after_published, hidden
    std::string pictures_visibility = "visible";
    std::string extra_visibility = "hidden";  // the package's extra checks (exNN.extra.*)
    ExercisePoints of(int exercise) const;
};
// Throws std::runtime_error with a message for the teacher (the file and what is wrong).
PointsPolicy read_points(const std::string& path);
// The policy in force (set once by the program; the defaults until then).
const PointsPolicy& points_policy();
void set_points_policy(const PointsPolicy& policy);

struct CheckScore {
    int max = 0;     // in 64ths of a point
    int earned = 0;  // in 64ths of a point
};

// One entry per check of the exercise, in order; the maxima add up to 10 points.
std::vector<CheckScore> score_checks(const ExerciseResult& exercise);

// In points.
double points(int parts);
double exercise_points(const ExerciseResult& exercise);
double total_points(const GradingReport& report);
double max_points(const GradingReport& report);

}  // namespace rt::grader
