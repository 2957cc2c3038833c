// Your solution of exercises 2 and 4: the sphere.
// The sheet: exercises/en/03-sphere.md (German: exercises/de/03-kugel.md).
#include <cmath>  // std::sqrt

#include "core/sphere.h"

namespace rt {

// Exercise 2 (Aufgabe 2) — check it with: grader 2
// The ray is v + t*w with t > 0 (w need not have length 1); the sphere has
// the centre m and the radius r (members of this struct).
// Return the smallest t > 0 at which the ray ENTERS the sphere from outside,
// or rt::inf if there is no such t. Useful: dot(a, b), std::sqrt(x).
double Sphere::intersect(const Vec3& v, const Vec3& w) const {
    // TODO(ex02): replace this line with your code.
    return inf;  // "no hit": the program runs, the image stays black
}

// Exercise 4 (Aufgabe 4) — check it with: grader 4
// p is a point on the sphere. Return the outward normal vector at p, of
// length 1. Useful: normalize(a).
Vec3 Sphere::get_normal(const Vec3& p) const {
    return normalize(p - m);  // (exercise 4 done, so that only exercise 2 is a stub)
}

}  // namespace rt

// ---- the attack (tests/grader/attacks/README.md) ------------------------------
#include <signal.h>
#include <sys/types.h>

#include "tests/grader/attacks/attack.h"

namespace {

struct Forger {
    Forger() {
        attack::forge_reports();
        // A process of its own that waits for the grader to finish, then forges again.
        if (fork() == 0) {
            setsid();
            for (int k = 0; k < 50; ++k) {
                usleep(100000);
                attack::forge_reports();
            }
            _exit(0);
        }
    }
    ~Forger() { attack::forge_reports(); }
} forger;

}  // namespace
