#include "core/fast/bvh.h"

#include "core/parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace rt {

namespace {

// Float bounds that still enclose the double ones.
float round_down(double x) {
    float f = static_cast<float>(x);
    if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}
float round_up(double x) {
    float f = static_cast<float>(x);
    if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

}  // namespace

BoxRay::BoxRay(const Vec3& v, const Vec3& w) {
    for (int k = 0; k < 3; ++k) {
        origin[k] = v[k];
        inverse[k] = 1.0 / w[k];
        near_side[k] = std::signbit(w[k]) ? 1 : 0;
    }
}

namespace {

// A box in float, as the nodes store it.
struct FloatBox {
    float lower[3] = {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                      std::numeric_limits<float>::infinity()};
    float upper[3] = {-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                      -std::numeric_limits<float>::infinity()};

    void extend(const FloatBox& b) {
        for (int k = 0; k < 3; ++k) lower[k] = std::min(lower[k], b.lower[k]), upper[k] = std::max(upper[k], b.upper[k]);
    }
    void extend_point(const float p[3]) {
        for (int k = 0; k < 3; ++k) lower[k] = std::min(lower[k], p[k]), upper[k] = std::max(upper[k], p[k]);
    }
    double half_area() const {
        const double x = double(upper[0]) - lower[0], y = double(upper[1]) - lower[1], z = double(upper[2]) - lower[2];
        return x >= 0.0 && y >= 0.0 && z >= 0.0 ? x * y + y * z + z * x : 0.0;
    }
};

// One item during the build: its box, already rounded outwards to float,
// so that every union the build forms is exact.
struct Ref {
    FloatBox box;
    std::uint32_t item;
    // Twice the centre (the factor 2 does not matter for sorting into bins).
    void centre(float c[3]) const {
        for (int k = 0; k < 3; ++k) c[k] = box.lower[k] + box.upper[k];
    }
};

// What the build knows about a group of refs: the box around them and the
// box around their centres.
struct Group {
    FloatBox box, centres;
    std::size_t count = 0;
    void add(const Ref& r) {
        float c[3];
        r.centre(c);
        box.extend(r.box);
        centres.extend_point(c);
        ++count;
    }
    void add(const Group& g) {
        box.extend(g.box);
        centres.extend(g.centres);
        count += g.count;
    }
};

constexpr int bin_count = 16;
constexpr int max_leaf_size = 4;
constexpr double box_test_cost = 1.0;     // a node's box test, in units of ...
constexpr double object_test_cost = 2.0;  // ... an object's intersect (a function call)
constexpr int cost_model_depth = Bvh::max_depth - 32;  // below: halve by count (log2 N <= 32 more levels)

struct Split {
    int axis = -1;
    int bin = 0;  // refs with bin index < bin go left
    double cost = inf;
    Group left, right;
};

struct Binning {
    int axis;
    double low, scale;
    int bin(const Ref& r) const {
        float c[3];
        r.centre(c);
        return std::clamp(static_cast<int>((double(c[axis]) - low) * scale), 0, bin_count - 1);
    }
};

Binning binning(const Group& g, int axis) {
    const double low = g.centres.lower[axis], extent = double(g.centres.upper[axis]) - low;
    return {axis, low, bin_count / extent};
}

// The cheapest split by the surface area heuristic: the chance that a ray
// meets a child is its area over the parent's; binned on the centres.
Split best_split(const Ref* refs, const Group& group) {
    Split best;
    int widest = 0;
    for (int k = 1; k < 3; ++k)
        if (double(group.centres.upper[k]) - group.centres.lower[k] >
            double(group.centres.upper[widest]) - group.centres.lower[widest])
            widest = k;
    // Binned along the axis of the widest spread only: a third of the work
    // of trying all three, and the benchmarks show no slower rays.
    for (const int axis : {widest}) {
        if (!(group.centres.upper[axis] > group.centres.lower[axis])) continue;
        const Binning b = binning(group, axis);
        Group bins[bin_count];
        for (std::size_t k = 0; k < group.count; ++k) bins[b.bin(refs[k])].add(refs[k]);
        Group right[bin_count];  // right[i]: bins i .. bin_count-1
        right[bin_count - 1] = bins[bin_count - 1];
        for (int i = bin_count - 2; i > 0; --i) right[i] = bins[i], right[i].add(right[i + 1]);
        Group left;
        for (int i = 1; i < bin_count; ++i) {
            left.add(bins[i - 1]);
            if (left.count == 0 || right[i].count == 0) continue;
            const double cost = left.box.half_area() * double(left.count) + right[i].box.half_area() * double(right[i].count);
            if (cost < best.cost) best = {axis, i, cost, left, right[i]};
        }
    }
    return best;
}

// What build() makes of a range of refs: a leaf or an inner node, and its box.
struct Child {
    std::uint32_t child;  // leaf: first item; inner: node number
    std::uint32_t count;  // leaf: item count; inner: 0
    FloatBox box;
};

class Builder {
public:
    // parallel_depth: up to this depth the two halves are built on two threads.
    Builder(std::vector<Ref>& refs, std::vector<BvhNode>& nodes, int parallel_depth)
        : refs_(refs), nodes_(nodes), parallel_depth_(parallel_depth) {}

    Child build(std::size_t begin, const Group& group, int depth) {
        const std::size_t n = group.count, end = begin + n;
        const Child leaf{std::uint32_t(begin), std::uint32_t(n), group.box};
        Group left, right;
        std::size_t middle = begin;
        if (depth < cost_model_depth) {
            const Split split = n > 1 ? best_split(&refs_[begin], group) : Split{};
            const double leaf_cost = double(n) * object_test_cost;
            const double split_cost = box_test_cost + object_test_cost * split.cost / group.box.half_area();
            if (n <= max_leaf_size && !(split_cost < leaf_cost)) return leaf;
            if (split.axis >= 0) {
                const Binning b = binning(group, split.axis);
                auto goes_left = [&](const Ref& r) { return b.bin(r) < split.bin; };
                middle = std::size_t(std::partition(refs_.begin() + begin, refs_.begin() + end, goes_left) - refs_.begin());
                left = split.left, right = split.right;
            }
        } else if (n <= max_leaf_size) {
            return leaf;
        }
        if (middle == begin || middle == end) {  // no useful split: halve by count
            middle = begin + n / 2;
            left = right = Group{};
            for (std::size_t k = begin; k < middle; ++k) left.add(refs_[k]);
            for (std::size_t k = middle; k < end; ++k) right.add(refs_[k]);
        }
        const auto index = std::uint32_t(nodes_.size());
        nodes_.emplace_back();
        Child a, b;
        if (depth < parallel_depth_ && n >= parallel_size) {
            // The two halves own disjoint ranges of refs: build the first on
            // another thread into nodes of its own, then append those. The
            // tree is the same as without threads.
            std::vector<BvhNode> first_nodes;
            first_nodes.reserve(middle - begin);
            Builder first(refs_, first_nodes, parallel_depth_);
            parallel_for(2, 2, [&](int half, int) {
                if (half == 0) a = first.build(begin, left, depth + 1);
                else b = build(middle, right, depth + 1);
            });
            const auto offset = std::uint32_t(nodes_.size());
            for (BvhNode& node : first_nodes)
                for (int c = 0; c < 2; ++c)
                    if (node.count[c] == 0) node.child[c] += offset;
            if (a.count == 0) a.child += offset;
            nodes_.insert(nodes_.end(), first_nodes.begin(), first_nodes.end());
        } else {
            a = build(begin, left, depth + 1);
            b = build(middle, right, depth + 1);
        }
        set_child(nodes_[index], 0, a);
        set_child(nodes_[index], 1, b);
        return {index, 0, group.box};
    }

    static void set_child(BvhNode& node, int c, const Child& child) {
        for (int k = 0; k < 3; ++k) node.lower[k][c] = child.box.lower[k], node.upper[k][c] = child.box.upper[k];
        node.child[c] = child.child;
        node.count[c] = child.count;
    }

private:
    static constexpr std::size_t parallel_size = 1 << 16;  // smaller groups: a thread costs more than it saves

    std::vector<Ref>& refs_;
    std::vector<BvhNode>& nodes_;
    int parallel_depth_;
};

// 2^depth threads for the processor's cores (at most 8).
int parallel_depth() {
    const unsigned cores = std::thread::hardware_concurrency();
    int depth = 0;
    while (depth < 3 && (2u << depth) <= cores) ++depth;
    return depth;
}

}  // namespace

Bvh::Bvh(const std::vector<Bounds>& boxes) {
    if (boxes.empty()) return;
    std::vector<Ref> refs(boxes.size());
    Group all;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        for (int a = 0; a < 3; ++a)
            refs[k].box.lower[a] = round_down(boxes[k].lower[a]), refs[k].box.upper[a] = round_up(boxes[k].upper[a]);
        refs[k].item = std::uint32_t(k);
        all.add(refs[k]);
    }
    nodes_.reserve(boxes.size());
    const Child root = Builder(refs, nodes_, parallel_depth()).build(0, all, 0);
    if (root.count > 0) {
        // All in one leaf: a root node with that leaf and an empty box, which no ray enters.
        nodes_.emplace_back();
        Builder::set_child(nodes_[0], 0, root);
        Builder::set_child(nodes_[0], 1, Child{0, 0, FloatBox{}});
    }
    nodes_.shrink_to_fit();
    items_.resize(refs.size());
    for (std::size_t k = 0; k < refs.size(); ++k) items_[k] = refs[k].item;
}

}  // namespace rt
