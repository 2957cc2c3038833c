// A right answer to exercise 23 (Fresnel), for the fixtures of glass.cpp.
double reflectance(double cos_i, double eta) {
    const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if (k <= 0.0) return 1.0;
    const double cos_t = std::sqrt(k);
    const double r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const double r_p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return (r_s * r_s + r_p * r_p) / 2.0;
}
