// The numerical stress suite (library rt_stress): seeded random rays in the
// situations where the tutorial's formulas fail, each answer compared with
// an exact oracle (oracle.h). Used by tests/numerics (few trials, seconds),
// by the bench program numerics-bench (1e6 trials per case, CSV), and meant
// for `grader --robustness`, which runs it on a student's functions:
//
//     rt::stress::Kernels mine = rt::stress::linked_kernels("your code");
//     rt::stress::Report report = rt::stress::run_kernel_cases(mine, {});
//     rt::stress::Report scenes = rt::stress::run_scene_cases("your code", {});
//     std::cout << rt::stress::explain(report) << rt::stress::explain(scenes);
//
// run_kernel_cases calls the functions it is given (any implementation, any
// precision); run_scene_cases renders through whatever implementation of
// the exercise contract is linked into the program (shader, shadow test,
// mirror rays). Nothing here links reference/ or student/ itself.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "core/box.h"
#include "core/plane.h"
#include "core/sphere.h"
#include "core/vec3.h"

namespace rt::stress {

using SphereKernel = std::function<double(const Sphere&, const Vec3& v, const Vec3& w)>;
using PlaneKernel = std::function<double(const Plane&, const Vec3& v, const Vec3& w)>;
using BoxKernel = std::function<double(const Box&, const Vec3& v, const Vec3& w)>;
using BoxNormalKernel = std::function<Vec3(const Box&, const Vec3& p)>;

// The functions under test. An empty function skips its cases.
struct Kernels {
    std::string name;  // e.g. "naive double", "robust float", "your code"
    int digits = 53;   // significand bits the kernels compute in: 24 float, 53 double, 64 long double;
                       // the inputs are rounded to it, and errors are counted in its ulps
    SphereKernel sphere;
    PlaneKernel plane;
    BoxKernel box;
    BoxNormalKernel box_normal;
};

// Sphere::intersect, Plane::intersect, Box::intersect and Box::get_normal as
// linked into this program (the reference's, or the student's in the grader).
Kernels linked_kernels(const std::string& name);
// The tutorial's formulas and the reference's robust ones, in float (digits
// 24), double (53) or long double (64) (grader/robustness/stress/*_kernels.h).

struct Options {
    long long trials = 20000;  // per case
    std::uint64_t seed = 1;    // every case draws from its own generator seeded by this
    bool timing = false;       // also measure the time per call (the bench does)
};

// The measured figures of one case; -1 where a figure does not apply.
struct CaseResult {
    std::string name;
    std::string what;       // the situation, one line
    std::string criterion;  // what passing means, one line
    long long trials = 0, skipped = 0;
    long long hits = 0;                   // hits according to the oracle
    long long misclassified = -1;         // hit/miss differs from the oracle
    long long misclassified_outside = -1; // ... for rays farther from the hit/miss boundary than rounding can blur
    double ulp_max = -1, ulp_median = -1, ulp_p99 = -1;  // |t - t_oracle| in ulps of t, over common hits
    double ulp_max_clear = -1;            // the same over hits at an incidence |cos| >= 0.1 (well conditioned)
    long long wrong_normals = -1, wrong_normals_outside = -1;  // box face differs from the oracle's entry face
    long long nan_results = 0;            // NaN returned by a kernel, or NaN pixels
    long long lit = -1, false_shadows = -1;       // points the light reaches (oracle) / that came out dark
    long long shadowed = -1, false_lights = -1;   // points in shadow (oracle) / that came out lit
    long long spawned = -1, reintersections = -1; // mirror rays / that met the surface they left
    long long bad_frames = -1;            // cameras whose frame is not orthonormal to 1e-12
    double ns_per_test = -1;              // time per call (Options::timing)
    double slowdown = -1;                 // NaN/Inf inputs: time ratio to ordinary inputs
    bool passed = true;
    std::string why;                      // for a failed case: where and why, for people
};

struct Report {
    std::string kernels;  // Kernels::name, or the implementation's name
    std::uint64_t seed = 0;
    std::vector<CaseResult> cases;
    bool all_passed() const;
};

// The kernel cases: intersect functions against the oracle.
Report run_kernel_cases(const Kernels& kernels, const Options& options);
// The scene cases: shadows, mirrors and scenes through the linked shader.
Report run_scene_cases(const std::string& name, const Options& options);

// Time per call of several kernel sets on the inputs of every kernel case,
// measured side by side: the sets take turns, `rounds` times, and the median
// of each is kept (ns_per_test[set] for each case, in the order given).
struct CaseTiming {
    std::string name;
    std::vector<double> ns_per_test;
};
std::vector<CaseTiming> time_kernel_cases(const std::vector<Kernels>& sets, const Options& options, int rounds = 11);

// The report for people: per case the situation, the figures, the criterion,
// passed or not, and for a failure where and why (a lesson, not a verdict).
std::string explain(const Report& report);

// One CSV line per case (bench/numerics/results/).
void write_csv_header(std::ostream& out);
void write_csv(std::ostream& out, const Report& report, const std::string& machine_tag);

// The type the oracle computes in ("__float128" or "long double"), and
// whether it is wider than double on this platform (else no case can run).
const char* oracle_type();
bool oracle_available();

}  // namespace rt::stress
