// What the checks of grader/checks/ share: reproducible random numbers,
// numbers and vectors written for people, and the way a check fails with a
// hint from the message catalogue.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/grid.h"
#include "core/mat3.h"
#include "core/scene.h"
#include "core/vec3.h"
#include "grader/messages/messages.h"

namespace rt::grader {

// ---- random numbers -----------------------------------------------------------
// The seed of the random checks (--seed; default 1). Every random check
// mixes it with its own name, so that each check sees other numbers.
std::uint64_t check_seed();
void set_check_seed(std::uint64_t seed);

// A small generator (SplitMix64) with our own conversion to doubles: the
// standard library's distributions differ between GCC, Clang and MSVC, ours
// give the same cases everywhere.
class Random {
public:
    explicit Random(std::string_view check_name);  // seeded from check_seed() and the name
    std::uint64_t next();
    double uniform(double low, double high);        // in [low, high)
    double log_uniform(double low, double high);    // spread evenly over the orders of magnitude
    Vec3 unit_vector();                             // uniform on the unit sphere
    Vec3 in_cube(double half_side);                 // uniform in [-h, h]^3
    // A unit vector whose angle with the unit vector `axis` has this cosine
    // (0: one across the axis), in a random direction round the axis.
    Vec3 at_angle(const Vec3& axis, double cosine);

private:
    std::uint64_t state_;
};

// A random map for the checks of sheet 11: a turn, a stretch by 0.3 to 3
// along each axis, and a shear by up to `shear` in two entries; far from
// singular.
Mat3 random_map(Random& rng, double shear);

// ---- writing values ---------------------------------------------------------------
std::string show_number(double x);  // "5", "2.5", "-3.25e-07", "inf", "nan"
std::string show_vector(const Vec3& a);
std::string show_matrix(const Mat3& A);  // its rows: "((1, 0, 0), (0, 2, 0), (0, 0, 1))"
std::string show_t(double t);       // "t = 5", or "rt::inf (no hit)"
// "expected X, got Y" in the current language.
std::string expected_got(const std::string& expected, const std::string& got);
// "random case 17 of 300, seed 1": lets a student run the same case again.
std::string random_case(int index, int count);

// ---- comparing --------------------------------------------------------------------
// |got - expected| <= tolerance * max(1, |expected|), and inf only equals inf.
bool close(double got, double expected, double tolerance = 1e-9);
bool close(const Vec3& got, const Vec3& expected, double tolerance = 1e-9);

// A ray parameter t as the intersect checks compare it: rt::inf only equals
// rt::inf, NaN equals nothing, and a finite t may be off by 1e-7 of `scale`,
// the size of the scene along the ray in units of t.
bool same_t(double got, double expected, double scale);

// Not close, but within what a calculation in float (7 digits) gets: the
// student computes in float somewhere (common.hint.float says so).
bool float_precision(double got, double expected, double tolerance = 1e-9);
bool float_precision(const Vec3& got, const Vec3& expected, double tolerance = 1e-9);

// ---- glass (sheet 12), computed here -------------------------------------------------
// Snell's law in vector form: -eta c + (eta cos_i - cos_t) n, or the zero
// vector under total internal reflection (the expected answer of exercise 22).
Vec3 judge_refracted(const Vec3& c, const Vec3& n, double eta);
// Fresnel's reflectance for unpolarised light, 1 under total internal
// reflection (the expected answer of exercise 23).
double judge_reflectance(double cos_i, double eta);

// ---- the work of a search (sheet 13) -----------------------------------------------
// The cell that holds p, computed here (the sheet's formula: floor of
// (p - box.lower) / cell_size per axis, kept in 0 .. n - 1, NaN in cell 0).
Cell judge_cell_of(const Grid& grid, const Vec3& p);

// SceneObject::intersect(v, w) of every object of the scene, in list order,
// asked of the worker in one call (the same answers as one call per object;
// grader/worker/proxy.cpp).
std::vector<double> all_intersections(const Scene& scene, const Vec3& v, const Vec3& w);
// The same for many rays (v, w) in one call: one list of t per ray.
std::vector<std::vector<double>> all_intersections(const Scene& scene, const std::vector<std::pair<Vec3, Vec3>>& rays);

// grid_nearest for many rays (v, w) of one scene in one call: for each ray
// the object's place (-1: nothing), its t and the intersect calls made.
struct GridAnswer {
    int place = -1;
    double t = inf;
    std::uint64_t calls = 0;
};
std::vector<GridAnswer> grid_nearest_for_rays(const Grid& grid, const Scene& scene,
                                              const std::vector<std::pair<Vec3, Vec3>>& rays);

// How many intersect calls the worker's grid_nearest made during the last
// call of it, as the core counted them there (set by the judge's stand-in,
// grader/worker/proxy.cpp).
std::uint64_t last_grid_intersect_calls();
void set_last_grid_intersect_calls(std::uint64_t calls);

// ---- failing ------------------------------------------------------------------------
// Ends the running check: `hint` is a catalogue key ("ex02.hint.far_root"),
// `details` says (in the current language) what was given, expected and got.
[[noreturn]] void fail_check(std::string_view hint, const std::string& details);

struct RecordedFailure {
    std::string hint;
    std::string details;
};
// The failure fail_check recorded in the running check, if any (and forgets it).
std::optional<RecordedFailure> take_failure();

}  // namespace rt::grader
