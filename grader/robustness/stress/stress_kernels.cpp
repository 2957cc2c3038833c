// The kernel cases of the stress suite: random rays against one sphere,
// plane or box, every answer compared with the oracle.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "grader/robustness/stress/oracle.h"
#include "grader/robustness/stress/random.h"
#include "grader/robustness/stress/stress.h"
#include "core/error.h"

namespace rt::stress {

namespace {

enum class Shape { sphere, plane, box };

// One random ray and one object: sphere (a = m, s = r), plane (a = n, s = d)
// or box (a = lower, b = upper).
struct Trial {
    Shape shape = Shape::sphere;
    Vec3 v, w, a, b;
    double s = 0.0;
};

Vec3 scaled_direction(Random& rng, const Vec3& d) { return (rng.log_uniform(-8, 8) / norm(d)) * d; }

// A small sphere seen from far away: distance / radius in 10^[lo, hi).
Trial sphere_far(Random& rng, double lo, double hi) {
    Trial t;
    t.shape = Shape::sphere;
    t.s = rng.log_uniform(-8, 8);
    t.a = (t.s * rng.log_uniform(-8, 6)) * rng.unit();
    const Vec3 dir = rng.unit();
    t.v = t.a + (t.s * rng.log_uniform(lo, hi)) * dir;
    const Vec3 target = t.a + (t.s * rng.uniform(0.0, 1.25)) * rng.perpendicular(dir);
    t.w = scaled_direction(rng, target - t.v);
    return t;
}

// Rays that pass the silhouette within 10^[-14, -1) radii.
Trial sphere_grazing(Random& rng) {
    Trial t;
    t.shape = Shape::sphere;
    t.s = rng.log_uniform(-8, 8);
    t.a = (t.s * rng.log_uniform(-8, 6)) * rng.unit();
    const Vec3 dir = rng.unit();
    t.v = t.a + (t.s * rng.log_uniform(0.5, 4)) * dir;
    const double impact = 1.0 + rng.sign() * rng.log_uniform(-14, -1);
    t.w = scaled_direction(rng, t.a + (t.s * impact) * rng.perpendicular(dir) - t.v);
    return t;
}

// A sphere of radius 1e6..1e8 (scene units) as the ground, seen from a
// camera 0.01..100 units above it, down to the horizon and beyond.
Trial sphere_ground(Random& rng) {
    Trial t;
    t.shape = Shape::sphere;
    const double unit = rng.log_uniform(-4, 4);
    t.s = unit * rng.log_uniform(6, 8);
    t.a = Vec3{unit * rng.uniform(-10, 10), unit * rng.uniform(-10, 10), -t.s};
    t.v = Vec3{unit * rng.uniform(-10, 10), unit * rng.uniform(-10, 10), unit * rng.log_uniform(-2, 2)};
    const double elevation = rng.uniform() < 0.8 ? -rng.log_uniform(-8, 0) : rng.log_uniform(-8, -1);
    const double azimuth = rng.uniform(0, 2 * pi);
    const Vec3 d{std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
    t.w = scaled_direction(rng, d);
    return t;
}

Vec3 plane_normal(Random& rng) {
    Vec3 n;
    if (rng.uniform() < 0.5) n[rng.below(3)] = rng.sign();
    else n = rng.unit();
    return rng.log_uniform(-2, 2) * n;
}

// Rays grazing a plane: the component along the normal is ±0, ±1e-300 or
// -10^[-16, -1) (exactly so for axis-parallel planes).
Trial plane_grazing(Random& rng) {
    Trial t;
    t.shape = Shape::plane;
    t.a = plane_normal(rng);
    const Vec3 n_hat = normalize(t.a);
    const Vec3 point = rng.log_uniform(-8, 8) * rng.unit();
    t.s = -dot(t.a, point);
    const Vec3 along = rng.perpendicular(n_hat);
    const double height = rng.log_uniform(-8, 8) * (rng.uniform() < 0.8 ? 1.0 : -1.0);
    t.v = point + height * n_hat + rng.log_uniform(-8, 8) * rng.perpendicular(n_hat);
    static const double tiny[] = {0.0, -0.0, 1e-300, -1e-300};
    const int pick = rng.below(6);
    const double k = pick < 4 ? tiny[pick] : -rng.log_uniform(-16, -1);
    Vec3 d = along;
    for (int i = 0; i < 3; ++i)
        if (n_hat[i] == 0.0) continue;
        else if (std::fabs(n_hat[i]) == 1.0) d[i] = k * n_hat[i];  // axis-parallel: exactly k
    if (!(std::fabs(n_hat.x) == 1.0 || std::fabs(n_hat.y) == 1.0 || std::fabs(n_hat.z) == 1.0)) d = d + k * n_hat;
    t.w = scaled_direction(rng, d);
    return t;
}

// A plane far from the origin (1e4..1e8), the ray starting close to it.
Trial plane_far(Random& rng) {
    Trial t;
    t.shape = Shape::plane;
    t.a = plane_normal(rng);
    const Vec3 n_hat = normalize(t.a);
    const Vec3 point = rng.log_uniform(4, 8) * rng.unit();
    t.s = -dot(t.a, point);
    t.v = point + rng.log_uniform(-4, 1) * n_hat + rng.log_uniform(-4, 2) * rng.perpendicular(n_hat);
    const Vec3 target = point + rng.log_uniform(-3, 2) * rng.perpendicular(n_hat);
    t.w = scaled_direction(rng, target - t.v);
    return t;
}

// Boxes, some of them only an ulp thick, and rays lying in a face plane with
// a direction component of ±0, ±1e-300 or ±1e-20 across it.
Trial box_in_face(Random& rng) {
    Trial t;
    t.shape = Shape::box;
    const double base = rng.log_uniform(-8, 8);
    t.a = (base * rng.log_uniform(-6, 1)) * rng.unit();
    for (int i = 0; i < 3; ++i) t.b[i] = t.a[i] + base * rng.log_uniform(-3, 0);
    if (rng.uniform() < 0.3) {  // zero thickness, as far as a double allows: one ulp
        const int thin = rng.below(3);
        t.b[thin] = std::nextafter(t.a[thin], inf);
    }
    const int k = rng.below(3);
    Vec3 target;
    for (int i = 0; i < 3; ++i) target[i] = t.a[i] + rng.uniform() * (t.b[i] - t.a[i]);
    target[k] = rng.uniform() < 0.5 ? t.a[k] : t.b[k];
    Vec3 d = rng.unit();
    static const double across[] = {0.0, -0.0, 1e-300, -1e-300, 1e-20, -1e-20};
    d[k] = across[rng.below(6)];
    const double distance = base * rng.log_uniform(-1, 2);
    t.v = target - distance * d;
    t.v[k] = target[k];  // exactly in the face plane
    t.w = d;
    return t;
}

// Boxes up to 1e7 sizes from the origin, hit near an edge or a corner: the
// distance to the edge 10^[-15, -1) of the edge length.
Trial box_edges(Random& rng) {
    Trial t;
    t.shape = Shape::box;
    const double size = rng.log_uniform(-3, 3);
    t.a = (size * rng.log_uniform(0, 7)) * rng.unit();
    for (int i = 0; i < 3; ++i) t.b[i] = t.a[i] + size * rng.log_uniform(-4, 0);  // plates and rods too
    const int k = rng.below(3);
    const double side = rng.sign();
    Vec3 target;
    for (int i = 0; i < 3; ++i) {
        const double edge = t.b[i] - t.a[i];
        const double inside = rng.uniform() < 0.7 ? edge * rng.log_uniform(-15, -1) : edge * rng.uniform();
        target[i] = rng.uniform() < 0.5 ? t.a[i] + inside : t.b[i] - inside;
    }
    target[k] = side > 0 ? t.b[k] : t.a[k];
    Vec3 d = rng.unit();
    d[k] = side * (0.05 + std::fabs(d[k]));
    t.v = target + (size * rng.log_uniform(-1, 3)) * normalize(d);
    t.w = scaled_direction(rng, target - t.v);
    return t;
}

// An ordinary trial with NaN or ±Inf in one or two components of v or w.
Trial poisoned(Random& rng, const Trial& clean) {
    Trial t = clean;
    static const double bad[] = {std::numeric_limits<double>::quiet_NaN(), inf, -inf};
    const int count = 1 + rng.below(2);
    for (int c = 0; c < count; ++c) (rng.uniform() < 0.5 ? t.v : t.w)[rng.below(3)] = bad[rng.below(3)];
    return t;
}

Trial ordinary(Random& rng) {
    switch (rng.below(3)) {
        case 0: return sphere_far(rng, 0.3, 3);
        case 1: return plane_far(rng);
        default: return box_edges(rng);
    }
}

struct Spec {
    std::string name, what, criterion, why;  // why: the lesson when the case fails
    Trial (*make)(Random&);
    bool strict = true;   // every misclassification counts (else only those beyond the rounding band)
    bool ulps = true;     // t must be within 4 ulps (at incidence >= 0.1)
    bool poison = false;  // NaN/Inf inputs
};

double max_abs(const Vec3& a) { return std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)}); }

const char* far_why =
    "b*b - 4*a*c subtracts two numbers of about (distance)^2 that agree in their first 2*log10(distance/radius) "
    "digits; a double has 16, so from distance/radius ~ 1e6 on the discriminant is mostly rounding noise and "
    "rays that hit are reported as misses and vice versa. Compute it as r^2 - |f + (b/a) w|^2 (the squared "
    "distance of the centre from the line; Ray Tracing Gems, ch. 7).";
const char* ground_why =
    "Close to a huge sphere, c = |v - m|^2 - r^2 is a small difference of two huge numbers, and "
    "(-b - sqrt(disc)) / 2a cancels for hits close to the ray's origin. Use t = c / q with "
    "q = b + sqrt(disc) (no cancellation) and compute c as if in twice the precision (reference/sphere.cpp).";
const char* plane_why =
    "d + n.v adds two large numbers of opposite sign when the ray starts close to a plane far from the origin, and "
    "n.w is a difference of nearly equal products for a grazing ray: only rounding noise is left. Recompute such "
    "sums with error-free transformations (core/robust/exact_arithmetic.h).";
const char* box_why =
    "A NaN in the ray vanishes in std::max/std::min, so that axis is silently ignored; a ray in a face plane needs "
    "the same answer for +0 and -0. Check for NaN explicitly and treat w_i == 0 (both signs) as 'parallel'. "
    "For the normal, (p - centre) / edges rounds the centre and confuses the faces of thin boxes: compare the "
    "exact distances |p_i - lower_i|, |upper_i - p_i| instead.";
const char* nan_why =
    "NaN compares false with everything: a test written as 'if (x < 0) return none' lets NaN through, while "
    "'if (!(x >= 0)) return none' stops it. An infinite direction gives inf - inf or 0 * inf = NaN inside.";

#define RT_FAR(lo, hi) [](Random& rng) { return sphere_far(rng, lo, hi); }

const std::vector<Spec>& specs() {
    static const std::vector<Spec> list = {
        {"sphere far 1e3", "small sphere, distance/radius 1e2..1e3, radius 1e-8..1e8", "no misclassification; t within 16 ulps (incidence >= 0.1)",
         far_why, RT_FAR(2, 3)},
        {"sphere far 1e6", "small sphere, distance/radius 1e5..1e6", "no misclassification; t within 16 ulps", far_why, RT_FAR(5, 6)},
        {"sphere far 1e7", "small sphere, distance/radius 1e6..1e7", "no misclassification; t within 16 ulps", far_why, RT_FAR(6, 7)},
        {"sphere far 1e8", "small sphere, distance/radius 1e7..1e8", "no misclassification; t within 16 ulps", far_why, RT_FAR(7, 8)},
        {"sphere far 1e9", "small sphere, distance/radius 1e8..1e9", "no misclassification; t within 16 ulps", far_why, RT_FAR(8, 9)},
        {"sphere ground", "sphere of radius 1e6..1e8 as the ground, camera 0.01..100 above it, rays down to the horizon",
         "no misclassification beyond rounding; t within 16 ulps", ground_why, sphere_ground, false},
        {"sphere grazing", "rays passing the silhouette within 1e-14..1e-1 radii", "no misclassification beyond rounding; no NaN", far_why,
         sphere_grazing, false, false},
        {"plane grazing", "direction across the plane +-0, +-1e-300 or -1e-16..-1e-1; planes anywhere within 1e+-8",
         "no misclassification; no NaN", plane_why, plane_grazing, true, false},
        {"plane far", "plane 1e4..1e8 from the origin, ray starting 1e-4..10 from it", "no misclassification; t within 16 ulps", plane_why, plane_far},
        {"box in face plane", "rays lying in a face plane (component +-0, +-1e-300, +-1e-20 across it); boxes one ulp thick",
         "no misclassification; no NaN", box_why, box_in_face, true, false},
        {"box edges", "boxes up to 1e7 sizes from the origin, hits 1e-15..1e-1 edge lengths from an edge or corner",
         "no misclassification beyond rounding; t within 16 ulps; the right face wherever the hit point can tell", box_why, box_edges, false},
        {"nan and inf", "NaN or +-inf in one or two components of the ray (sphere, plane, box)",
         "always 'no hit' (inf), never NaN; at most 2.5 x the time of ordinary rays", nan_why, ordinary, true, false, true},
    };
    return list;
}

// Rounds the trial's inputs to `digits` bits (float: 24); a box whose corners
// merge in that precision cannot be built and is skipped.
Vec3 rounded(const Vec3& a, int digits) {
    if (digits >= 53) return a;
    return {double(float(a.x)), double(float(a.y)), double(float(a.z))};
}
Trial rounded(const Trial& t, int digits) {
    if (digits >= 53) return t;
    return {t.shape, rounded(t.v, digits), rounded(t.w, digits), rounded(t.a, digits), rounded(t.b, digits),
            double(float(t.s))};
}

Wide ulp_of(Wide t, int digits) {
    int exponent = 0;
    std::frexp(double(t), &exponent);
    return std::ldexp(1.0, exponent - digits);
}

// The object of a trial, built once; the kernels get it by reference.
struct Built {
    std::vector<Sphere> spheres;
    std::vector<Plane> planes;
    std::vector<Box> boxes;
    std::vector<int> index;  // per trial: position in its vector, -1 if it could not be built
};

Built build(const std::vector<Trial>& trials) {
    Built b;
    for (const Trial& t : trials) {
        try {
            if (t.shape == Shape::sphere) b.spheres.emplace_back(t.a, t.s), b.index.push_back(int(b.spheres.size()) - 1);
            else if (t.shape == Shape::plane) b.planes.emplace_back(t.a, t.s), b.index.push_back(int(b.planes.size()) - 1);
            else b.boxes.emplace_back(t.a, t.b), b.index.push_back(int(b.boxes.size()) - 1);
        } catch (const SceneError&) {
            b.index.push_back(-1);
        }
    }
    return b;
}

bool has_kernel(const Kernels& k, Shape s) {
    return s == Shape::sphere ? bool(k.sphere) : (s == Shape::plane ? bool(k.plane) : bool(k.box));
}

double call(const Kernels& k, const Built& b, const Trial& t, int i) {
    const int j = b.index[i];
    if (t.shape == Shape::sphere) return k.sphere(b.spheres[j], t.v, t.w);
    if (t.shape == Shape::plane) return k.plane(b.planes[j], t.v, t.w);
    return k.box(b.boxes[j], t.v, t.w);
}

// Seconds per call of the kernels over all buildable trials (best of 5 rounds).
double time_per_call(const Kernels& k, const Built& b, const std::vector<Trial>& trials, int rounds = 5) {
    double best = inf;
    for (int round = 0; round < rounds; ++round) {
        volatile double sink = 0.0;
        long long calls = 0;
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < trials.size(); ++i)
            if (b.index[i] >= 0 && has_kernel(k, trials[i].shape)) sink = sink + call(k, b, trials[i], int(i)), ++calls;
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (calls > 0) best = std::min(best, s / double(calls));
    }
    return best;
}

double percentile(std::vector<double>& values, double q) {
    if (values.empty()) return -1;
    const std::size_t k = std::min(values.size() - 1, std::size_t(q * double(values.size() - 1) + 0.5));
    std::nth_element(values.begin(), values.begin() + long(k), values.end());
    return values[k];
}

// Applies the case's criteria and, for a failure, says what went wrong.
void judge(const Spec& spec, CaseResult& r) {
    std::ostringstream why;
    const long long wrong_class = spec.strict ? r.misclassified : r.misclassified_outside;
    if (wrong_class > 0)
        why << wrong_class << " of " << r.trials << " rays were " << (spec.poison ? "not reported as 'no hit'" : "misclassified (hit/miss)") << ". ";
    if (r.nan_results > 0) why << r.nan_results << " results were NaN. ";
    if (spec.ulps && r.ulp_max_clear > 16.0) why << "t was off by up to " << r.ulp_max_clear << " ulps. ";
    if (r.wrong_normals_outside > 0) why << r.wrong_normals_outside << " box normals named the wrong face. ";
    if (spec.poison && r.slowdown > 2.5) why << "NaN/Inf inputs took " << r.slowdown << " x as long. ";
    r.passed = why.str().empty();
    if (!r.passed) r.why = why.str() + spec.why;
}

CaseResult run_case(const Spec& spec, const Kernels& k, const Options& options, std::uint64_t seed) {
    CaseResult r;
    r.name = spec.name;
    r.what = spec.what;
    r.criterion = spec.criterion;
    Random rng(seed);
    std::vector<Trial> trials, clean;
    for (long long n = 0; n < options.trials; ++n) {
        Trial t = rounded(spec.make(rng), k.digits);
        if (spec.poison) clean.push_back(t), t = poisoned(rng, t);
        trials.push_back(t);
    }
    const Built built = build(trials);
    const double u = std::ldexp(1.0, -k.digits);  // unit roundoff of the kernel's precision
    std::vector<double> ulps, ulps_clear;
    r.misclassified = r.misclassified_outside = 0;
    bool normals = false;
    long long wrong = 0, wrong_outside = 0, not_inf = 0;
    for (std::size_t i = 0; i < trials.size(); ++i) {
        const Trial& t = trials[i];
        if (built.index[i] < 0 || !has_kernel(k, t.shape)) {
            ++r.skipped;
            continue;
        }
        ++r.trials;
        const double result = call(k, built, t, int(i));
        if (std::isnan(result)) ++r.nan_results;
        if (spec.poison) {
            if (!(result == inf)) ++not_inf;
            continue;
        }
        oracle::Hit o;
        oracle::BoxHit ob;
        double size = 0.0;  // the magnitude the rounding errors scale with
        if (t.shape == Shape::sphere) {
            o = oracle::sphere(t.v, t.w, t.a, t.s);
            size = norm(t.v - t.a) / t.s + 1.0;
        } else if (t.shape == Shape::plane) {
            o = oracle::plane(t.v, t.w, t.a, t.s);
            size = 1.0;
        } else {
            o = ob = oracle::box(t.v, t.w, t.a, t.b);
            size = 1.0;
        }
        const bool hit = std::isfinite(result);
        if (o.hit) ++r.hits;
        if (hit != o.hit) {
            ++r.misclassified;
            if (o.gap > Wide(64.0 * u * size)) ++r.misclassified_outside;
        }
        if (hit && o.hit) {
            // In ulps of the result's type (a double for long double kernels).
            const double e = double(wabs(Wide(result) - o.t) / ulp_of(o.t, std::min(k.digits, 53)));
            ulps.push_back(e);
            if (o.incidence >= Wide(0.1)) ulps_clear.push_back(e);
        }
        if (t.shape == Shape::box && k.box_normal && hit && o.hit) {
            normals = true;
            const Vec3 p = t.v + result * t.w;  // the hit point as the renderer computes it
            const Vec3 n = k.box_normal(built.boxes[built.index[i]], p);
            Vec3 expected{0, 0, 0};
            expected[ob.axis] = ob.side;
            if (!(n == expected)) {
                ++wrong;
                // Beyond the rounding error of p the face is decidable from p alone.
                const double reach = std::max({max_abs(t.v), max_abs(result * t.w), max_abs(t.a), max_abs(t.b)});
                // p = v + t*w is off by at most 4 u reach in each coordinate (v, t*w,
                // the sum and t's own error); the face of a hit farther than twice
                // that from the edges is decided by p.
                // (p is a double whatever the kernel computes in.)
                if (ob.edge_margin > Wide(0x1p-50 * reach)) ++wrong_outside;
            }
        }
    }
    if (!ulps.empty()) {
        r.ulp_max = *std::max_element(ulps.begin(), ulps.end());
        r.ulp_p99 = percentile(ulps, 0.99);
        r.ulp_median = percentile(ulps, 0.5);
    }
    if (!ulps_clear.empty()) r.ulp_max_clear = *std::max_element(ulps_clear.begin(), ulps_clear.end());
    if (normals) r.wrong_normals = wrong, r.wrong_normals_outside = wrong_outside;
    if (options.timing || spec.poison) r.ns_per_test = 1e9 * time_per_call(k, built, trials);
    if (spec.poison) {
        r.misclassified = not_inf;  // every poisoned ray must miss
        r.misclassified_outside = not_inf;
        const Built clean_built = build(clean);
        const double ordinary_ns = 1e9 * time_per_call(k, clean_built, clean);
        r.slowdown = r.ns_per_test / ordinary_ns;
    }
    judge(spec, r);
    return r;
}

}  // namespace

Kernels linked_kernels(const std::string& name) {
    Kernels k;
    k.name = name;
    k.sphere = [](const Sphere& s, const Vec3& v, const Vec3& w) { return s.intersect(v, w); };
    k.plane = [](const Plane& p, const Vec3& v, const Vec3& w) { return p.intersect(v, w); };
    k.box = [](const Box& b, const Vec3& v, const Vec3& w) { return b.intersect(v, w); };
    k.box_normal = [](const Box& b, const Vec3& p) { return b.get_normal(p); };
    return k;
}

std::vector<CaseTiming> time_kernel_cases(const std::vector<Kernels>& sets, const Options& options, int rounds) {
    std::vector<CaseTiming> timings;
    std::uint64_t id = 0;
    for (const Spec& spec : specs()) {
        Random rng(options.seed * 1000 + ++id);
        std::vector<Trial> trials;
        for (long long n = 0; n < options.trials; ++n) {
            Trial t = spec.make(rng);
            if (spec.poison) t = poisoned(rng, t);
            trials.push_back(t);
        }
        const Built built = build(trials);
        std::vector<std::vector<double>> seconds(sets.size());
        for (int round = 0; round < rounds; ++round)
            for (std::size_t k = 0; k < sets.size(); ++k) seconds[k].push_back(time_per_call(sets[k], built, trials, 1));
        CaseTiming timing{spec.name, {}};
        for (std::vector<double>& s : seconds) timing.ns_per_test.push_back(1e9 * percentile(s, 0.5));
        timings.push_back(timing);
    }
    return timings;
}

Report run_kernel_cases(const Kernels& kernels, const Options& options) {
    Report report;
    report.kernels = kernels.name;
    report.seed = options.seed;
    if (!oracle_available()) return report;
    std::uint64_t id = 0;
    for (const Spec& spec : specs()) report.cases.push_back(run_case(spec, kernels, options, options.seed * 1000 + ++id));
    return report;
}

}  // namespace rt::stress
