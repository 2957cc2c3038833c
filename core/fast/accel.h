// The prepared scene: what render() builds once so that the search for the
// nearest obstacle does not have to ask every object for every ray.
//
// - Planes are unbounded: they stay in a list of their own and are asked
//   for every ray (a plane test is a few multiplications).
// - Spheres and boxes go into a bounding volume hierarchy (bvh.h) once there
//   are enough of them for it to pay; a handful stay in a plain list.
//
// The answers are exactly those of the plain scan in tracer.cpp, for any
// correct intersect() (one whose hit point lies on the object, up to
// rounding): the smallest t, and on equal t the object listed first. The
// tests in tests/perf/ compare the two on every scene, pixel for pixel.
#pragma once

#include <cstdint>
#include <vector>

#include "core/fast/bvh.h"
#include "core/fast/direction_buffer.h"
#include "core/scene.h"
#include "core/tracer.h"

namespace rt {

class Accel {
public:
    // Below this many spheres and boxes a plain list is faster than a tree
    // (measured with bench/kernels: the tree's box tests cost more than the
    // few intersect calls they save).
    static constexpr std::size_t min_tree_size = 8;

    // From min_buffered_objects objects up to max_buffered_objects spheres and
    // boxes, and up to max_buffered_lights lights, the camera and every light
    // get a direction buffer (core/fast/direction_buffer.h) for the rays that
    // start there. (With fewer objects, looking up the cell costs more than
    // the one or two intersect calls it could save: example1 and example2
    // render faster without.) With a tree, a buffer cell listing more than
    // longest_buffer_list objects leaves its rays to the tree.
    static constexpr std::size_t min_buffered_objects = 4;
    static constexpr std::size_t max_buffered_objects = 4096;
    static constexpr std::size_t max_buffered_lights = 16;
    static constexpr std::size_t longest_buffer_list = 16;

    explicit Accel(const Scene& scene);
    Accel(const Accel&) = delete;
    Accel& operator=(const Accel&) = delete;

    // The same answer as the plain scan over scene.objects.
    Obstacle nearest(const Vec3& v, const Vec3& w) const;

    // True if `self`, met at t_self, is the nearest obstacle on the ray: no
    // object meets it before t_self, nor at t_self if listed before `self`.
    // Stops at the first object that does ("any hit").
    bool is_nearest(const Vec3& v, const Vec3& w, const SceneObject& self, double t_self) const;

    bool has_tree() const { return !tree_.empty(); }
    std::size_t buffer_count() const { return buffers_.size(); }

private:
    std::vector<const Plane*> planes_;           // every plane, in list order
    std::vector<const SceneObject*> plane_objects_;
    std::vector<const SceneObject*> bounded_;    // spheres and boxes in tree (leaf) order, or list order
    std::vector<SceneObject> leaf_objects_;      // with a tree: copies of bounded_, side by side
    Bvh tree_;                                   // empty when the list is short
    std::vector<DirectionBuffer> buffers_;       // for the rays from the camera and from each light

    void make_buffers(const Scene& scene, const std::vector<Bounds>& boxes);
    void make_tree(const std::vector<Bounds>& boxes);

    // The buffer for rays starting at v, if there is one.
    const DirectionBuffer* buffer_at(const Vec3& v) const {
        for (const DirectionBuffer& b : buffers_)
            if (b.origin() == v) return &b;
        return nullptr;
    }
};

// Makes nearest_obstacle() and is_nearest() of tracer.h use `accel` for
// `scene` on the calling thread while this object lives. The exercise
// functions pass a `const Scene&` from call to call and cannot carry the
// prepared scene; this is how it reaches the search. With accel == nullptr
// the plain scan is used (the brute-force path of the benchmarks).
class UseAccel {
public:
    UseAccel(const Scene& scene, const Accel* accel);
    ~UseAccel();
    UseAccel(const UseAccel&) = delete;
    UseAccel& operator=(const UseAccel&) = delete;

private:
    const Scene* previous_scene_;
    const Accel* previous_accel_;
};

// The accel in use for `scene` on this thread, or nullptr.
const Accel* accel_for(const Scene& scene);

}  // namespace rt
