// What every object in a scene has, whatever its shape: its colour and the
// weights of the kinds of light the shader adds up.
//
// A scene writes them like the keyword arguments of the Python course:
//     rt::Sphere ball({4, -2, 0}, 1.0, {.color = red, .ambient = 0.2, .diffuse = 0.8});
// Fields that are not named keep the defaults below.
#pragma once

#include "core/vec3.h"

namespace rt {

struct Object {
    Vec3 color{1.0, 0.0, 0.0};  // RGB in [0, 1]; red unless the scene says otherwise
    double ambient = 1.0;       // weight of the object's own colour (ambient light)
    double diffuse = 0.0;       // weight of the diffuse light from the light sources
    double reflection = 0.0;    // weight of the mirror image (0 = no mirror)
    // Sheet 12 (glass): the weight of the light that passes through the
    // object (0 = not transparent), and the refractive index of its material
    // relative to what surrounds it: 1.5 for glass in air, 1 / 1.5 for a
    // bubble of air inside glass. Only a bounded object can be transparent
    // (a plane has no inside).
    double transparency = 0.0;
    double refractive_index = 1.0;
};

// Throws SceneError unless the colour and weights are finite numbers and the
// refractive index is > 0.
void check_object(const Object& object, const char* what);

}  // namespace rt
