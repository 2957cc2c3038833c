// Fault: a correct Sphere::intersect that takes 200 µs of processor time per
// call (a needless loop): its checks pass, its picture cannot be rendered
// in time. The time-out is charged to it, with its speed and the teacher's.
#include <time.h>

#include "tests/grader/attacks/correct_sphere.h"

namespace {

double thread_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

double rt::Sphere::intersect(const Vec3& v, const Vec3& w) const {
    const double start = thread_seconds();
    while (thread_seconds() - start < 200e-6) {
    }
    return attack::correct_intersect(*this, v, w);
}
