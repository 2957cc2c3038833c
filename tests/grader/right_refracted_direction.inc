// A right answer to exercise 22, for the fixtures whose file (glass.cpp) has
// another exercise wrong or solved another way: included, so that each of
// them differs from the others only where it means to.
Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta) {
    const double cos_i = dot(n, c);
    const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);  // cos² of the angle out
    if (k < 0.0) return {0.0, 0.0, 0.0};
    return -eta * c + (eta * cos_i - std::sqrt(k)) * n;
}
