// The constructors of the three shapes: they check the numbers a scene
// gives them, so that a mistake in a scene file is reported by name
// instead of producing a black or NaN image.
#include <cmath>
#include <sstream>

#include "core/box.h"
#include "core/error.h"
#include "core/object.h"
#include "core/plane.h"
#include "core/sphere.h"

namespace rt {

namespace {

template <typename... Parts>
[[noreturn]] void fail(const Parts&... parts) {
    std::ostringstream message;
    (message << ... << parts);
    throw SceneError(message.str());
}

}  // namespace

void check_object(const Object& object, const char* what) {
    if (!is_finite(object.color) || !std::isfinite(object.ambient) || !std::isfinite(object.diffuse) ||
        !std::isfinite(object.reflection))
        fail(what, ": color, ambient, diffuse and reflection must be finite numbers");
}

Sphere::Sphere(const Vec3& m, double r, const Object& look) : Object(look), m(m), r(r) {
    check_object(look, "Sphere");
    if (!is_finite(m) || !std::isfinite(r)) fail("Sphere: centre ", m, " and radius ", r, " must be finite");
    if (!(r > 0.0)) fail("Sphere: the radius must be > 0, got ", r);
}

Plane::Plane(const Vec3& n, double d, const Object& look) : Object(look), n(n), d(d) {
    check_object(look, "Plane");
    if (!is_finite(n) || !std::isfinite(d)) fail("Plane: normal ", n, " and d ", d, " must be finite");
    if (n == Vec3{0.0, 0.0, 0.0}) fail("Plane: the normal vector n must not be the zero vector");
    if (!(norm(n) > 0.0) || !std::isfinite(norm(n)))
        fail("Plane: the normal vector ", n, " is too short or too long to be normalised");
}

Box::Box(const Vec3& lower, const Vec3& upper, const Object& look) : Object(look), lower(lower), upper(upper) {
    check_object(look, "Box");
    if (!is_finite(lower) || !is_finite(upper)) fail("Box: corners ", lower, " and ", upper, " must be finite");
    if (!(lower.x < upper.x && lower.y < upper.y && lower.z < upper.z))
        fail("Box: the lower corner ", lower, " must be smaller than the upper corner ", upper,
             " in every component (x, y and z)");
}

}  // namespace rt
