// Exercise 24: refraction_shader(c, n, p, object, scene, depth), the colour
// glass shows: R * (what the reflected ray sees) + (1 - R) * (what the
// refracted ray sees), R = reflectance(cos_i, eta), with the normal on c's
// side and eta = 1 / index from outside, index from inside.
//
// The glass here is a slab (a box; its intersect is given code, its normal
// is exercise 8), and what the rays meet are boxes of one colour (ambient
// light only), so that every expected colour is worked out here by hand:
// behind each direction a mistake would send a ray lies a box of another
// colour. The student's reflected_direction (9), refracted_direction (22)
// and reflectance (23) are called too: where they do not pass, these checks
// run with the teacher's (swap-in) or wait for them.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <vector>

#include "core/glass.h"
#include "core/scene.h"
#include "core/shading.h"
#include "core/tracer.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

const Vec3 black{0, 0, 0}, white{1, 1, 1}, red{1, 0, 0}, green{0, 1, 0}, blue{0, 0, 1}, yellow{1, 1, 0};
const Vec3 up{0, 0, 1}, down{0, 0, -1};
const Vec3 origin{0, 0, 0};
constexpr double index = 1.5;

const Object glass{.color = white, .ambient = 0.0, .transparency = 1.0, .refractive_index = index};
Object plain(const Vec3& colour) { return {.color = colour, .ambient = 1.0}; }

Scene empty_scene() { return Scene(Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * pi)); }

// ---- the judge's own optics (check_support.h: judge_refracted, judge_reflectance) ----
Vec3 mirrored(const Vec3& c, const Vec3& n) { return 2.0 * dot(n, c) * n - c; }

// ---- the slab seen at an angle -------------------------------------------------------
// The glass fills z from -10 to 0 (its top face through the origin). Inside
// it, at depth 4 to 6, lie a red box where the right refracted ray of the
// check's c goes, a yellow one where the unbent ray (-c) would go, and a blue
// one where the ray totally reflected from inside goes; above it all a green
// ceiling. Rays that leave the slab elsewhere meet nothing (black).
Scene angled_slab() {
    Scene scene = empty_scene();
    scene.add(Box({-50, -50, -10}, {50, 50, 0}, glass));
    scene.add(Box({-2.4, -1, -6}, {-1.2, 1, -4}, plain(red)));
    scene.add(Box({-3.6, -1, -6}, {-2.6, 1, -4}, plain(yellow)));
    scene.add(Box({-6.5, -1, -6}, {-4.5, 1, -4}, plain(blue)));
    scene.add(Box({-100, -100, 20}, {100, 100, 30}, plain(green)));
    return scene;
}
// sin 0.6 from air into the glass: the refracted ray (sin 0.4) meets the red box.
const Vec3 c_entering{0.6, 0, 0.8};
// sin 0.4 from inside towards the top face: out at sin 0.6 to the ceiling,
// reflected back inside onto the red box.
const Vec3 c_leaving{0.4, 0, -std::sqrt(0.84)};
// sin 0.8 from inside: beyond the critical angle (sin 1/1.5), all reflected, onto the blue box.
const Vec3 c_total{0.8, 0, -0.6};

// ---- the slab seen straight down ----------------------------------------------------
// A thin slab, z from -1 to 0, a red box below it and a green one above it.
// Looking straight down (c = up, p at the origin), the light goes to and fro
// between the slab's faces: each face reflects R and lets T = 1 - R through.
Scene straight_slab() {
    Scene scene = empty_scene();
    scene.add(Box({-50, -50, -1}, {50, 50, 0}, glass));
    scene.add(Box({-50, -50, -3}, {50, 50, -2}, plain(red)));
    scene.add(Box({-50, -50, 2}, {50, 50, 3}, plain(green)));
    return scene;
}

// What the straight-down slab shows when refraction_shader is called with
// `depth` at its top face, worked out by hand: R green + T bottom(depth),
// where a face seen from inside with depth e shows nothing for e <= 0 (the
// given shader stops there) and otherwise, through the shader's call with
// e - 1, R (the other face, from inside) + T (the box beyond). `step` is how
// much smaller the depth of the next shader is than this call's: 1 as it
// should be (the shader subtracts it), 2 for a student who also passes
// depth - 1 on. `reflected_inside` false: the reflected ray inside is
// followed by nearest_obstacle (as reflection_shader does), which sees no
// way out of the glass and meets the box beyond its face.
Vec3 straight_down(int depth, int step, bool reflected_inside, double R) {
    const double T = 1.0 - R;
    std::function<Vec3(int, bool)> face = [&](int e, bool bottom) -> Vec3 {
        if (e <= 0) return black;
        const Vec3 beyond = bottom ? red : green, back = bottom ? green : red;
        const Vec3 reflected = reflected_inside ? face(e - step, !bottom) : back;
        return R * reflected + T * beyond;
    };
    return R * green + T * face(depth - (step - 1), true);
}
const double R_straight = judge_reflectance(1.0, 1.0 / index);  // 0.04, either way

std::string given(const Vec3& c, const Vec3& n, const Vec3& p, int depth, const std::string& scene) {
    return tr("ex24.given", {{"c", show_vector(c)}, {"n", show_vector(n)}, {"p", show_vector(p)},
                             {"depth", std::to_string(depth)}, {"scene", scene}});
}

struct Candidate {
    std::string_view hint;
    Vec3 colour;
};

// The hint for `got`: the first candidate whose colour it is, else `otherwise`.
std::string_view match(const Vec3& got, std::initializer_list<Candidate> candidates, std::string_view otherwise) {
    if (!is_finite(got)) return "ex24.hint.nan";
    for (const Candidate& k : candidates)
        if (close(got, k.colour, 1e-9)) return k.hint;
    return otherwise;
}

// The colour at the top face of the angled slab, p = origin, n = up, for a
// ray from direction c, with the given mistake made at this level (the rays
// it sends are followed by the core's trace_from; the boxes they meet show
// their colour whatever the depth).
struct Split {
    Vec3 reflected, refracted;  // what each ray sees
    double R;
};
Split split_at_top(const Scene& scene, const Vec3& c, double eta, bool flip, int depth) {
    const Vec3 normal = flip ? down : up;
    const SceneObject& slab = scene.objects[0];
    Split s;
    s.R = judge_reflectance(dot(normal, c), eta);
    s.reflected = trace_from(slab, origin, mirrored(c, normal), scene, depth);
    s.refracted = s.R < 1.0 ? trace_from(slab, origin, judge_refracted(c, normal, eta), scene, depth) : black;
    return s;
}
Vec3 mix(const Split& s) { return s.R * s.reflected + (1.0 - s.R) * s.refracted; }
Vec3 swapped(const Split& s) { return (1.0 - s.R) * s.reflected + s.R * s.refracted; }

void check_angled(const Vec3& c, bool inside, const Vec3& expected, std::string_view scene_key) {
    const Scene scene = angled_slab();
    const int depth = max_recursion_depth - 1;
    const Vec3 got = refraction_shader(c, up, origin, scene.objects[0], scene, depth);
    if (close(got, expected, 1e-9)) return;
    // The right split of this ray, and the mistakes that change it.
    const double eta = inside ? index : 1.0 / index;
    const Split right = split_at_top(scene, c, eta, inside, depth);
    const Split other_eta = split_at_top(scene, c, 1.0 / eta, inside, depth);
    const std::string_view hint =
        match(got,
              {{"ex24.hint.swapped", swapped(right)},
               {"ex24.hint.no_reflection", (1.0 - right.R) * right.refracted},
               {"ex24.hint.no_weights", right.reflected + right.refracted},
               {"ex24.hint.refraction_unweighted", right.R * right.reflected + right.refracted},
               {inside ? "ex24.hint.eta_inside" : "ex24.hint.eta_outside", mix(other_eta)},
               {"ex24.hint.black", black}},
              inside ? "ex24.hint.from_inside" : "ex24.hint.wrong");
    fail_check(hint, given(c, up, origin, depth, tr(std::string(scene_key))) + ": " +
                         expected_got(show_vector(expected), show_vector(got)));
}

}  // namespace

TEST_SUITE("ex24") {
    TEST_CASE("ex24.implemented") {
        const Scene scene = angled_slab();
        if (!(refraction_shader(c_entering, up, origin, scene.objects[0], scene, max_recursion_depth - 1) == black)) return;
        fail_check("ex24.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "refraction_shader"}, {"value", "(0, 0, 0)"}}));
    }

    TEST_CASE("ex24.entering") {
        // R of sin 0.6 into glass (0.0439) shows the ceiling, the rest the red box.
        const double R = judge_reflectance(0.8, 1.0 / index);
        check_angled(c_entering, false, R * green + (1.0 - R) * red, "ex24.angled_scene");
    }

    TEST_CASE("ex24.leaving") {
        // From inside at sin 0.4: R (the same 0.0439) back onto the red box, the rest out to the ceiling.
        const double R = judge_reflectance(std::sqrt(0.84), index);
        check_angled(c_leaving, true, R * red + (1.0 - R) * green, "ex24.angled_scene");
    }

    TEST_CASE("ex24.total_internal_reflection") {
        // From inside at sin 0.8: nothing gets out, all of it is reflected onto the blue box.
        check_angled(c_total, true, blue, "ex24.angled_scene");
    }

    TEST_CASE("ex24.depth_passed_on") {
        // Straight down through the thin slab, for every depth: the light
        // that goes to and fro between its faces, one pass fewer per depth.
        // A mistake is named only if it gives the student's colour at every depth.
        const Scene scene = straight_slab();
        struct Mistake {
            std::string_view hint;
            int step;
            bool reflected_inside;
            double R;
        };
        std::vector<Mistake> fitting = {{"ex24.hint.depth_decreased", 2, true, R_straight},
                                        {"ex24.hint.reflection_shader", 1, false, R_straight},
                                        {"ex24.hint.swapped", 1, true, 1.0 - R_straight}};
        bool all_black = true;
        int first_wrong = 0;
        Vec3 wrong_expected, wrong_got;
        for (int depth = 1; depth <= max_recursion_depth; ++depth) {
            const Vec3 expected = straight_down(depth, 1, true, R_straight);
            const Vec3 got = refraction_shader(up, up, origin, scene.objects[0], scene, depth);
            all_black = all_black && got == black;
            std::erase_if(fitting, [&](const Mistake& m) {
                return !close(got, straight_down(depth, m.step, m.reflected_inside, m.R), 1e-9);
            });
            if (first_wrong == 0 && !close(got, expected, 1e-12))
                first_wrong = depth, wrong_expected = expected, wrong_got = got;
        }
        if (first_wrong == 0) return;
        std::string_view hint = "ex24.hint.wrong";
        if (!is_finite(wrong_got)) hint = "ex24.hint.nan";
        else if (all_black) hint = "ex24.hint.black";
        else if (fitting.size() == 1) hint = fitting.front().hint;
        fail_check(hint, given(up, up, origin, first_wrong, tr("ex24.straight_scene")) + ": " +
                             expected_got(show_vector(wrong_expected), show_vector(wrong_got)));
    }

    TEST_CASE("ex24.random_rays") {
        // Rays at random angles onto the angled slab, from outside and from
        // inside: each the right split, R : 1 - R, of what its two rays see.
        const Scene scene = angled_slab();
        Random rng("ex24.random_rays");
        const int count = 16;
        const int depth = max_recursion_depth - 1;
        for (int k = 0; k < count; ++k) {
            const bool inside = k % 2 == 1;
            const Vec3 towards = rng.at_angle(inside ? down : up, rng.uniform(0.05, 1.0));
            const Split right = split_at_top(scene, towards, inside ? index : 1.0 / index, inside, depth);
            const Vec3 expected = mix(right);
            const Vec3 got = refraction_shader(towards, up, origin, scene.objects[0], scene, depth);
            if (close(got, expected, 1e-9)) continue;
            const Split other_eta = split_at_top(scene, towards, inside ? 1.0 / index : index, inside, depth);
            const std::string_view hint =
                match(got,
                      {{"ex24.hint.swapped", swapped(right)},
                       {inside ? "ex24.hint.eta_inside" : "ex24.hint.eta_outside", mix(other_eta)}},
                      inside ? "ex24.hint.from_inside" : "ex24.hint.wrong");
            fail_check(hint, random_case(k, count) + ": " + given(towards, up, origin, depth, tr("ex24.angled_scene")) +
                                 ": " + expected_got(show_vector(expected), show_vector(got)));
        }
    }
}

}  // namespace rt::grader
