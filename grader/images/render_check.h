// Rendering a scene for an image check: the same pixels as rt::render, plus
// what the grader wants to tell the student about them: pixels whose colour
// is NaN or infinite, and how many pixels each kind of object covers.
#pragma once

#include <array>

#include "core/image.h"
#include "core/scene.h"
#include "core/vec3.h"

namespace rt::grader {

// In the order of SceneObject::Shape, after "nothing".
enum ObjectKind { nothing = 0, spheres = 1, planes = 2, boxes = 3, cylinders = 4, cones = 5, transformed = 6 };
inline constexpr int object_kinds = 7;
inline constexpr const char* object_kind_names[object_kinds] = {"none",     "sphere", "plane",      "box",
                                                                "cylinder", "cone",   "transformed"};

struct CheckedRender {
    Image image;
    long long nan_pixels = 0;       // drawn magenta, as rt::render does
    long long infinite_pixels = 0;  // a channel is +-inf (no NaN)
    int first_bad_row = -1, first_bad_column = -1;  // the first such pixel (row by row)
    Vec3 first_bad_colour;
    std::array<long long, object_kinds> coverage{};  // pixels whose camera ray hits nothing / a sphere / ...
};

// Renders at the camera's resolution with `threads` threads (0 = one per core).
// With student_grid the search is the student's grid of sheet 13 (make_grid,
// grid_nearest), else the plain scan. Exceptions from the objects' code are passed on.
CheckedRender render_checked(const Scene& scene, int threads = 0, bool student_grid = false);

}  // namespace rt::grader
