// Mutant of exercise 8: the right face, but the normal points into the box.
#include <algorithm>
#include <cmath>

#include "core/box.h"

namespace rt {

#include "tests/grader/given_box_intersect.inc"

Vec3 Box::get_normal(const Vec3& p) const {
    const Vec3 centre = 0.5 * (lower + upper);
    const Vec3 edges = upper - lower;
    const Vec3 q{(p.x - centre.x) / edges.x, (p.y - centre.y) / edges.y, (p.z - centre.z) / edges.z};
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::fabs(q[i]) > std::fabs(q[k])) k = i;
    Vec3 normal{0.0, 0.0, 0.0};
    normal[k] = q[k] > 0.0 ? -1.0 : 1.0;
    return normal;
}

}  // namespace rt
