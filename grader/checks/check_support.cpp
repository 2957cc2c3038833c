#include "grader/checks/check_support.h"

#include "grader/worker/link.h"
#include "grader/worker/wire.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <sstream>

namespace rt::grader {

namespace {
std::uint64_t seed_in_force = 1;
std::optional<RecordedFailure> last_failure;
}  // namespace

std::uint64_t check_seed() { return seed_in_force; }
void set_check_seed(std::uint64_t seed) { seed_in_force = seed; }

Random::Random(std::string_view check_name) : state_(check_seed() * 0x9e3779b97f4a7c15ULL) {
    for (char c : check_name) state_ = (state_ ^ std::uint8_t(c)) * 0x100000001b3ULL;  // FNV-1a step
}

std::uint64_t Random::next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double Random::uniform(double low, double high) {
    const double unit = double(next() >> 11) * 0x1.0p-53;  // 53 random bits in [0, 1)
    return low + (high - low) * unit;
}

double Random::log_uniform(double low, double high) {
    return std::exp(uniform(std::log(low), std::log(high)));
}

Vec3 Random::unit_vector() {
    for (;;) {  // rejection sampling: a point in the unit ball, projected onto the sphere
        const Vec3 p = in_cube(1.0);
        const double length = norm(p);
        if (length > 1e-3 && length <= 1.0) return p / length;
    }
}

Vec3 Random::at_angle(const Vec3& axis, double cosine) {
    Vec3 side;
    do {
        const Vec3 e = unit_vector();
        side = e - dot(e, axis) * axis;
    } while (norm(side) < 1e-3);
    return cosine * axis + std::sqrt(1.0 - cosine * cosine) * normalize(side);
}

Vec3 Random::in_cube(double half_side) {
    const double x = uniform(-half_side, half_side);
    const double y = uniform(-half_side, half_side);
    const double z = uniform(-half_side, half_side);
    return {x, y, z};
}

Mat3 random_map(Random& rng, double shear) {
    const Mat3 turn = Mat3::rotation(rng.unit_vector(), rng.uniform(0.0, 2.0 * pi));
    const Mat3 stretch = Mat3::scaling(rng.log_uniform(0.3, 3.0), rng.log_uniform(0.3, 3.0), rng.log_uniform(0.3, 3.0));
    Mat3 sheared;
    sheared(0, 1) = rng.uniform(-shear, shear), sheared(1, 2) = rng.uniform(-shear, shear);
    return turn * stretch * sheared;
}

std::string show_number(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    if (x == 0.0) return "0";  // also -0: the sign of zero means nothing to a student
    char text[40];
    std::snprintf(text, sizeof text, "%.10g", x);
    return text;
}

std::string show_vector(const Vec3& a) {
    std::string text = "(";
    text.append(show_number(a.x)).append(", ").append(show_number(a.y)).append(", ").append(show_number(a.z));
    return text.append(")");
}

std::string show_matrix(const Mat3& A) {
    std::string text = "(";
    for (int i = 0; i < 3; ++i) {
        if (i > 0) text += ", ";
        text += show_vector(A.row[i]);
    }
    return text + ")";
}

std::string show_t(double t) {
    if (t == inf) return tr("common.no_hit");
    return "t = " + show_number(t);
}

std::string expected_got(const std::string& expected, const std::string& got) {
    return tr("common.expected_got", {{"expected", expected}, {"got", got}});
}

std::string random_case(int index, int count) {
    return tr("common.random_case",
              {{"index", std::to_string(index + 1)}, {"count", std::to_string(count)}, {"seed", std::to_string(check_seed())}});
}

bool float_precision(double got, double expected, double tolerance) {
    if (!std::isfinite(got) || !std::isfinite(expected) || close(got, expected, tolerance)) return false;
    return std::fabs(got - expected) <= 2e-6 * std::max(1.0, std::fabs(expected));
}

bool float_precision(const Vec3& got, const Vec3& expected, double tolerance) {
    if (close(got, expected, tolerance)) return false;
    auto within = [&](double g, double e) { return close(g, e, tolerance) || float_precision(g, e, tolerance); };
    return within(got.x, expected.x) && within(got.y, expected.y) && within(got.z, expected.z);
}

bool close(double got, double expected, double tolerance) {
    if (std::isinf(expected) || std::isinf(got)) return got == expected;
    return std::fabs(got - expected) <= tolerance * std::max(1.0, std::fabs(expected));
}

bool same_t(double got, double expected, double scale) {
    if (expected == inf || !std::isfinite(got)) return got == expected;
    return std::fabs(got - expected) <= 1e-7 * scale;
}

bool close(const Vec3& got, const Vec3& expected, double tolerance) {
    return close(got.x, expected.x, tolerance) && close(got.y, expected.y, tolerance) &&
           close(got.z, expected.z, tolerance);
}

void fail_check(std::string_view hint, const std::string& details) {
    last_failure = RecordedFailure{std::string(hint), details};
    FAIL(details);     // throws: doctest ends the check here
    std::abort();      // not reached (FAIL outside a running check would be a bug)
}

std::optional<RecordedFailure> take_failure() {
    std::optional<RecordedFailure> failure;
    failure.swap(last_failure);
    return failure;
}

namespace {
std::uint64_t grid_intersect_calls = 0;
}  // namespace

std::uint64_t last_grid_intersect_calls() { return grid_intersect_calls; }
void set_last_grid_intersect_calls(std::uint64_t calls) { grid_intersect_calls = calls; }

std::vector<std::vector<double>> all_intersections(const Scene& scene, const std::vector<std::pair<Vec3, Vec3>>& rays) {
    wire::Writer out;
    out.scene(scene);
    out.u32(std::uint32_t(rays.size()));
    for (const auto& [v, w] : rays) out.vec(v), out.vec(w);
    const std::string value = WorkerLink::get().call(wire::Function::intersect_all, out.bytes(),
                                                     2 * sizeof(std::uint32_t) + rays.size() * scene.objects.size() * sizeof(double));
    wire::Reader in(value);
    if (in.u32() != rays.size() || in.u32() != scene.objects.size()) throw wire::WireError("intersect_all: not one t per object and ray");
    std::vector<std::vector<double>> t(rays.size(), std::vector<double>(scene.objects.size()));
    for (std::vector<double>& ray : t)
        for (double& x : ray) x = in.f64();
    in.expect_end();
    return t;
}

std::vector<double> all_intersections(const Scene& scene, const Vec3& v, const Vec3& w) {
    return all_intersections(scene, std::vector<std::pair<Vec3, Vec3>>{{v, w}}).front();
}

std::vector<GridAnswer> grid_nearest_for_rays(const Grid& grid, const Scene& scene,
                                              const std::vector<std::pair<Vec3, Vec3>>& rays) {
    wire::Writer out;
    out.grid(grid);
    out.scene(scene);
    out.u32(std::uint32_t(rays.size()));
    for (const auto& [v, w] : rays) out.vec(v), out.vec(w);
    const std::size_t each = sizeof(std::int32_t) + sizeof(double) + sizeof(std::uint64_t);
    const std::string value = WorkerLink::get().call(wire::Function::grid_nearest_rays, out.bytes(),
                                                     sizeof(std::uint32_t) + rays.size() * each);
    wire::Reader in(value);
    if (in.u32() != rays.size()) throw wire::WireError("grid_nearest: not one answer per ray");
    std::vector<GridAnswer> answers(rays.size());
    for (GridAnswer& a : answers) {
        a.place = in.i32(), a.t = in.f64(), a.calls = in.u64();
        if (a.place >= 0 && std::size_t(a.place) >= scene.objects.size()) a.place = -1;
    }
    in.expect_end();
    return answers;
}

Cell judge_cell_of(const Grid& grid, const Vec3& p) {
    const int n[3] = {grid.nx, grid.ny, grid.nz};
    int c[3];
    for (int a = 0; a < 3; ++a) {
        const double cells = std::floor((p[a] - grid.box.lower[a]) / grid.cell_size[a]);
        c[a] = !(cells >= 0.0) ? 0 : (!(cells < double(n[a])) ? n[a] - 1 : int(cells));
    }
    return {c[0], c[1], c[2]};
}

Vec3 judge_refracted(const Vec3& c, const Vec3& n, double eta) {
    const double cos_i = dot(n, c);
    const double sin2_t = eta * eta * (1.0 - cos_i * cos_i);
    if (sin2_t > 1.0) return {0.0, 0.0, 0.0};
    return -eta * c + (eta * cos_i - std::sqrt(1.0 - sin2_t)) * n;
}

double judge_reflectance(double cos_i, double eta) {
    const double sin2_t = eta * eta * (1.0 - cos_i * cos_i);
    if (!(sin2_t < 1.0)) return 1.0;
    const double cos_t = std::sqrt(1.0 - sin2_t);
    const double r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const double r_p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return 0.5 * (r_s * r_s + r_p * r_p);
}

}  // namespace rt::grader
