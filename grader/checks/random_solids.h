// The random cylinders and cones of the checks of sheet 10 (exercises 12, 13,
// 15, 16): anywhere within 100 of the origin, at any angle, from a hundredth
// to a hundred units in size.
#pragma once

#include "core/cone.h"
#include "core/cylinder.h"
#include "grader/checks/check_support.h"

namespace rt::grader {

inline Cylinder random_cylinder(Random& rng) {
    const double r = rng.log_uniform(1e-2, 1e2);
    const double h0 = rng.uniform(-3.0, 1.0) * r;
    return Cylinder(rng.in_cube(100.0), rng.unit_vector(), r, h0, h0 + rng.log_uniform(0.2, 5.0) * r);
}

inline Cone random_cone(Random& rng) {
    return Cone(rng.in_cube(100.0), rng.unit_vector(), rng.uniform(0.15, 1.2), rng.log_uniform(1e-2, 1e2));
}

}  // namespace rt::grader
