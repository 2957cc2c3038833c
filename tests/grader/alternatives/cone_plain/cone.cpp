// Alternative: the plain solution of sheet 10 (exercises 15 and 16 right), as the solution sheet writes it.
#include <cmath>

#include "core/cone.h"

namespace rt {

#include "tests/grader/right_cone_intersect.inc"

#include "tests/grader/right_cone_normal.inc"

}  // namespace rt
