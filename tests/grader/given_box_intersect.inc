// The given Box::intersect of reference/box.cpp (the slab test), for the
// test fixtures that replace box.cpp to change Box::get_normal.
double Box::intersect(const Vec3& v, const Vec3& w) const {
    double tmin = -inf;
    double tmax = inf;
    for (int i = 0; i < 3; ++i) {
        if (w[i] == 0.0) {
            if (v[i] <= lower[i] || upper[i] <= v[i]) return inf;
            continue;
        }
        const double tp = (lower[i] - v[i]) / w[i];
        const double tq = (upper[i] - v[i]) / w[i];
        tmin = std::max(tmin, std::min(tp, tq));
        tmax = std::min(tmax, std::max(tp, tq));
    }
    if (tmin <= tmax && 0.0 < tmin) return tmin;
    return inf;
}
