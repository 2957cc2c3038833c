#include "grader/exercises.h"

#include <algorithm>
#include <cctype>

#include "grader/messages/messages.h"

namespace rt::grader {

const std::vector<Exercise>& exercises() {
    static const std::vector<Exercise> list = {
        {2, "ex02", "Sphere::intersect", "sphere.cpp", {"example1"}, {}, 3},
        {4, "ex04", "Sphere::get_normal", "sphere.cpp", {"example2"}, {}, 4},
        {5, "ex05", "diffuse_shader", "shading.cpp", {"example2"}, {}, 4},
        {7, "ex07", "Plane::intersect", "plane.cpp", {"example3"}, {}, 5},
        {8, "ex08", "Box::get_normal", "box.cpp", {"example4"}, {}, 6},
        {9, "ex09", "reflected_direction", "shading.cpp", {"example5", "main"}, {}, 7},
        // The reflection checks look into mirror boxes, one of them lit: they
        // call the diffuse light (5), the box normal (8) and the reflected
        // direction (9) too.
        {10, "ex10", "reflection_shader", "shading.cpp", {"example5", "main"}, {5, 8, 9}, 7},
        // Sheet 10 (the tutorial's chapter 4): cylinders and cones.
        {12, "ex12", "Cylinder::intersect", "cylinder.cpp", {"cylinder_cone"}, {}, 10, false},
        {13, "ex13", "Cylinder::get_normal", "cylinder.cpp", {"cylinder_cone"}, {}, 10, false},
        {15, "ex15", "Cone::intersect", "cone.cpp", {"cylinder_cone"}, {}, 10, false},
        {16, "ex16", "Cone::get_normal", "cone.cpp", {"cylinder_cone"}, {}, 10, false},
        // Sheet 11: affine maps. The normal checks map boxes too, whose own
        // normal is exercise 8.
        {18, "ex18", "Transformed::intersect", "transformed.cpp", {"affine"}, {}, 11, false},
        {19, "ex19", "Transformed::get_normal", "transformed.cpp", {"affine"}, {8}, 11, false},
        // Sheet 12: glass. The shader's checks look through a glass box at
        // boxes (8) and follow the reflected (9) and refracted rays (22, 23).
        {22, "ex22", "refracted_direction", "glass.cpp", {"glass_sphere", "glass_box", "air_bubble"}, {}, 12, false},
        {23, "ex23", "reflectance", "glass.cpp", {"glass_sphere", "glass_box", "air_bubble"}, {}, 12, false},
        {24, "ex24", "refraction_shader", "glass.cpp", {"glass_sphere", "glass_box", "air_bubble"}, {8, 9, 22, 23}, 12, false},
        // Sheet 13: a grid of one's own. Its pictures are rendered with the
        // student's grid as the search. Filling the grid calls cell_of (27);
        // the walk calls it too, and asks spheres (2) and planes (7).
        {27, "ex27", "cell_of", "grid.cpp", {"grid_chessboard", "grid_random"}, {}, 13, false},
        {28, "ex28", "fill_grid", "grid.cpp", {"grid_chessboard", "grid_random"}, {27}, 13, false},
        {29, "ex29", "grid_nearest", "grid.cpp", {"grid_chessboard", "grid_random"}, {2, 7, 27}, 13, false},
    };
    return list;
}

const std::vector<int>& theory_exercises() {
    static const std::vector<int> list = {1, 3, 6, 11, 14, 17, 20, 21, 25, 26, 30};
    return list;
}

// Every shader calls get_normal, so a scene with spheres runs exercise 4
// even where no light falls (example1). Boxes in example5 are lit by
// ambient light only: their normal is computed but does not matter.
const std::vector<GradedScene>& graded_scenes() {
    static const std::vector<GradedScene> list = {
        // A mapped sphere, two mapped boxes and a mapped cylinder on a floor.
        {"affine", {2, 4, 5, 7, 8, 12, 13, 18, 19}, {2, 4, 5, 7, 8, 12, 13, 18, 19}},
        // Glass in example5's room: a sphere of air in a glass box (the box's
        // normal, 8, the sphere's intersect and normal, 2 and 4).
        {"air_bubble", {2, 4, 5, 7, 8, 9, 22, 23, 24}, {2, 4, 5, 7, 8, 9, 22, 23, 24}},
        // The floor mirrors the cylinders and cones (7, 9, 10), all of it lit (5).
        {"cylinder_cone", {5, 7, 9, 10, 12, 13, 15, 16}, {5, 7, 9, 10, 12, 13, 15, 16}},
        {"example1", {2}, {2, 4}},
        {"example2", {2, 4, 5}, {2, 4, 5}},
        {"example3", {2, 4, 5, 7}, {2, 4, 5, 7}},
        {"example4", {5, 7, 8}, {5, 7, 8}},
        {"example5", {2, 4, 5, 7, 9, 10}, {2, 4, 5, 7, 8, 9, 10}},
        // A glass box and a red ball behind it.
        {"glass_box", {2, 4, 5, 7, 8, 9, 22, 23, 24}, {2, 4, 5, 7, 8, 9, 22, 23, 24}},
        // A glass sphere and a red ball; the board's boxes are not lit (8 runs only).
        {"glass_sphere", {2, 4, 5, 7, 9, 22, 23, 24}, {2, 4, 5, 7, 8, 9, 22, 23, 24}},
        // example5 and random --count 400, searched with the student's grid.
        {"grid_chessboard", {2, 4, 5, 7, 9, 10, 27, 28, 29}, {2, 4, 5, 7, 8, 9, 10, 27, 28, 29}, true},
        {"grid_random", {2, 4, 5, 7, 8, 9, 10, 27, 28, 29}, {2, 4, 5, 7, 8, 9, 10, 27, 28, 29}, true},
        {"main", {2, 4, 5, 7, 8, 9, 10}, {2, 4, 5, 7, 8, 9, 10}},
    };
    return list;
}

const Exercise* find_exercise(int number) {
    for (const Exercise& e : exercises())
        if (e.number == number) return &e;
    return nullptr;
}

const GradedScene* find_graded_scene(std::string_view name) {
    for (const GradedScene& s : graded_scenes())
        if (s.name == name) return &s;
    return nullptr;
}

std::string code_exercise_list() {
    std::string list;
    const std::vector<Exercise>& all = exercises();
    for (std::size_t k = 0; k < all.size(); ++k) {
        if (k > 0) list += k + 1 == all.size() ? tr("ui.list_and") : ", ";
        list += std::to_string(all[k].number);
    }
    return list;
}

int parse_exercise(std::string_view text) {
    if (text.size() >= 2 && std::tolower(static_cast<unsigned char>(text[0])) == 'e' &&
        std::tolower(static_cast<unsigned char>(text[1])) == 'x')
        text.remove_prefix(2);
    if (text.empty() || text.size() > 3) return 0;
    int number = 0;
    for (char c : text) {
        if (!std::isdigit(static_cast<unsigned char>(c))) return 0;
        number = number * 10 + (c - '0');
    }
    return number;
}

}  // namespace rt::grader
