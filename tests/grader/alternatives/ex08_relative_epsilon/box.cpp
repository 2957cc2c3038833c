// Correct alternative for exercise 8: "is p on this face?" with a tolerance
// that grows with the size of the numbers, face by face.
#include <algorithm>
#include <cmath>

#include "core/box.h"

namespace rt {

#include "tests/grader/given_box_intersect.inc"

Vec3 Box::get_normal(const Vec3& p) const {
    const double tolerance = 1e-9 * (norm(upper - lower) + norm(p));
    for (int i = 0; i < 3; ++i) {
        Vec3 normal{0.0, 0.0, 0.0};
        if (std::fabs(p[i] - lower[i]) <= tolerance) normal[i] = -1.0;
        if (std::fabs(p[i] - upper[i]) <= tolerance) normal[i] = 1.0;
        if (normal[i] != 0.0) return normal;
    }
    return {0.0, 0.0, 0.0};
}

}  // namespace rt
