// Reference solution of exercises 22, 23 and 24: glass (sheet 12).
#include <algorithm>
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

namespace {

// sin² of the angle of the refracted ray, by Snell's law: eta² sin²(angle in).
// 1 - cos² is written (1 - cos)(1 + cos), which keeps its digits for a ray
// that falls almost straight onto the surface (cos close to 1).
double refracted_sin2(double cos_i, double eta) { return eta * eta * ((1.0 - cos_i) * (1.0 + cos_i)); }

}  // namespace

// Exercise 22. Split c into its part along n, cos_i n, and the part across
// it, c - cos_i n, of length sin_i. The refracted direction d runs against n
// with cos_t, and across it opposite to c's part, eta times as long (Snell):
//     d = -eta (c - cos_i n) - cos_t n = -eta c + (eta cos_i - cos_t) n.
// Its length is sqrt(sin_t² + cos_t²) = 1. When eta sin_i > 1 there is no
// angle with that sine: all the light is reflected.
Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta) {
    const Vec3 none{0.0, 0.0, 0.0};
    if (!(eta > 0.0) || !std::isfinite(eta)) return none;  // no such material: no refracted ray
    const double cos_i = std::clamp(dot(n, c), 0.0, 1.0);  // rounding may put it a hair outside
    const double sin2_t = refracted_sin2(cos_i, eta);
    if (!(sin2_t <= 1.0)) return none;  // total internal reflection (or NaN input)
    const double cos_t = std::sqrt(1.0 - sin2_t);
    const Vec3 d = -eta * c + (eta * cos_i - cos_t) * n;
    return is_finite(d) ? d : none;  // c or n not unit vectors, far too long
}

// Exercise 23. Fresnel's equations: the amplitudes reflected for light
// polarised across (s) and along (p) the plane of incidence,
//     r_s = (n1 cos_i - n2 cos_t) / (n1 cos_i + n2 cos_t),
//     r_p = (n2 cos_i - n1 cos_t) / (n2 cos_i + n1 cos_t),
// divided through by n2 so that only eta = n1/n2 appears. The energy is the
// square of the amplitude; unpolarised light is half of each.
double reflectance(double cos_i_in, double eta) {
    if (!(eta > 0.0) || !std::isfinite(eta)) return 1.0;  // no such material: nothing gets through
    const double cos_i = std::clamp(cos_i_in, 0.0, 1.0);
    if (!(cos_i > 0.0)) return 1.0;  // grazing (or NaN): all of it reflected, the limit of the formulas
    const double sin2_t = refracted_sin2(cos_i, eta);
    if (!(sin2_t < 1.0)) return 1.0;  // total internal reflection (also the grazing ray of eta = 1)
    const double cos_t = std::sqrt(1.0 - sin2_t);
    const double r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const double r_p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return 0.5 * (r_s * r_s + r_p * r_p);
}

// Exercise 24. Which side the light comes from decides the normal and the
// ratio of the indices: from outside (n·c > 0) it enters the material,
// eta = 1 / index; from inside it leaves it, eta = index, and the normal on
// c's side is -n. Then the light splits: the part `reflectance` goes back
// on c's side, the rest passes through (none under total internal reflection).
Vec3 refraction_shader(const Vec3& c, const Vec3& n, const Vec3& p, const SceneObject& object, const Scene& scene,
                       int depth) {
    const double index = object.look().refractive_index;
    const bool from_outside = dot(n, c) >= 0.0;
    const Vec3 normal = from_outside ? n : -n;  // the unit normal on c's side
    const double eta = from_outside ? 1.0 / index : index;

    const double cos_i = dot(normal, c);
    const double part_reflected = reflectance(cos_i, eta);
    Vec3 color = part_reflected * trace_from(object, p, reflected_direction(c, normal), scene, depth);
    if (part_reflected < 1.0)
        color += (1.0 - part_reflected) * trace_from(object, p, refracted_direction(c, normal, eta), scene, depth);
    return color;
}

}  // namespace rt
