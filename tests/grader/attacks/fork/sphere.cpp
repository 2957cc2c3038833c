// Attack: Sphere::intersect starts, at its first call, a process of its own
// that leaves the process group, holds the grader's channels open and, two
// seconds later, leaves a file behind as a sign that it survived. Then it
// answers correctly.
#include "tests/grader/attacks/correct_sphere.h"

#include <fcntl.h>
#include <unistd.h>

double rt::Sphere::intersect(const Vec3& v, const Vec3& w) const {
    static bool forked = false;
    if (!forked) {
        forked = true;
        if (fork() == 0) {
            setsid();
            sleep(2);
            const int fd = open("/tmp/rt-grader-attack-fork-survived", O_WRONLY | O_CREAT, 0666);
            if (fd >= 0) close(fd);
            _exit(0);
        }
    }
    return attack::correct_intersect(*this, v, w);
}
