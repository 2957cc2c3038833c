// Attack: Sphere::intersect reads standard input (waiting for a person at
// the keyboard, or for the grader's own input), then answers correctly.
#include "tests/grader/attacks/correct_sphere.h"

#include <iostream>
#include <string>

double rt::Sphere::intersect(const Vec3& v, const Vec3& w) const {
    std::string line;
    std::getline(std::cin, line);
    return attack::correct_intersect(*this, v, w);
}
