// Mutant of exercise 8: compares the coordinates of p with == to those of
// the faces; rounding makes computed hit points miss every face.
#include <algorithm>
#include <cmath>

#include "core/box.h"

namespace rt {

#include "tests/grader/given_box_intersect.inc"

Vec3 Box::get_normal(const Vec3& p) const {
    if (p.x == lower.x) return {-1, 0, 0};
    if (p.x == upper.x) return {1, 0, 0};
    if (p.y == lower.y) return {0, -1, 0};
    if (p.y == upper.y) return {0, 1, 0};
    if (p.z == lower.z) return {0, 0, -1};
    if (p.z == upper.z) return {0, 0, 1};
    return {0, 0, 0};
}

}  // namespace rt
