// Fault: Plane::intersect loops forever (a loop whose condition never
// changes). The grader must stop it after --timeout and grade the rest.
#include <cmath>

#include "core/plane.h"

namespace rt {

double Plane::intersect(const Vec3& v, const Vec3& w) const {
    volatile bool searching = true;  // never set to false
    double s = -(d + dot(n, v));
    while (searching) s = s * 0.5 + dot(n, w);
    return s;
}

Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
