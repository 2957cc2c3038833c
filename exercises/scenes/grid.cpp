// Scenes for sheet 13 (a grid of one's own, exercises 27 to 29). The grader
// renders them with the student's grid as the search (render --grid does the
// same): the pictures must be the plain search's, pixel for pixel.
#include "core/scene_registry.h"

// example5 as it is: a hundred boxes of the chessboard, five walls, two mirror spheres.
RT_SCENE(grid_chessboard, "example5, for sheet 13: render grid_chessboard --grid searches with your grid") {
    return rt::find_scene("example5")->make(params);
}

// The benchmarks' scene with 400 random spheres and boxes (render random --count 400).
RT_SCENE(grid_random, "400 random spheres and boxes (random --count 400), for sheet 13's grid") {
    rt::SceneParams many = params;
    many.count = 400;
    return rt::find_scene("random")->make(many);
}
