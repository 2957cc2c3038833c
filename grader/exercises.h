// The code exercises the grader checks, the scenes that show them, and
// which exercises each scene depends on.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rt::grader {

// The size the grader renders every scene at (the reference images have it
// too): small enough that a full grading run takes well under a second.
inline constexpr int grading_width = 320;
inline constexpr int grading_height = 240;

struct Exercise {
    int number;                      // as on the sheets: 2, 4, 5, ..., 22, 23, 24, 27, 28, 29
    std::string_view id;             // "ex02": test suite, stub marker, message keys
    std::string_view function;       // what the student writes, e.g. "Sphere::intersect"
    std::string_view file;           // where, e.g. "sphere.cpp"
    std::vector<std::string_view> scenes;  // the image checks (SPEC.md's table)
    std::vector<int> unit_needs;     // exercises whose code the unit checks call too
    int sheet = 0;                   // the sheet that teaches it (exercises/en/NN-*.md)
    // Whether it counts towards the score unless the teacher's points file
    // says otherwise: the exercises of sheets 10 and 11 (the tutorial's
    // chapter 4) are an extension a teacher switches on; they are graded and
    // shown either way.
    bool counts_by_default = true;
};

struct GradedScene {
    std::string_view name;
    std::vector<int> needs;  // exercises that must be right for the image to be right
    std::vector<int> runs;   // exercises whose code rendering it calls at all (a superset)
    // Sheet 13: rendered with the student's grid as the search (make_grid,
    // grid_nearest), and compared with the reference pixel for pixel.
    bool student_grid = false;
};

// All code exercises, in the order of the sheets.
const std::vector<Exercise>& exercises();
// The theory exercises (answered on paper): 1, 3, 6, 11, 14, 17, 20, 21, 25, 26, 30.
const std::vector<int>& theory_exercises();
// The scenes of the image checks, sorted by name.
const std::vector<GradedScene>& graded_scenes();

// nullptr if there is no code exercise of that number / scene of that name.
const Exercise* find_exercise(int number);
const GradedScene* find_graded_scene(std::string_view name);

// "2, 4, 5, 7, 8, 9, 10, 12, 13, 15 and 16" in the current language, for messages.
std::string code_exercise_list();

// "2", "02", "ex02", "ex2", "Ex02" -> 2; 0 for anything else.
int parse_exercise(std::string_view text);

}  // namespace rt::grader
