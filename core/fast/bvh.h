// The bounding volume hierarchy (BVH): a binary tree of boxes over the
// bounded objects of a scene.
//
// The root's box encloses every object; each inner node splits its objects
// into two groups with a box each, down to leaves of a few objects. A ray
// that misses a node's box cannot hit anything below it, so a search visits
// about log2(N) nodes instead of asking all N objects.
//
// The tree only decides which objects need not be asked. It never computes a
// hit itself: the objects' own intersect() (your exercise code) does that.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <limits>
#include <utility>
#include <vector>

#include "core/fast/bounds.h"
#include "core/vec3.h"

namespace rt {

// One inner node: the boxes of its two children, in float (rounded
// outwards, so they still enclose all they should; half the memory of
// double), axis by axis, so that both children are tested together. The
// node fills one 64-byte cache line.
struct BvhNode {
    float lower[3][2];       // lower[axis][child]
    float upper[3][2];       // upper[axis][child]
    std::uint32_t child[2];  // inner child: its node number; leaf child: its first item
    std::uint32_t count[2];  // leaf child: how many items (> 0); inner child: 0
};

// A ray v + t*w prepared for many box tests.
struct BoxRay {
    double origin[3];
    double inverse[3];  // 1 / w per axis (+-inf where w is 0)
    int near_side[3];   // 1 where w < 0: the ray meets the upper face first

    BoxRay(const Vec3& v, const Vec3& w);

    // For both children of the node: the t at which the ray enters the
    // child's box, if it does so at some t in [0, t_max]; otherwise NaN (so
    // that every comparison with it is false). The test errs towards "hit"
    // and towards smaller t: rounding can make the tree visit a box in vain,
    // never skip one it should visit.
    void entries(const BvhNode& node, double t_max, double t[2]) const;
};

// The interval widening that makes the box test safe: (b - o) * (1/w) is
// rounded three times, so it lies within a factor (1 +- 3u) of the exact
// value (u = 2^-53; pbrt's gamma(3)); the test widens by twice that.
inline constexpr double box_test_gamma3 = (3.0 * 0x1.0p-53) / (1.0 - 3.0 * 0x1.0p-53);
inline constexpr double box_test_widening = 1.0 + 2.0 * box_test_gamma3;  // for the exit t
inline constexpr double box_test_narrowing = 1.0 - 2.0 * box_test_gamma3;  // for the entry t (no division)

// Plain scalar code: a version with GCC/Clang vector types (both children in
// one SSE2/NEON instruction) measured no faster (bench/kernels, example5:
// 93 ns against 90 ns per camera ray), so the simpler code stays.
inline void BoxRay::entries(const BvhNode& node, double t_max, double t[2]) const {
    double enter[2] = {0.0, 0.0};
    double leave[2] = {t_max, t_max};
    for (int k = 0; k < 3; ++k) {
        const float* near = near_side[k] ? node.upper[k] : node.lower[k];
        const float* far = near_side[k] ? node.lower[k] : node.upper[k];
        for (int c = 0; c < 2; ++c) {
            const double t0 = (double(near[c]) - origin[k]) * inverse[k];
            const double t1 = (double(far[c]) - origin[k]) * inverse[k];
            // Written so that a NaN (0 * inf: the ray lies in a face's plane)
            // changes nothing: that axis then does not limit the interval.
            enter[c] = t0 > enter[c] ? t0 : enter[c];
            leave[c] = t1 < leave[c] ? t1 : leave[c];
        }
    }
    for (int c = 0; c < 2; ++c)
        t[c] = enter[c] <= leave[c] * box_test_widening ? enter[c] * box_test_narrowing
                                                        : std::numeric_limits<double>::quiet_NaN();
}

class Bvh {
public:
    // The deepest tree the traversal's fixed stack allows; the build keeps
    // below it by splitting in the middle where the cost model would not.
    static constexpr int max_depth = 128;

    Bvh() = default;

    // Builds the tree over the boxes, in O(N log N); item k is boxes[k].
    explicit Bvh(const std::vector<Bounds>& boxes);

    bool empty() const { return nodes_.empty(); }
    std::size_t node_count() const { return nodes_.size(); }

    // The item numbers in leaf order: a leaf holds items()[first .. first+count).
    const std::vector<std::uint32_t>& items() const { return items_; }

    // Calls leaf(first, count) for every leaf whose box the ray enters at a
    // t <= t_max, nearer leaves first. t_max is read again after every leaf,
    // so `leaf` may lower it (the nearest hit so far) to cut off farther nodes.
    // Stops and returns true as soon as `leaf` returns true.
    template <class Leaf>
    bool traverse(const BoxRay& ray, const double& t_max, Leaf&& leaf) const;

private:
    std::vector<BvhNode> nodes_;
    std::vector<std::uint32_t> items_;
};

template <class Leaf>
bool Bvh::traverse(const BoxRay& ray, const double& t_max, Leaf&& leaf) const {
    if (nodes_.empty()) return false;
    struct Pending {
        std::uint32_t node;
        double entry;
    };
    Pending stack[max_depth];
    int top = 0;
    std::uint32_t node = 0;  // the root's box is its children's boxes
    for (;;) {
        const BvhNode& n = nodes_[node];
        double t[2];
        ray.entries(n, t_max, t);
        const int first = t[1] < t[0] ? 1 : 0;  // the nearer child first
        bool descend = false;
        for (int k = 0; k < 2; ++k) {
            const int c = k == 0 ? first : 1 - first;
            if (!(t[c] <= t_max)) continue;  // missed, or farther than a hit found meanwhile
            if (n.count[c] > 0) {
                if (leaf(n.child[c], n.count[c])) return true;
            } else if (!descend) {
                descend = true;
                node = n.child[c];
            } else {
                stack[top++] = {n.child[c], t[c]};
            }
        }
        if (descend) continue;
        // Take the next node put aside, unless a nearer hit has been found since.
        for (;;) {
            if (top == 0) return false;
            const Pending p = stack[--top];
            if (p.entry <= t_max) {
                node = p.node;
                break;
            }
        }
    }
}

}  // namespace rt
