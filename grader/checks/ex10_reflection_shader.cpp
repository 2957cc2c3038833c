// Exercise 10: reflection_shader(c, n, p, scene, depth), the colour a mirror
// at p shows: what the reflected ray p + t c' meets first, shaded with the
// same depth, or black.
//
// The scenes here are made of boxes (their intersect is given code), so that
// these checks need no other exercise than the box normal (8), the
// reflected direction (9) and, for a lit box, the diffuse light (5).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "core/scene.h"
#include "core/shading.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

const Vec3 black{0, 0, 0}, white{1, 1, 1}, red{1, 0, 0}, green{0, 1, 0};
const Vec3 up{0, 0, 1};
const Vec3 origin{0, 0, 0};

Scene empty_scene() { return Scene(Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * pi)); }

// A mirror floor (top face z = 0) with a red box where the mirror image of
// the view direction c = (-1, 0, 1)/√2 points, and a green one where c itself points.
Scene wall_scene() {
    Scene scene = empty_scene();
    scene.add(Box({-10, -10, -1}, {10, 10, 0}, {.color = white, .ambient = 0.0, .reflection = 1.0}));
    scene.add(Box({4, -1, 4}, {6, 1, 6}, {.color = red, .ambient = 1.0}));
    scene.add(Box({-6, -1, 4}, {-4, 1, 6}, {.color = green, .ambient = 1.0}));
    return scene;
}

// Two half-silvered mirrors facing each other, the floor z = 0 and the
// ceiling z = 1. Looking straight down, each reflection adds half of the
// rest: with k more reflections allowed the mirror shows 1 - 0.5^(k+1).
Scene facing_mirrors() {
    Scene scene = empty_scene();
    const Object half{.color = white, .ambient = 0.5, .reflection = 0.5};
    scene.add(Box({-10, -10, -1}, {10, 10, 0}, half));
    scene.add(Box({-10, -10, 1}, {10, 10, 2}, half));
    return scene;
}

double brightness_after(int depth) { return 1.0 - std::pow(0.5, depth + 1); }

// A mirror floor seen at p = (2, 1, 0), away from the origin: the reflected
// ray p + t c' meets a red box, lit by a lamp, at (6, 1, 4). Its colour
// depends on that point (the angle of the light), so it is right only if the
// shader is given the hit point p + t c'.
const Vec3 off_origin{2, 1, 0};
const Vec3 lamp{0, 1, 10};
Scene lit_wall_scene() {
    Scene scene = empty_scene();
    scene.add(Box({-10, -10, -1}, {10, 10, 0}, {.color = white, .ambient = 0.0, .reflection = 1.0}));
    scene.add(Box({6, -1, 0.5}, {8, 3, 10}, {.color = red, .ambient = 0.2, .diffuse = 0.8}));
    scene.add_light(lamp);
    return scene;
}
// The red box's colour at a point x of its face x = 6 (normal (-1, 0, 0)),
// lit by the lamp (worked out here, not asked of the student's code).
Vec3 lit_red_at(const Vec3& x) { return (0.2 + 0.8 * std::max(0.0, dot(Vec3{-1, 0, 0}, normalize(lamp - x)))) * red; }

std::string given(const Vec3& c, int depth, const std::string& scene, const Vec3& p = origin) {
    return tr("ex10.given", {{"c", show_vector(c)}, {"n", show_vector(up)}, {"p", show_vector(p)},
                             {"depth", std::to_string(depth)}, {"scene", scene}});
}

void fail_colour(std::string_view hint, const Vec3& c, int depth, const std::string& scene, const Vec3& expected,
                 const Vec3& got, const Vec3& p = origin, const std::string& also = {}) {
    fail_check(hint, given(c, depth, scene, p) + ": " + expected_got(show_vector(expected), show_vector(got)) + also);
}

// A mistake is named only if the student's own code gives exactly its
// colour, and no other mistake's: the colour of each candidate is asked of
// the hit object's shader (the given code, whose reflections call the
// student's reflection_shader again), with that one mistake made at this
// level, and so at every level by a student who makes it.
struct Candidate {
    std::string_view hint;
    Vec3 colour;
};

// The hint for `got`: the one candidate whose colour it is; "ex10.hint.several"
// when more than one give it (the details then list them); else `otherwise`.
struct Diagnosis {
    std::string hint;
    std::string also;  // for several: which mistakes, in words
};

Diagnosis unique_match(const Vec3& got, std::initializer_list<Candidate> candidates, std::string_view otherwise) {
    std::vector<std::string_view> fitting;
    for (const Candidate& k : candidates)
        if (close(got, k.colour, 1e-12)) fitting.push_back(k.hint);
    if (fitting.empty()) return {std::string(otherwise), {}};
    if (fitting.size() == 1) return {std::string(fitting.front()), {}};
    std::string list;
    for (std::string_view hint : fitting) list += "\n  - " + tr(std::string(hint) + ".short");
    return {"ex10.hint.several", "\n" + tr("ex10.several_fit") + list};
}

// The facing mirrors, seen straight up from the origin: the ray meets the
// ceiling at (0, 0, 1). Diagnosed at the full depth, where the mistakes
// differ most (at depth 1 several give the same colour).
Diagnosis diagnose_recursion(const Scene& scene) {
    const int depth = max_recursion_depth;
    const Vec3 got = reflection_shader(up, up, origin, scene, depth);
    const SceneObject& ceiling = scene.objects[1];
    const Vec3 hit{0, 0, 1};
    Diagnosis d = unique_match(got,
                               {{"ex10.hint.depth_decreased", ceiling.shader(hit, -up, scene, depth - 1)},
                                {"ex10.hint.sign_of_c_prime", ceiling.shader(hit, up, scene, depth)},
                                {"ex10.hint.mirror_point", ceiling.shader(origin, -up, scene, depth)}},
                               "");
    if (!d.hint.empty()) return d;
    if (got.x == got.y && got.y == got.z && !close(got, brightness_after(depth) * white, 1e-12))
        return {"ex10.hint.depth_ignored", {}};
    return {"ex10.hint.wrong_colour", {}};
}

}  // namespace

TEST_SUITE("ex10") {
    TEST_CASE("ex10.implemented") {
        const Scene scene = wall_scene();
        if (!(reflection_shader(normalize(Vec3{-1, 0, 1}), up, origin, scene, max_recursion_depth) == black)) return;
        fail_check("ex10.hint.not_implemented",
                   tr("common.stub_answer", {{"function", "reflection_shader"}, {"value", "(0, 0, 0)"}}));
    }

    TEST_CASE("ex10.mirror_shows_wall") {
        const Scene scene = wall_scene();
        const Vec3 c = normalize(Vec3{-1, 0, 1});
        const Vec3 got = reflection_shader(c, up, origin, scene, max_recursion_depth);
        if (close(got, red, 1e-12)) return;
        std::string_view hint = "ex10.hint.wrong_colour";
        if (!is_finite(got)) hint = "ex10.hint.nan";
        else if (close(got, green, 1e-12)) hint = "ex10.hint.used_c";
        else if (got == black) hint = "ex10.hint.lost";
        fail_colour(hint, c, max_recursion_depth, tr("ex10.wall_scene"), red, got);
    }

    TEST_CASE("ex10.mirror_away_from_origin") {
        const Scene scene = lit_wall_scene();
        const Vec3 c = normalize(Vec3{-1, 0, 1});
        const Vec3 expected = lit_red_at({6, 1, 4});
        const Vec3 got = reflection_shader(c, up, off_origin, scene, max_recursion_depth);
        if (close(got, expected, 1e-9)) return;
        Diagnosis d{"ex10.hint.wrong_colour", {}};
        // What the shader of the red box (the given code, as this build has
        // it) shows at t c' without p, the point (4, 0, 4):
        const Vec3 c_prime = normalize(Vec3{1, 0, 1});
        const SceneObject& box = scene.objects[1];
        if (!is_finite(got)) d.hint = "ex10.hint.nan";
        else if (got == black) d.hint = "ex10.hint.lost";
        else if (float_precision(got, expected)) d.hint = "common.hint.float";
        else
            d = unique_match(got,
                             {{"ex10.hint.start_point", box.shader(4.0 * Vec3{1, 0, 1}, -c_prime, scene, max_recursion_depth)},
                              {"ex10.hint.mirror_point", box.shader(off_origin, -c_prime, scene, max_recursion_depth)}},
                             d.hint);
        fail_colour(d.hint, c, max_recursion_depth, tr("ex10.lit_wall_scene"), expected, got, off_origin, d.also);
    }

    TEST_CASE("ex10.miss_is_black") {
        const Scene scene = wall_scene();
        for (const Vec3& c : {normalize(Vec3{1, 1, 1}), normalize(Vec3{0, -1, 2})}) {
            const Vec3 got = reflection_shader(c, up, origin, scene, max_recursion_depth);
            if (got == black) continue;
            fail_colour(is_finite(got) ? "ex10.hint.miss_not_black" : "ex10.hint.nan", c, max_recursion_depth,
                        tr("ex10.wall_scene"), black, got);
        }
    }

    TEST_CASE("ex10.depth_passed_on") {
        const Scene scene = facing_mirrors();
        for (int depth : {0, 1, 2, max_recursion_depth}) {
            const Vec3 expected = brightness_after(depth) * white;
            const Vec3 got = reflection_shader(up, up, origin, scene, depth);
            if (close(got, expected, 1e-12)) continue;
            Diagnosis d{"ex10.hint.wrong_colour", {}};
            if (!is_finite(got)) d.hint = "ex10.hint.nan";
            else if (got == black) d.hint = "ex10.hint.lost";
            else d = diagnose_recursion(scene);
            fail_colour(d.hint, up, depth, tr("ex10.mirror_scene"), expected, got, origin, d.also);
        }
    }
}

}  // namespace rt::grader
