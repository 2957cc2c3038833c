// Correct alternative for exercise 8: the face nearest to p, found by
// comparing the distances of p from all six face planes.
#include <algorithm>
#include <cmath>

#include "core/box.h"

namespace rt {

#include "tests/grader/given_box_intersect.inc"

Vec3 Box::get_normal(const Vec3& p) const {
    Vec3 normal{-1.0, 0.0, 0.0};
    double best = std::fabs(p.x - lower.x);
    for (int i = 0; i < 3; ++i) {
        for (double sign : {-1.0, 1.0}) {
            const double face = sign < 0.0 ? lower[i] : upper[i];
            const double distance = std::fabs(p[i] - face);
            if (distance < best) {
                best = distance;
                normal = {0.0, 0.0, 0.0};
                normal[i] = sign;
            }
        }
    }
    return normal;
}

}  // namespace rt
