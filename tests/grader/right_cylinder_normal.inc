// A right answer to exercise 13, for the fixtures whose file (cylinder.cpp) has another
// exercise wrong or solved another way: included, so that each of them
// differs from the others only where it means to.
// Exercise 13, right: the lid by the height, else across the axis.
Vec3 Cylinder::get_normal(const Vec3& p) const {
    const double h = dot(p - c, a);
    if (std::fabs(h - h0) < 1e-9 * (h1 - h0)) return -a;
    if (std::fabs(h - h1) < 1e-9 * (h1 - h0)) return a;
    return normalize(p - c - h * a);
}
