#include "core/bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

struct Ref {
    Bounds box;
    Vec3 centre;
    std::uint32_t item;
};

constexpr int bin_count = 16;
constexpr int max_leaf_size = 4;
constexpr double box_test_cost = 1.0;   // a node's box test, in units of ...
constexpr double object_test_cost = 2.0;  // ... an object's intersect (a function call)
constexpr int cost_model_depth = Bvh::max_depth - 32;  // below: halve by count (log2 N <= 32 more levels)

struct Split {
    int axis = -1;
    int bin = 0;  // refs with bin index < bin go left
    double cost = inf;
};

int bin_of(double c, double low, double scale) {
    return std::clamp(static_cast<int>((c - low) * scale), 0, bin_count - 1);
}

// The cheapest split by the surface area heuristic: the chance that a ray
// meets a child is its area over the parent's; binned on the centres.
Split best_split(const Ref* refs, std::size_t n, const Bounds& centres) {
    Split best;
    for (int axis = 0; axis < 3; ++axis) {
        const double extent = centres.upper[axis] - centres.lower[axis];
        if (!(extent > 0.0)) continue;
        const double scale = bin_count / extent;
        Bounds bins[bin_count];
        std::size_t counts[bin_count] = {};
        for (std::size_t k = 0; k < n; ++k) {
            const int b = bin_of(refs[k].centre[axis], centres.lower[axis], scale);
            bins[b].extend(refs[k].box);
            ++counts[b];
        }
        double right_area[bin_count];
        std::size_t right_count[bin_count];
        Bounds right;
        std::size_t count = 0;
        for (int b = bin_count - 1; b > 0; --b) {
            right.extend(bins[b]);
            count += counts[b];
            right_area[b] = right.half_area();
            right_count[b] = count;
        }
        Bounds left;
        count = 0;
        for (int b = 1; b < bin_count; ++b) {
            left.extend(bins[b - 1]);
            count += counts[b - 1];
            if (count == 0 || right_count[b] == 0) continue;
            const double cost = left.half_area() * double(count) + right_area[b] * double(right_count[b]);
            if (cost < best.cost) best = {axis, b, cost};
        }
    }
    return best;
}

// What build() makes of a range of refs: a leaf or an inner node, and its box.
struct Child {
    std::uint32_t child;  // leaf: first item; inner: node number
    std::uint32_t count;  // leaf: item count; inner: 0
    Bounds box;
};

class Builder {
public:
    Builder(std::vector<Ref>& refs, std::vector<BvhNode>& nodes) : refs_(refs), nodes_(nodes) {}

    Child build(std::size_t begin, std::size_t end, int depth) {
        Bounds box, centres;
        for (std::size_t k = begin; k < end; ++k) box.extend(refs_[k].box), centres.extend(refs_[k].centre);
        const std::size_t n = end - begin;
        const Child leaf{std::uint32_t(begin), std::uint32_t(n), box};
        std::size_t middle = begin;
        if (depth < cost_model_depth) {
            const Split split = n > 1 ? best_split(&refs_[begin], n, centres) : Split{};
            const double leaf_cost = double(n) * object_test_cost;
            const double split_cost = box_test_cost + object_test_cost * split.cost / box.half_area();
            if (n <= max_leaf_size && !(split_cost < leaf_cost)) return leaf;
            if (split.axis >= 0) middle = partition(begin, end, split, centres);
        } else if (n <= max_leaf_size) {
            return leaf;
        }
        if (middle == begin || middle == end) middle = begin + n / 2;  // no useful split: halve by count
        const auto index = std::uint32_t(nodes_.size());
        nodes_.emplace_back();
        const Child a = build(begin, middle, depth + 1);
        const Child b = build(middle, end, depth + 1);
        set_child(nodes_[index], 0, a);
        set_child(nodes_[index], 1, b);
        return {index, 0, box};
    }

    static void set_child(BvhNode& node, int c, const Child& child) {
        for (int k = 0; k < 3; ++k) {
            node.lower[k][c] = round_down(child.box.lower[k]);
            node.upper[k][c] = round_up(child.box.upper[k]);
        }
        node.child[c] = child.child;
        node.count[c] = child.count;
    }

private:
    std::size_t partition(std::size_t begin, std::size_t end, const Split& split, const Bounds& centres) {
        const double low = centres.lower[split.axis];
        const double scale = bin_count / (centres.upper[split.axis] - low);
        auto goes_left = [&](const Ref& r) { return bin_of(r.centre[split.axis], low, scale) < split.bin; };
        return std::size_t(std::partition(refs_.begin() + begin, refs_.begin() + end, goes_left) - refs_.begin());
    }

    std::vector<Ref>& refs_;
    std::vector<BvhNode>& nodes_;
};

}  // namespace

Bvh::Bvh(const std::vector<Bounds>& boxes) {
    if (boxes.empty()) return;
    std::vector<Ref> refs(boxes.size());
    for (std::size_t k = 0; k < boxes.size(); ++k) refs[k] = {boxes[k], boxes[k].centre(), std::uint32_t(k)};
    nodes_.reserve(boxes.size());
    const Child root = Builder(refs, nodes_).build(0, refs.size(), 0);
    if (root.count > 0) {
        // All in one leaf: a root node with that leaf and an empty box, which no ray enters.
        nodes_.emplace_back();
        Builder::set_child(nodes_[0], 0, root);
        Builder::set_child(nodes_[0], 1, Child{0, 0, Bounds{}});
    }
    nodes_.shrink_to_fit();
    items_.resize(refs.size());
    for (std::size_t k = 0; k < refs.size(); ++k) items_[k] = refs[k].item;
}

}  // namespace rt
