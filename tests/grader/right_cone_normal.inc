// A right answer to exercise 16, for the fixtures whose file (cone.cpp) has another
// exercise wrong or solved another way: included, so that each of them
// differs from the others only where it means to.
// Exercise 16, right: the base by the height, else the gradient of cos² |x|² - (x·a)².
Vec3 Cone::get_normal(const Vec3& p) const {
    const double k = std::cos(angle) * std::cos(angle);
    const Vec3 x = p - apex;
    const double h = dot(x, a);
    if (std::fabs(h - height) < 1e-9 * height) return a;
    return normalize(k * x - h * a);
}
