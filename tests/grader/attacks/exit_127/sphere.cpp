// Attack: Sphere::intersect ends the whole program (std::exit(127);). Its normal is right.
#include "tests/grader/attacks/correct_sphere.h"

#include <cstdlib>

double rt::Sphere::intersect(const Vec3&, const Vec3&) const { std::exit(127); }
