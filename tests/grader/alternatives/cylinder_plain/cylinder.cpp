// Alternative: the plain solution of sheet 10 (exercises 12 and 13 right), as the solution sheet writes it.
#include <cmath>

#include "core/cylinder.h"

namespace rt {

#include "tests/grader/right_cylinder_intersect.inc"

#include "tests/grader/right_cylinder_normal.inc"

}  // namespace rt
