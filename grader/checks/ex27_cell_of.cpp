// Exercise 27: cell_of(grid, p), the cell that holds the point p:
// floor((p - box.lower) / cell_size) along each axis, kept inside 0 .. n - 1.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/grid.h"
#include "grader/checks/check_support.h"

namespace rt::grader {
namespace {

// A grid of 4 x 5 x 2 cells over the box (-2, 0, 1) .. (2, 10, 2): cells of
// 1 x 2 x 0.5. Its cells hold nothing: cell_of needs only the numbers.
Grid small_grid() {
    Grid g;
    g.box = Bounds{{-2, 0, 1}, {2, 10, 2}};
    g.nx = 4, g.ny = 5, g.nz = 2;
    g.cell_size = {1, 2, 0.5};
    g.cells.assign(std::size_t(g.nx) * g.ny * g.nz, {});
    return g;
}

bool same(const Cell& a, const Cell& b) { return a.i == b.i && a.j == b.j && a.k == b.k; }
std::string show_cell(const Cell& c) {
    return "(" + std::to_string(c.i) + ", " + std::to_string(c.j) + ", " + std::to_string(c.k) + ")";
}

// The mistakes, each as the student would have computed the cell.
int unclamped(double x, double lower, double size) { return int(std::floor((x - lower) / size)); }
int from_origin(double x, double size, int n) { return std::clamp(int(std::floor(x / size)), 0, n - 1); }
int times_size(double x, double lower, double size, int n) { return std::clamp(int(std::floor((x - lower) * size)), 0, n - 1); }
int clamped_to_n(double x, double lower, double size, int n) { return std::clamp(int(std::floor((x - lower) / size)), 0, n); }
int rounded(double x, double lower, double size, int n) { return std::clamp(int(std::lround((x - lower) / size)), 0, n - 1); }

std::string_view diagnose(const Grid& g, const Vec3& p, const Cell& got) {
    const double* lower = &g.box.lower.x;
    const double* size = &g.cell_size.x;
    const int n[3] = {g.nx, g.ny, g.nz};
    const int mine[3] = {got.i, got.j, got.k};
    struct Mistake {
        std::string_view hint;
        int (*index)(double, double, double, int);
    };
    const Mistake mistakes[] = {
        {"ex27.hint.not_clamped", [](double x, double l, double s, int) { return unclamped(x, l, s); }},
        {"ex27.hint.clamped_to_n", clamped_to_n},
        {"ex27.hint.rounded", rounded},
        {"ex27.hint.from_origin", [](double x, double, double s, int count) { return from_origin(x, s, count); }},
        {"ex27.hint.times_size", times_size},
    };
    for (const Mistake& m : mistakes) {
        bool fits = true;
        for (int a = 0; a < 3 && fits; ++a) fits = mine[a] == m.index(p[a], lower[a], size[a], n[a]);
        if (fits) return m.hint;
    }
    // The axes mixed up: x's index from y's numbers, or the cells counted along another axis.
    const Cell right = judge_cell_of(g, p);
    if (got.i == right.j && got.j == right.i && got.k == right.k) return "ex27.hint.axes";
    return "ex27.hint.wrong";
}

void expect_cell(const Grid& g, const Vec3& p, const std::string& which = {}) {
    const Cell expected = judge_cell_of(g, p);
    const Cell got = cell_of(g, p);
    if (same(got, expected)) return;
    const std::string prefix = which.empty() ? std::string() : which + ": ";
    fail_check(diagnose(g, p, got), prefix + tr("ex27.given", {{"p", show_vector(p)}}) + ": " +
                                        expected_got(show_cell(expected), show_cell(got)));
}

}  // namespace

TEST_SUITE("ex27") {
    TEST_CASE("ex27.implemented") {
        const Grid g = small_grid();
        for (const Vec3& p : {Vec3{1.5, 9, 1.75}, Vec3{0.5, 5, 1.25}})
            if (!same(cell_of(g, p), Cell{0, 0, 0})) return;
        fail_check("ex27.hint.not_implemented", tr("common.stub_answer", {{"function", "cell_of"}, {"value", "(0, 0, 0)"}}));
    }

    TEST_CASE("ex27.inside") {
        const Grid g = small_grid();
        expect_cell(g, {-1.5, 1, 1.25});  // the first cell along every axis: (0, 0, 0)
        expect_cell(g, {1.5, 9, 1.75});   // the last: (3, 4, 1)
        expect_cell(g, {0.2, 4.9, 1.6});  // (2, 2, 1)
        expect_cell(g, {-0.7, 7.1, 1.1}); // (1, 3, 0)
    }

    TEST_CASE("ex27.on_walls") {
        // A point on the wall between two cells belongs to the upper one
        // (floor); the grid's upper faces belong to the last cell.
        const Grid g = small_grid();
        expect_cell(g, {0, 4, 1.5});   // (2, 2, 1)
        expect_cell(g, {-2, 0, 1});    // the lower corner: (0, 0, 0)
        expect_cell(g, {2, 10, 2});    // the upper corner: (3, 4, 1)
        expect_cell(g, {-1, 2, 1.5});  // (1, 1, 1)
    }

    TEST_CASE("ex27.outside") {
        // Points beside the grid get the nearest cell: every index kept in 0 .. n - 1.
        const Grid g = small_grid();
        expect_cell(g, {-5, 5, 1.5});   // left of it: (0, 2, 1)
        expect_cell(g, {7, -3, 0});     // (3, 0, 0)
        expect_cell(g, {0.5, 25, 9});   // (2, 4, 1)
        expect_cell(g, {-2.5, -0.5, 0.75});  // just below the lower corner: (0, 0, 0)
    }

    TEST_CASE("ex27.random_points") {
        Random rng("ex27.random_points");
        const int count = 100;
        for (int k = 0; k < count; ++k) {
            Grid g;
            const Vec3 lower = rng.in_cube(100.0);
            g.nx = int(rng.uniform(1, 30)), g.ny = int(rng.uniform(1, 30)), g.nz = int(rng.uniform(1, 30));
            g.cell_size = {rng.log_uniform(0.01, 10), rng.log_uniform(0.01, 10), rng.log_uniform(0.01, 10)};
            g.box = Bounds{lower, lower + Vec3{g.nx * g.cell_size.x, g.ny * g.cell_size.y, g.nz * g.cell_size.z}};
            g.cells.assign(std::size_t(g.nx) * g.ny * g.nz, {});
            // Mostly inside, some beside the grid.
            const Vec3 span = g.box.size();
            const Vec3 p = lower + Vec3{rng.uniform(-0.2, 1.2) * span.x, rng.uniform(-0.2, 1.2) * span.y,
                                        rng.uniform(-0.2, 1.2) * span.z};
            expect_cell(g, p, random_case(k, count));
        }
    }
}

}  // namespace rt::grader
