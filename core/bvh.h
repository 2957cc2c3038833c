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

#include <cstdint>
#include <utility>
#include <vector>

#include "core/bounds.h"
#include "core/vec3.h"

namespace rt {

// One node: its box in float (rounded outwards, so it still encloses all it
// should; half the memory of double) and either two children or some items.
struct BvhNode {
    float lower[3];
    float upper[3];
    std::uint32_t index;  // inner node: its second child (the first is the next node); leaf: its first item
    std::uint32_t count;  // leaf: how many items (> 0); inner node: 0
};

// A ray v + t*w prepared for many box tests.
struct BoxRay {
    double origin[3];
    double inverse[3];  // 1 / w per axis (+-inf where w is 0)
    int near_side[3];   // 1 where w < 0: the ray meets the upper face first

    BoxRay(const Vec3& v, const Vec3& w);

    // The t at which the ray enters the node's box, if it does so at some
    // t in [0, t_max]; otherwise +inf. The answer errs towards "hit" and
    // towards smaller t: rounding can make the tree visit a node in vain,
    // never skip one it should visit.
    double entry(const BvhNode& node, double t_max) const;
};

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
    std::uint32_t node = 0;
    if (ray.entry(nodes_[0], t_max) == inf) return false;
    for (;;) {
        const BvhNode& n = nodes_[node];
        if (n.count > 0) {
            if (leaf(n.index, n.count)) return true;
        } else {
            std::uint32_t near = node + 1, far = n.index;
            double t_near = ray.entry(nodes_[near], t_max), t_far = ray.entry(nodes_[far], t_max);
            if (t_far < t_near) std::swap(near, far), std::swap(t_near, t_far);
            if (t_near != inf) {
                if (t_far != inf) stack[top++] = {far, t_far};
                node = near;
                continue;
            }
        }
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
