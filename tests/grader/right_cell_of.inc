// A right answer to exercise 27, for the fixtures whose file (grid.cpp) has
// another exercise wrong or solved another way.
Cell cell_of(const Grid& grid, const Vec3& p) {
    const int n[3] = {grid.nx, grid.ny, grid.nz};
    int c[3];
    for (int a = 0; a < 3; ++a) {
        const double cells = std::floor((p[a] - grid.box.lower[a]) / grid.cell_size[a]);
        c[a] = cells < 0.0 ? 0 : (cells >= n[a] ? n[a] - 1 : int(cells));
        if (std::isnan(cells)) c[a] = 0;
    }
    return {c[0], c[1], c[2]};
}
