// A right answer to exercise 28, for the fixtures of grid.cpp.
void fill_grid(Grid& grid, const Scene& scene) {
    for (std::size_t place = 0; place < scene.objects.size(); ++place) {
        const std::optional<Bounds> box = bounds_of(scene.objects[place]);
        if (!box) continue;
        const Cell low = cell_of(grid, box->lower), high = cell_of(grid, box->upper);
        for (int k = low.k; k <= high.k; ++k)
            for (int j = low.j; j <= high.j; ++j)
                for (int i = low.i; i <= high.i; ++i) grid.objects_in({i, j, k}).push_back(int(place));
    }
}
