// A scene: the camera, the point light sources and the objects.
//
// The order of the objects matters in one place only: when two objects are
// hit at exactly the same t, the one that comes first in the list wins.
#pragma once

#include <vector>

#include "core/camera.h"
#include "core/scene_object.h"
#include "core/vec3.h"

namespace rt {

struct Scene {
    Camera camera;
    std::vector<Vec3> lights;          // point light sources
    std::vector<SceneObject> objects;  // spheres, planes, boxes, cylinders, cones, in this order
    double photo_exposure = 1.0;       // 0 = no exposure curve (see renderer.h)

    explicit Scene(const Camera& camera) : camera(camera) {}

    // Appends an object (a Sphere, Plane, Box, Cylinder or Cone) or a light; returns *this so
    // that calls can be chained.
    Scene& add(const SceneObject& object);
    Scene& add_light(const Vec3& position);
};

// The same scene with every length multiplied by `scale` and then moved by
// `offset`: positions, radii, heights, plane constants, box corners, camera
// and lights.
// An ideal ray tracer renders the same image for every scale and offset.
Scene transformed(const Scene& scene, double scale, const Vec3& offset);

}  // namespace rt
