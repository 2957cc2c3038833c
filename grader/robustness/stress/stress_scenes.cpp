// The scene cases of the stress suite: shadows, mirrors, cameras and lights
// through the shader of whatever implementation is linked into the program.
//
// The shader is probed with white objects: a diffuse one (ambient 0,
// diffuse 1) shows max(0, n·l) where the light reaches it and 0 in shadow; a
// mirror (ambient 0, reflection 1) inside a grey room shows the room's grey
// unless its mirror ray meets the mirror itself again (then black).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "grader/robustness/stress/oracle.h"
#include "grader/robustness/stress/random.h"
#include "grader/robustness/stress/stress.h"
#include "core/error.h"
#include "core/renderer.h"
#include "core/scene.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt::stress {

namespace {

using oracle::W3;

const Object matte{.color = {1, 1, 1}, .ambient = 0.0, .diffuse = 1.0};
const Object mirror{.color = {1, 1, 1}, .ambient = 0.0, .reflection = 1.0};
constexpr double room_grey = 0.5;

Scene empty_scene() { return Scene(Camera({0, 0, 0}, {1, 0, 0}, 0.25 * pi, 8, 6)); }

// Six planes facing inwards, `half` away from `centre`: every ray escaping
// the objects ends on one of them, grey.
void add_room(Scene& scene, const Vec3& centre, double half) {
    const Object wall{.color = {room_grey, room_grey, room_grey}, .ambient = 1.0};
    for (int axis = 0; axis < 3; ++axis)
        for (const double side : {-1.0, 1.0}) {
            Vec3 n{0, 0, 0};
            n[axis] = -side;  // facing the centre
            // n·x + d = 0 at x[axis] = centre[axis] + side * half
            scene.add(Plane(n, side * (centre[axis] + side * half), wall));
        }
}

// A random direction making an angle with `axis` whose cosine is >= lo.
Vec3 towards(Random& rng, const Vec3& axis, double lo) {
    for (;;) {
        const Vec3 d = rng.unit();
        if (dot(d, axis) >= lo) return d;
    }
}

// The oracle's nearest hit among the objects of the scene (spheres, planes
// and boxes), from v along w; index -1 if none.
struct WideHit {
    int index = -1;
    Wide t = 0;
};

WideHit wide_nearest(const Scene& scene, const Vec3& v, const Vec3& w, int skip = -1) {
    WideHit best;
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        if (int(k) == skip) continue;
        const auto& shape = scene.objects[k].shape();
        oracle::Hit h;
        if (const auto* s = std::get_if<Sphere>(&shape)) h = oracle::sphere(v, w, s->m, s->r);
        else if (const auto* p = std::get_if<Plane>(&shape)) h = oracle::plane(v, w, p->n, p->d);
        else if (const auto* b = std::get_if<Box>(&shape)) h = oracle::box(v, w, b->lower, b->upper);
        if (h.hit && (best.index < 0 || h.t < best.t)) best.index = int(k), best.t = h.t;
    }
    return best;
}

// The oracle's outward unit normal of object k at the (exact) point p.
W3 wide_normal(const SceneObject& object, const W3& p) {
    const auto& shape = object.shape();
    if (const auto* s = std::get_if<Sphere>(&shape)) return (Wide(1) / Wide(s->r)) * (p - oracle::wide(s->m));
    if (const auto* pl = std::get_if<Plane>(&shape)) {
        const W3 n = oracle::wide(pl->n);
        return (Wide(1) / wsqrt(dot(n, n))) * n;
    }
    const Box& b = std::get<Box>(shape);
    W3 n{};
    Wide nearest = Wide(INFINITY);
    for (int i = 0; i < 3; ++i) {
        const Wide below = wabs(p[i] - Wide(b.lower[i])), above = wabs(Wide(b.upper[i]) - p[i]);
        if (below < nearest) nearest = below, n = W3{}, n[i] = -1;
        if (above < nearest) nearest = above, n = W3{}, n[i] = 1;
    }
    return n;
}

// Shadow statistics: the camera ray v + t*w, the oracle's verdict at its
// exact hit point, and what the linked shader shows there.
struct ShadowTally {
    long long lit = 0, false_shadows = 0, shadowed = 0, false_lights = 0, nan = 0, skipped = 0;

    void probe(const Scene& scene, const Vec3& v, const Vec3& w, double min_cos = 1e-3) {
        const WideHit o = wide_nearest(scene, v, w);
        const Obstacle hit = nearest_obstacle(scene, v, w);
        if (o.index < 0 || !hit || hit.object != &scene.objects[std::size_t(o.index)]) {
            ++skipped;  // the camera ray itself is not the question here
            return;
        }
        const W3 p = oracle::wide(v) + o.t * oracle::wide(w);
        const W3 n = wide_normal(*hit.object, p);
        const Vec3& light = scene.lights.front();
        const W3 to_light = oracle::wide(light) - p;
        const Wide cos = dot(n, to_light) / wsqrt(dot(to_light, to_light));
        if (!(cos >= Wide(min_cos))) {
            ++skipped;  // at the terminator or behind: dark either way
            return;
        }
        // Blocked if another object lies on the segment from the light to p.
        const WideHit blocker = wide_nearest(scene, light, to_vec3(p - oracle::wide(light)), o.index);
        const bool blocked = blocker.index >= 0 && blocker.t < Wide(1) - Wide(1e-20);
        const double shade = hit.object->shader(v + hit.t * w, -w, scene, 0).x;
        if (std::isnan(shade)) ++nan;
        if (blocked) {
            ++shadowed;
            if (shade > 0.0) ++false_lights;
        } else {
            ++lit;
            if (!(shade > 0.0)) ++false_shadows;
        }
    }

    void store(CaseResult& r) const {
        r.lit = lit, r.false_shadows = false_shadows, r.shadowed = shadowed, r.false_lights = false_lights;
        r.nan_results = nan, r.skipped = skipped;
    }
};

// Far lights: a sphere of radius 1e-8..1e8, the light 10..1e9 radii away.
void shadow_far_light(Random& rng, ShadowTally& tally) {
    const double r = rng.log_uniform(-8, 8);
    const Vec3 m = (r * rng.log_uniform(-8, 6)) * rng.unit();
    const Vec3 to_light = rng.unit();
    Scene scene = empty_scene();
    scene.add(Sphere(m, r, matte));
    scene.add_light(m + (r * rng.log_uniform(1, 9)) * to_light);
    const Vec3 u = towards(rng, to_light, 0.05);
    const Vec3 target = m + r * u;
    const Vec3 eye = target + (r * rng.log_uniform(0.3, 2)) * towards(rng, u, 0.2);
    tally.probe(scene, eye, target - eye);
}

// The ground: a sphere of radius 1e6..1e8 units, or a plane 1e3..1e8 from the
// origin, the light 1..1e4 units above it.
void shadow_ground(Random& rng, ShadowTally& tally) {
    const double unit = rng.log_uniform(-4, 4);
    Scene scene = empty_scene();
    Vec3 target, up;
    if (rng.uniform() < 0.5) {
        const double radius = unit * rng.log_uniform(6, 8);
        const Vec3 m{unit * rng.uniform(-10, 10), unit * rng.uniform(-10, 10), -radius};
        scene.add(Sphere(m, radius, matte));
        const Vec3 spot{m.x + unit * rng.uniform(-100, 100), m.y + unit * rng.uniform(-100, 100), 0.0};
        up = normalize(Vec3{spot.x - m.x, spot.y - m.y, radius});
        target = m + radius * up;
    } else {
        up = towards(rng, {0, 0, 1}, 0.3);
        const Vec3 origin = (unit * rng.log_uniform(3, 8)) * rng.unit();
        scene.add(Plane(up, -dot(up, origin), matte));
        target = origin + (unit * rng.uniform(0, 100)) * rng.perpendicular(up);
    }
    scene.add_light(target + (unit * rng.log_uniform(0, 4)) * towards(rng, up, 0.05));
    const Vec3 eye = target + (unit * rng.log_uniform(-1, 2)) * towards(rng, up, 0.05);
    tally.probe(scene, eye, target - eye);
}

// Points on a sphere close to the shadow terminator (n·l = 1e-8..1e-1).
void shadow_terminator(Random& rng, ShadowTally& tally) {
    const double r = rng.log_uniform(-6, 6);
    const Vec3 m = (r * rng.log_uniform(-6, 4)) * rng.unit();
    const Vec3 l_hat = rng.unit();
    const double distance = r * rng.log_uniform(0.5, 6);
    Scene scene = empty_scene();
    scene.add(Sphere(m, r, matte));
    scene.add_light(m + distance * l_hat);
    const double c = std::min(1.0, r / distance + rng.log_uniform(-8, -1));
    const Vec3 u = c * l_hat + std::sqrt(1.0 - c * c) * rng.perpendicular(l_hat);
    const Vec3 target = m + r * u;
    const Vec3 eye = target + (r * rng.log_uniform(0.3, 2)) * towards(rng, u, 0.2);
    tally.probe(scene, eye, target - eye, 1e-6);
}

// A box resting on a plane and a sphere touching it; points near the lines
// of contact, 1e-9..1e-1 units from them.
void shadow_coincident(Random& rng, ShadowTally& tally) {
    const double unit = rng.log_uniform(-6, 6);
    const Vec3 o = (unit * rng.log_uniform(-3, 3)) * rng.unit();
    Scene scene = empty_scene();
    scene.add(Plane({0, 0, 1}, -o.z, matte));
    scene.add(Box(o + unit * Vec3{-1, -1, 0}, o + unit * Vec3{1, 1, 1.5}, matte));
    scene.add(Sphere(o + unit * Vec3{3, 0, 1}, unit, matte));
    scene.add_light(o + unit * Vec3{rng.uniform(-6, 6), rng.uniform(-6, 6), rng.log_uniform(-0.5, 1)});
    const double margin = rng.log_uniform(-9, -1);
    Vec3 local;
    switch (rng.below(4)) {
        case 0: local = {rng.sign() * (1 + margin), rng.uniform(-1.2, 1.2), 0}; break;       // floor by the box
        case 1: local = {rng.sign() * 1.0, rng.uniform(-1, 1), margin}; break;               // box side, bottom
        case 2: local = {3 + margin * rng.sign(), margin * rng.sign(), 0}; break;            // floor under the ball
        default: local = {3 + std::sin(margin) * rng.sign(), 0, 1 - std::cos(margin)}; break;  // ball bottom
    }
    const Vec3 target = o + unit * local;
    const Vec3 eye = target + (unit * rng.log_uniform(-1, 0.5)) * towards(rng, {0, 0, 1}, 0.1);
    tally.probe(scene, eye, target - eye);
}

// A mirror sphere, plane or box (1e-8..1e8 units, up to 1e7 units from the
// origin) in a grey room; camera rays at every angle, grazing ones included.
// Returns 1 for a re-intersection, 0 for none, -1 if the camera ray missed.
int mirror_once(Random& rng, long long& nan) {
    const double unit = rng.log_uniform(-8, 8);
    const Vec3 o = (unit * rng.log_uniform(-8, 7)) * rng.unit();
    Scene scene = empty_scene();
    Vec3 target, n;
    switch (rng.below(3)) {
        case 0: {
            scene.add(Sphere(o, unit, mirror));
            n = rng.unit();
            target = o + unit * n;
            break;
        }
        case 1: {
            n = rng.unit();
            scene.add(Plane(n, -dot(n, o), mirror));
            target = o + (unit * rng.uniform(0, 5)) * rng.perpendicular(n);
            break;
        }
        default: {
            const Vec3 size{unit * rng.log_uniform(-2, 0), unit * rng.log_uniform(-2, 0), unit * rng.log_uniform(-2, 0)};
            scene.add(Box(o, o + size, mirror));
            const int k = rng.below(3);
            for (int i = 0; i < 3; ++i) {
                const double inside = rng.uniform() < 0.7 ? size[i] * rng.log_uniform(-15, -1) : size[i] * rng.uniform();
                target[i] = rng.uniform() < 0.5 ? o[i] + inside : o[i] + size[i] - inside;
            }
            const bool upper = rng.uniform() < 0.5;
            target[k] = upper ? o[k] + size[k] : o[k];
            n = Vec3{0, 0, 0};
            n[k] = upper ? 1.0 : -1.0;
        }
    }
    add_room(scene, o, 50.0 * unit);
    // From steep down to grazing: cos(angle to the normal) = 1e-6..1.
    const double c = rng.log_uniform(-6, 0);
    const Vec3 d = c * n + std::sqrt(1.0 - c * c) * rng.perpendicular(n);
    const Vec3 eye = target + (unit * rng.log_uniform(-1, 1)) * d;
    const Vec3 w = target - eye;
    const Obstacle hit = nearest_obstacle(scene, eye, w);
    if (!hit || hit.object != &scene.objects[0]) return -1;
    const double shade = hit.object->shader(eye + hit.t * w, -w, scene, 1).x;
    if (std::isnan(shade)) ++nan;
    return shade == room_grey ? 0 : 1;
}

// Two mirror spheres 1e-6..1 radii apart, the ray bouncing between them up
// to five times. The oracle follows the same path exactly; a path that ends
// differently (lost in a re-intersection) is counted.
int two_spheres_once(Random& rng, long long& nan) {
    const double r = rng.log_uniform(-6, 6);
    const Vec3 o = (r * rng.log_uniform(-6, 5)) * rng.unit();
    const double gap = r * rng.log_uniform(-6, 0);
    Scene scene = empty_scene();
    scene.add(Sphere(o - Vec3{r + 0.5 * gap, 0, 0}, r, mirror));
    scene.add(Sphere(o + Vec3{r + 0.5 * gap, 0, 0}, r, mirror));
    add_room(scene, o, 50.0 * r);
    const Vec3 eye = o + Vec3{r * rng.uniform(-0.3, 0.3), r * rng.uniform(-3, 3), r * rng.uniform(2, 4)};
    const Vec3 target = o + Vec3{rng.sign() * (0.5 * gap + r * rng.uniform(0, 0.2)), r * rng.uniform(-0.3, 0.3), 0};
    const Vec3 w = target - eye;
    const Obstacle hit = nearest_obstacle(scene, eye, w);
    if (!hit || hit.object == nullptr || std::holds_alternative<Plane>(hit.object->shape())) return -1;
    const double shade = hit.object->shader(eye + hit.t * w, -w, scene, max_recursion_depth).x;
    if (std::isnan(shade)) ++nan;
    // The oracle: follow the mirror path in Wide from the exact hit points.
    W3 p = oracle::wide(eye), dir = oracle::wide(w);
    int last = -1;
    double expected = 0.0;  // black if the depth runs out
    for (int depth = max_recursion_depth + 1; depth > 0; --depth) {
        WideHit best;
        for (int k = 0; k < 2; ++k) {
            if (k == last) continue;  // a convex mirror cannot see itself
            const Sphere& s = std::get<Sphere>(scene.objects[std::size_t(k)].shape());
            const oracle::Hit h = oracle::sphere(to_vec3(p), to_vec3(dir), s.m, s.r);
            if (h.hit && (best.index < 0 || h.t < best.t)) best.index = k, best.t = h.t;
        }
        if (best.index < 0) {
            expected = room_grey;
            break;
        }
        p = p + best.t * dir;
        const W3 n = wide_normal(scene.objects[std::size_t(best.index)], p);
        dir = dir - (Wide(2) * dot(n, dir)) * n;
        last = best.index;
    }
    return shade == expected ? 0 : 1;
}

// Lights inside a sphere or a box, on a sphere, a plane, a box corner:
// renders a small image through the linked implementation; counts NaN pixels.
long long lights_in_geometry(Random& rng) {
    const double unit = rng.log_uniform(-6, 6);
    Scene scene(Camera(unit * Vec3{-8, 1, 3}, unit * Vec3{0, 0, 0.5}, 0.25 * pi, 32, 24));
    scene.add(Plane({0, 0, 1}, 0.0, {.color = {1, 1, 1}, .ambient = 0.1, .diffuse = 0.9}));
    scene.add(Sphere(unit * Vec3{0, 0, 1}, unit, {.color = {1, 0, 0}, .ambient = 0.1, .diffuse = 0.7, .reflection = 0.3}));
    scene.add(Box(unit * Vec3{1, 1, 0}, unit * Vec3{2, 2, 1}, {.color = {0, 0, 1}, .ambient = 0.1, .diffuse = 0.9}));
    static const Vec3 places[] = {{0, 0, 1}, {0, 0, 2}, {1, 0, 1}, {0.3, 5, 0}, {1, 1, 0}, {2, 2, 1}, {1.5, 1.5, 0.5}, {1, 1.5, 1}};
    scene.add_light(unit * places[rng.below(8)]);
    RenderStats stats;
    RenderOptions options;
    options.threads = 1;
    render(scene, options, &stats);
    return stats.nan_pixels;
}

// Vertical and nearly vertical views, tiny and huge fields of view, cameras
// far out: a small image without NaN, and an orthonormal camera frame.
long long degenerate_camera(Random& rng, long long& bad_frames) {
    static const double tilt[] = {0.0, 1e-300, 1e-17, 1e-12, 1e-9, 1e-6};
    const double horizontal = tilt[rng.below(6)];
    const double sign = rng.sign();
    const double far = rng.uniform() < 0.3 ? rng.log_uniform(0, 8) : 0.0;
    const double angle = rng.uniform() < 0.2 ? rng.log_uniform(-10, -1) : (rng.uniform() < 0.2 ? pi - 1e-9 : 0.25 * pi);
    const Vec3 eye{far, 0, 10 * sign};
    const Vec3 look{far + horizontal * rng.sign(), horizontal * rng.sign(), 0};
    Scene scene(Camera(eye, look, angle, 16, 12));
    scene.add_light({1, 2, 5});
    scene.add(Plane({0, 0, 1}, 0.0, {.color = {1, 1, 1}, .ambient = 0.2, .diffuse = 0.8}));
    scene.add(Plane({0, 0, -1}, 20.0, {.color = {1, 1, 1}, .ambient = 0.2, .diffuse = 0.8}));
    scene.add(Sphere({far, 0, 1}, 1.0, {.color = {1, 0, 0}, .ambient = 0.2, .diffuse = 0.8}));
    const Camera& c = scene.camera;
    const double ortho = std::fabs(dot(c.width(), c.height())) + std::fabs(dot(c.width(), c.direction())) +
                         std::fabs(dot(c.height(), c.direction())) + std::fabs(norm(c.width()) - 1) +
                         std::fabs(norm(c.height()) - 1);
    if (!(ortho < 1e-12)) ++bad_frames;
    RenderStats stats;
    RenderOptions options;
    options.threads = 1;
    render(scene, options, &stats);
    return stats.nan_pixels;
}

CaseResult shadow_case(const std::string& name, const std::string& what, void (*make)(Random&, ShadowTally&),
                       long long trials, std::uint64_t seed) {
    CaseResult r;
    r.name = name;
    r.what = what;
    r.criterion = "false shadows <= 0.002 % of lit points; no false light; no NaN";
    Random rng(seed);
    ShadowTally tally;
    for (long long k = 0; k < trials; ++k) make(rng, tally);
    r.trials = trials;
    tally.store(r);
    std::ostringstream why;
    if (r.false_shadows * 50000 > r.lit)
        why << r.false_shadows << " of " << r.lit << " lit points came out in shadow. ";
    if (r.false_lights > 0) why << r.false_lights << " of " << r.shadowed << " points in shadow came out lit. ";
    if (r.nan_results > 0) why << r.nan_results << " NaN colours. ";
    r.passed = why.str().empty();
    if (!r.passed)
        r.why = why.str() +
                "The shadow ray's hit on the surface itself comes back at t = 1 only up to rounding, and that rounding "
                "grows with the coordinates (and with the discriminant's cancellation): an absolute tolerance such as "
                "t + 1e-10 > 1 is too small for large or far scenes. A tolerance proportional to the coordinates' "
                "size, measured along the normal, works at every scale (core/tracer.cpp, light_reaches).";
    return r;
}

// A mirror case: `once` makes one random mirror setup and returns how many
// of its bounces met their own surface again, or -1 if it had to be skipped.
CaseResult mirror_case(const std::string& name, const std::string& what, const std::string& criterion,
                       int (*once)(Random&, long long&), long long trials, std::uint64_t seed) {
    CaseResult r;
    r.name = name;
    r.what = what;
    r.criterion = criterion;
    Random rng(seed);
    r.spawned = r.reintersections = 0;
    for (long long k = 0; k < trials; ++k) {
        const int outcome = once(rng, r.nan_results);
        if (outcome < 0) ++r.skipped;
        else ++r.spawned, r.reintersections += outcome;
    }
    r.trials = trials;
    return r;
}

}  // namespace

Report run_scene_cases(const std::string& name, const Options& options) {
    Report report;
    report.kernels = name;
    report.seed = options.seed;
    if (!oracle_available()) return report;
    const long long n = options.trials;
    std::uint64_t id = 100;
    report.cases.push_back(shadow_case("shadow far light", "sphere 1e-8..1e8, light 10..1e9 radii away", shadow_far_light, n,
                                       options.seed * 1000 + ++id));
    report.cases.push_back(shadow_case("shadow ground", "huge sphere (1e6..1e8) or plane 1e3..1e8 from the origin as the ground",
                                       shadow_ground, n, options.seed * 1000 + ++id));
    report.cases.push_back(shadow_case("shadow terminator", "points where n.l = 1e-8..1e-1 (counted from n.l >= 1e-6)",
                                       shadow_terminator, n, options.seed * 1000 + ++id));
    report.cases.push_back(shadow_case("coincident surfaces", "box resting on a plane, sphere touching it, points 1e-9..0.1 from contact",
                                       shadow_coincident, n, options.seed * 1000 + ++id));
    {
        CaseResult r = mirror_case(
            "mirror re-intersection",
            "mirror sphere, plane or box (1e-8..1e8, up to 1e7 from the origin), rays down to grazing, box edges",
            "no mirror ray meets the surface it leaves; no NaN", mirror_once, n, options.seed * 1000 + ++id);
        r.passed = r.reintersections == 0 && r.nan_results == 0;
        if (!r.passed)
            r.why = std::to_string(r.reintersections) + " mirror rays met their own surface again. The hit point is rounded "
                    "and may lie just inside the surface; start the mirror ray a few ulps of the coordinates outside it, "
                    "along the normal (pbrt-v4's spawn offset; core/robust/surface.h).";
        report.cases.push_back(r);
    }
    {
        CaseResult r = mirror_case(
            "mirror two spheres",
            "two mirror spheres 1e-6..1 radii apart, up to 5 bounces, compared with the oracle's exact path",
            "the same end of the path as the oracle (re-intersections would end it early); no NaN", two_spheres_once,
            n, options.seed * 1000 + ++id);
        r.passed = r.reintersections * 50000 <= r.spawned && r.nan_results == 0;
        if (!r.passed) r.why = std::to_string(r.reintersections) + " bounce paths ended differently from the exact one.";
        report.cases.push_back(r);
    }
    {
        CaseResult r;
        r.name = "lights in geometry";
        r.what = "lights inside a sphere or box, on a sphere, a plane, a box corner (32 x 24 renders)";
        r.criterion = "no NaN pixel";
        Random rng(options.seed * 1000 + ++id);
        r.trials = std::max(1LL, n / 200);
        for (long long k = 0; k < r.trials; ++k) r.nan_results += lights_in_geometry(rng);
        r.passed = r.nan_results == 0;
        if (!r.passed) r.why = std::to_string(r.nan_results) + " NaN pixels: a normal or a direction of length 0 was normalised.";
        report.cases.push_back(r);
    }
    {
        CaseResult r;
        r.name = "degenerate cameras";
        r.what = "views exactly and nearly vertical (1e-300..1e-6), fields of view 1e-10..pi-1e-9, cameras 1e8 out";
        r.criterion = "no NaN pixel; an orthonormal camera frame";
        Random rng(options.seed * 1000 + ++id);
        r.trials = std::max(1LL, n / 200);
        r.bad_frames = 0;
        for (long long k = 0; k < r.trials; ++k) {
            try {
                r.nan_results += degenerate_camera(rng, r.bad_frames);
            } catch (const SceneError&) {
                ++r.skipped;
            }
        }
        r.passed = r.nan_results == 0 && r.bad_frames == 0;
        if (!r.passed)
            r.why = "the camera frame was not orthonormal or pixels came out NaN. (core/camera.cpp: for views within "
                    "1e-9 of vertical the frame falls back to right = (1, 0, 0), which is perpendicular to the view "
                    "direction only to about 1e-10.)";
        report.cases.push_back(r);
    }
    return report;
}

}  // namespace rt::stress
