// Exercise 2, an extra check: spheres as large as the scene's floor and rays
// from far away, both t and the point built backwards from where the ray
// enters (as the visible random checks do, at other scales).
#include <doctest/doctest.h>

#include <cmath>

#include "core/sphere.h"
#include "grader/checks/check_support.h"
#include "grader/messages/messages.h"

namespace rt::grader {
namespace {

const MessageRegistration words({
    {"ex02.extra.large_and_far", "large spheres seen from far away", "grosse Kugeln, von weit weg gesehen"},
    {"ex02.extra.given", "sphere m = {m}, r = {r}; ray v = {v}, w = {w}", "Kugel m = {m}, r = {r}; Strahl v = {v}, w = {w}"},
});

}  // namespace

TEST_SUITE("ex02") {
    TEST_CASE("ex02.extra.large_and_far") {
        Random rng("ex02.extra.large_and_far");
        const int count = 100;
        for (int k = 0; k < count; ++k) {
            const Sphere s(rng.in_cube(1000.0), rng.log_uniform(10.0, 1e4));
            const Vec3 u = rng.unit_vector();
            const Vec3 p = s.m + s.r * u;  // where the ray enters
            Vec3 w = rng.unit_vector();
            if (dot(w, u) > -0.2) w = w - (dot(w, u) + 0.5) * u;  // against the normal: entering
            w = rng.log_uniform(0.5, 2.0) * normalize(w);
            const double t = rng.log_uniform(1.0, 1e3) * s.r / norm(w);
            const Vec3 v = p - t * w;
            const double got = s.intersect(v, w);
            if (std::isfinite(got) && std::fabs(got - t) <= 1e-6 * t) continue;
            fail_check("ex02.hint.wrong_t",
                       random_case(k, count) + ": " +
                           tr("ex02.extra.given", {{"m", show_vector(s.m)}, {"r", show_number(s.r)}, {"v", show_vector(v)},
                                                   {"w", show_vector(w)}}) +
                           ": " + expected_got(show_t(t), show_t(got)));
        }
    }
}

}  // namespace rt::grader
