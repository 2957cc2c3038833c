// The prepared scene (core/fast/accel.h) answers every question exactly as the
// plain scan over the object list does: the same object, the same t, ties
// to the object listed first. Random tests print their seed on failure.
#include <doctest/doctest.h>

#include <vector>

#include "core/fast/accel.h"
#include "core/random.h"
#include "core/tracer.h"
#include "tests/perf/plain_tracer.h"

using rt::Vec3;

namespace {

// The benchmark scene with traps for the tie rule added: every tenth object
// twice (a second copy in another colour, hit at exactly the same t), a
// board of boxes that touch (rays along their common faces), two planes in
// the same place.
rt::Scene tricky_scene(long long count, unsigned seed) {
    rt::Scene scene = rt::test::scene_at("random", 64, 48, {.count = count, .seed = seed});
    const std::size_t n = scene.objects.size();
    for (std::size_t k = 1; k < n; k += 10) {
        rt::SceneObject copy = scene.objects[k];
        scene.add(copy);
    }
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            scene.add(rt::Box({10.0 + i, -2.0 + j, 0.0}, {11.0 + i, -1.0 + j, 1.0}, {.color = {0, 0, 1}}));
    scene.add(rt::Plane({0, 0, 1}, 0.0, {.color = {0, 1, 0}}));  // the same floor as the first object
    scene.add(rt::Plane({-1, 0, 0}, 60.0));
    scene.add(rt::Plane({-1.0, 0.37, 0.21}, 70.0));  // tilted: not along a cube face
    scene.add(rt::Plane({0.3, -0.45, -1.0}, 14.0));  // a tilted ceiling
    return scene;
}

Vec3 random_point(rt::Random& r) { return {r.uniform(-15, 55), r.uniform(-25, 25), r.uniform(-2, 12)}; }

// Rays of every kind: random, along the axes (w with zero components), and
// starting on the faces of the touching boxes.
std::vector<rt::Ray> random_rays(unsigned seed, int count) {
    rt::Random r(seed);
    std::vector<rt::Ray> rays;
    for (int k = 0; k < count; ++k) {
        const Vec3 v = random_point(r);
        Vec3 w = random_point(r) - v;
        const int kind = k % 4;
        if (kind == 1) w = {0.0, 0.0, w.z};             // straight up or down
        if (kind == 2) w = {w.x, 0.0, 0.0};             // along x
        if (kind == 3) rays.push_back({{9.0, -1.0, r.uniform(0, 1)}, {1.0, 0.0, 0.0}});  // along a seam of the board
        rays.push_back({v, w});
    }
    return rays;
}

}  // namespace

TEST_SUITE("acceleration") {
    TEST_CASE("the tree finds the same obstacle as the plain scan, ties included") {
        for (const long long count : {3LL, 20LL, 400LL, 5000LL}) {
            const unsigned seed = unsigned(count * 7 + 1);
            CAPTURE(count);
            CAPTURE(seed);
            const rt::Scene scene = tricky_scene(count, seed);
            const rt::Accel accel(scene);
            CHECK(accel.has_tree());  // 16 board boxes and more
            long long hits = 0;
            for (const rt::Ray& ray : random_rays(seed, 4000)) {
                const rt::Obstacle fast = accel.nearest(ray.v, ray.w);
                const rt::Obstacle plain = rt::test::scan(scene, ray.v, ray.w);
                if (fast.object != plain.object || !(fast.t == plain.t)) {
                    CAPTURE(ray.v);
                    CAPTURE(ray.w);
                    FAIL_CHECK("different obstacle");
                }
                hits += plain ? 1 : 0;
            }
            CHECK(hits > 500);  // the rays do meet objects
        }
    }

    TEST_CASE("a tree large enough to be built on several threads agrees with the scan") {
        const rt::Scene scene = rt::test::scene_at("random", 64, 48, {.count = 140000, .seed = 8});
        const rt::Accel accel(scene);
        for (const rt::Ray& ray : random_rays(8, 150)) {
            CHECK(accel.nearest(ray.v, ray.w).object == rt::test::scan(scene, ray.v, ray.w).object);
        }
    }

    TEST_CASE("the any-hit shadow test decides as the nearest-hit rule") {
        const unsigned seed = 99;
        const rt::Scene scene = tricky_scene(2000, seed);
        const rt::Accel accel(scene);
        rt::Random r(seed);
        long long lit = 0, shadowed = 0;
        for (const rt::Ray& ray : random_rays(seed, 3000)) {
            const rt::Obstacle hit = rt::test::scan(scene, ray.v, ray.w);
            if (!hit) continue;
            const Vec3 p = ray.v + hit.t * ray.w;
            const Vec3 light = r.uniform() < 0.5 ? scene.lights[r.next() % scene.lights.size()] : random_point(r);
            const bool plain = rt::light_reaches(scene, light, p, *hit.object);  // no accel in use here
            bool fast;
            {
                const rt::UseAccel use(scene, &accel);
                fast = rt::light_reaches(scene, light, p, *hit.object);
            }
            CAPTURE(p);
            CAPTURE(light);
            CHECK(fast == plain);
            (plain ? lit : shadowed) += 1;
        }
        CHECK(lit > 100);
        CHECK(shadowed > 100);
    }

    TEST_CASE("is_nearest: only for an object of the list, only if nothing is in front") {
        rt::Scene scene = rt::test::scene_at("example4", 64, 48);
        const rt::Accel accel(scene);
        CHECK_FALSE(accel.has_tree());  // three boxes: a list is faster
        const rt::Ray ray = scene.camera.ray(24, 32);
        const rt::Obstacle hit = rt::test::scan(scene, ray.v, ray.w);
        REQUIRE(hit);
        const rt::SceneObject outsider = *hit.object;  // a copy: equal, but not in the list
        for (const rt::Accel* a : {static_cast<const rt::Accel*>(nullptr), &accel}) {
            const rt::UseAccel use(scene, a);
            CHECK(rt::is_nearest(scene, ray.v, ray.w, *hit.object, hit.t));
            CHECK_FALSE(rt::is_nearest(scene, ray.v, ray.w, outsider, hit.t));
            CHECK_FALSE(rt::is_nearest(scene, ray.v, ray.w, *hit.object, rt::inf));
            for (const rt::SceneObject& other : scene.objects)
                if (&other != hit.object) CHECK_FALSE(rt::is_nearest(scene, ray.v, ray.w, other, other.intersect(ray.v, ray.w)));
        }
    }

    TEST_CASE("scaled and moved far away, the tree still agrees with the scan") {
        for (const double scale : {1e-4, 1.0, 1e5})
            for (const Vec3 offset : {Vec3{0, 0, 0}, Vec3{3e4, -1e4, 7}}) {
                CAPTURE(scale);
                CAPTURE(offset);
                const rt::Scene scene = rt::transformed(tricky_scene(600, 5), scale, offset);
                const rt::Accel accel(scene);
                for (const rt::Ray& ray : random_rays(5, 1500)) {
                    const rt::Ray moved{scale * ray.v + offset, scale * ray.w};
                    const rt::Obstacle fast = accel.nearest(moved.v, moved.w);
                    const rt::Obstacle plain = rt::test::scan(scene, moved.v, moved.w);
                    CHECK(fast.object == plain.object);
                }
            }
    }

    TEST_CASE("direction buffers: rays from the camera and the lights in every direction") {
        // Directions of every kind: random, along the axes, on the edges and
        // corners between two or three cube faces (|w_a| == |w_b|).
        std::vector<Vec3> directions;
        rt::Random r(17);
        for (int k = 0; k < 3000; ++k) directions.push_back({r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)});
        for (const double a : {-1.0, 0.0, 1.0})
            for (const double b : {-1.0, 0.0, 1.0})
                for (const double c : {-1.0, -0.5, 0.0, 1.0}) directions.push_back({a, b, c});
        for (const long long count : {40LL, 3000LL}) {
            CAPTURE(count);
            rt::Scene scene = tricky_scene(count, 23);
            // A light inside a box, one on the floor plane, the camera inside a sphere's box.
            scene.add_light({10.5, -1.5, 0.5});
            scene.add_light({3.0, 4.0, 0.0});
            scene.add(rt::Sphere(scene.camera.position() + Vec3{0.5, 0.0, 0.0}, 0.75));
            // Rays that graze a plane: they meet it far away, at a shallow angle.
            for (const rt::SceneObject& o : scene.objects)
                if (const auto* plane = std::get_if<rt::Plane>(&o.shape()))
                    for (const double eps : {1e-2, 1e-4, 1e-7})
                        for (int k = 0; k < 20; ++k) {
                            const Vec3 n = rt::normalize(plane->n);
                            const Vec3 t = rt::normalize(rt::cross(n, {r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)}));
                            directions.push_back(t - eps * n);
                        }
            const rt::Accel accel(scene);
            REQUIRE(accel.buffer_count() == 1 + scene.lights.size());
            std::vector<Vec3> origins = scene.lights;
            origins.push_back(scene.camera.position());
            for (const Vec3& v : origins)
                for (const Vec3& w : directions) {
                    const rt::Obstacle fast = accel.nearest(v, w);
                    const rt::Obstacle plain = rt::test::scan(scene, v, w);
                    CAPTURE(v);
                    CAPTURE(w);
                    CHECK(fast.object == plain.object);
                    if (!plain) continue;
                    CHECK(accel.is_nearest(v, w, *plain.object, plain.t));
                    const rt::SceneObject& other = scene.objects[r.next() % scene.objects.size()];
                    if (&other != plain.object) CHECK_FALSE(accel.is_nearest(v, w, other, other.intersect(v, w)));
                }
        }
    }

    TEST_CASE("a scene of planes only, or of nothing") {
        rt::Scene scene(rt::Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * rt::pi, 16, 12));
        const rt::Accel empty(scene);
        CHECK_FALSE(empty.nearest({0, 0, 0}, {1, 0, 0}));
        scene.add(rt::Plane({-1, 0, 0}, 3.0));
        scene.add(rt::Plane({-2, 0, 0}, 6.0));
        const rt::Accel planes(scene);
        const rt::Obstacle hit = planes.nearest({0, 0, 0}, {1, 0, 0});
        CHECK(hit.object == &scene.objects[0]);
        CHECK(hit.t == 3.0);
    }
}
