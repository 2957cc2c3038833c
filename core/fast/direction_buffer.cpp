#include "core/fast/direction_buffer.h"

#include <algorithm>
#include <cmath>
#include <variant>

namespace rt {

namespace {

constexpr int R = DirectionBuffer::resolution;

// Face f = 2 * axis + (1 if the ray runs towards -axis). On a face, a
// direction w has the coordinates u = w_b / |w_a| and v = w_c / |w_a| in
// [-1, 1], where a is the face's axis and b, c are the other two.
int axis_b(int a) { return (a + 1) % 3; }
int axis_c(int a) { return (a + 2) % 3; }

// Rounding in the few operations below is far smaller than this margin.
double widened(double u, double direction) { return u + direction * 1e-9 * (1.0 + std::fabs(u)); }

// The range of x_b / x_a over the box lo..hi (relative to the origin), for
// the part of the box with x_a > 0: lo_a, hi_a the box's extent along a.
void ratio_range(double lo_a, double hi_a, double lo_b, double hi_b, double& low, double& high) {
    low = lo_b >= 0.0 ? lo_b / hi_a : (lo_a > 0.0 ? lo_b / lo_a : -inf);
    high = hi_b <= 0.0 ? hi_b / hi_a : (lo_a > 0.0 ? hi_b / lo_a : inf);
    low = widened(low, -1.0);
    high = widened(high, 1.0);
}

}  // namespace

template <class Cell>
void DirectionBuffer::box_cells(const Bounds& box, Cell&& cell) const {
    const Vec3 lo = box.lower - origin_, hi = box.upper - origin_;
    if (!is_finite(lo) || !is_finite(hi)) {  // out of double's range: in every cell, to be safe
        for (std::size_t c = 0; c < std::size_t(6 * R * R); ++c) cell(c);
        return;
    }
    for (int face = 0; face < 6; ++face) {
        const int a = face / 2, b = axis_b(a), c = axis_c(a);
        // Seen from a -a face, the box's extent along a is mirrored.
        const double lo_a = face % 2 == 0 ? lo[a] : -hi[a];
        const double hi_a = face % 2 == 0 ? hi[a] : -lo[a];
        if (!(hi_a > 0.0)) continue;  // the box lies behind this face
        double u0, u1, v0, v1;
        ratio_range(lo_a, hi_a, lo[b], hi[b], u0, u1);
        ratio_range(lo_a, hi_a, lo[c], hi[c], v0, v1);
        if (u0 > 1.0 || u1 < -1.0 || v0 > 1.0 || v1 < -1.0) continue;
        const int i0 = cell_of(std::max(u0, -1.0)), i1 = cell_of(std::min(u1, 1.0));
        const int j0 = cell_of(std::max(v0, -1.0)), j1 = cell_of(std::min(v1, 1.0));
        for (int i = i0; i <= i1; ++i)
            for (int j = j0; j <= j1; ++j) cell(std::size_t((face * R + i) * R + j));
    }
}

template <class Cell>
void DirectionBuffer::plane_cells(const Plane& plane, Cell&& cell) const {
    // A ray from the origin meets the plane only if the origin lies on the
    // side n points to, and only in directions w with n·w < 0.
    const double side = dot(plane.n, origin_) + plane.d;
    const double scale = std::fabs(plane.d) + norm(plane.n) * norm(origin_);
    if (side < -1e-9 * scale) return;
    const double margin = 1e-9 * norm(plane.n) * std::sqrt(3.0);
    for (int face = 0; face < 6; ++face) {
        const int a = face / 2, b = axis_b(a), c = axis_c(a);
        const double s = face % 2 == 0 ? 1.0 : -1.0;
        // The cell's rays are the positive combinations of its four corner
        // directions (s, u, v) in face coordinates, so n·w < 0 somewhere in
        // the cell iff at some corner; n·(s, u, v) = s n_a + u n_b + v n_c
        // is smallest at the corner where each of the two terms is.
        for (int i = 0; i < R; ++i) {
            const double u0 = -1.0 + 2.0 * i / R, u1 = -1.0 + 2.0 * (i + 1) / R;
            const double row = s * plane.n[a] + std::min(u0 * plane.n[b], u1 * plane.n[b]);
            for (int j = 0; j < R; ++j) {
                const double v0 = -1.0 + 2.0 * j / R, v1 = -1.0 + 2.0 * (j + 1) / R;
                if (row + std::min(v0 * plane.n[c], v1 * plane.n[c]) < margin) cell(std::size_t((face * R + i) * R + j));
            }
        }
    }
}

DirectionBuffer::DirectionBuffer(const Vec3& origin, const Scene& scene, const std::vector<Bounds>& boxes,
                                 std::size_t longest_list)
    : origin_(origin) {
    // Two passes over the objects, in list order: count each cell's
    // objects, then write them into one array (no allocation per cell).
    auto for_each_object = [&](auto&& visit) {
        for (std::size_t k = 0; k < scene.objects.size(); ++k) {
            auto cell = [&](std::size_t c) { visit(c, k); };
            if (const auto* plane = std::get_if<Plane>(&scene.objects[k].shape())) plane_cells(*plane, cell);
            else box_cells(boxes[k], cell);
        }
    };
    const std::size_t cells = std::size_t(6 * R * R);
    std::vector<std::uint32_t> count(cells, 0);
    for_each_object([&](std::size_t c, std::size_t) { ++count[c]; });
    too_long_.assign(cells, 0);
    first_.assign(cells + 1, 0);
    for (std::size_t c = 0; c < cells; ++c) {
        if (count[c] > longest_list) too_long_[c] = 1, count[c] = 0;
        first_[c + 1] = first_[c] + count[c];
    }
    entries_.resize(first_[cells]);
    std::vector<std::uint32_t> next(first_.begin(), first_.end() - 1);
    for_each_object([&](std::size_t c, std::size_t k) {
        if (!too_long_[c]) entries_[next[c]++] = &scene.objects[k];
    });
}

DirectionBuffer::Candidates DirectionBuffer::candidates(const Vec3& w) const {
    if (!is_finite(w)) return {};  // unknown: let the whole scene answer
    const double x = std::fabs(w.x), y = std::fabs(w.y), z = std::fabs(w.z);
    const int a = (x >= y && x >= z) ? 0 : (y >= z ? 1 : 2);
    const double major = std::fabs(w[a]);
    if (!(major > 0.0)) return {};  // the zero vector has no direction
    const int face = 2 * a + (w[a] < 0.0 ? 1 : 0);
    const std::size_t cell = std::size_t((face * R + cell_of(w[axis_b(a)] / major)) * R + cell_of(w[axis_c(a)] / major));
    if (too_long_[cell]) return {};
    return {entries_.data() + first_[cell], entries_.data() + first_[cell + 1], true};
}

}  // namespace rt
