// The constructors of the shapes: they check the numbers a scene
// gives them, so that a mistake in a scene file is reported by name
// instead of producing a black or NaN image.
#include <cmath>
#include <sstream>

#include "core/box.h"
#include "core/cone.h"
#include "core/cylinder.h"
#include "core/error.h"
#include "core/object.h"
#include "core/plane.h"
#include "core/scene_object.h"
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
    if (!std::isfinite(object.transparency) || !(object.transparency >= 0.0))
        fail(what, ": transparency must be a finite number >= 0, got ", object.transparency);
    if (!std::isfinite(object.refractive_index) || !(object.refractive_index > 0.0))
        fail(what, ": refractive_index must be a finite number > 0 (1.5 for glass in air), got ",
             object.refractive_index);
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

namespace {

// The axis of a cylinder or cone, made a unit vector (or refused).
Vec3 unit_axis(const Vec3& a, const char* what) {
    if (a == Vec3{0.0, 0.0, 0.0}) fail(what, ": the axis a must not be the zero vector");
    const double length = norm(a);
    if (!(length > 0.0) || !std::isfinite(length)) fail(what, ": the axis ", a, " is too short or too long to be normalised");
    return a / length;
}

}  // namespace

Cylinder::Cylinder(const Vec3& c, const Vec3& a, double r, double h0, double h1, const Object& look)
    : Object(look), c(c), a(a), r(r), h0(h0), h1(h1) {
    check_object(look, "Cylinder");
    if (!is_finite(c) || !is_finite(a) || !std::isfinite(r) || !std::isfinite(h0) || !std::isfinite(h1))
        fail("Cylinder: point ", c, ", axis ", a, ", radius ", r, " and heights ", h0, ", ", h1, " must be finite");
    this->a = unit_axis(a, "Cylinder");
    if (!(r > 0.0)) fail("Cylinder: the radius must be > 0, got ", r);
    if (!(h0 < h1)) fail("Cylinder: the bottom height h0 = ", h0, " must be smaller than the top height h1 = ", h1);
}

Cone::Cone(const Vec3& apex, const Vec3& a, double angle, double height, const Object& look)
    : Object(look), apex(apex), a(a), angle(angle), height(height) {
    check_object(look, "Cone");
    if (!is_finite(apex) || !is_finite(a) || !std::isfinite(angle) || !std::isfinite(height))
        fail("Cone: apex ", apex, ", axis ", a, ", angle ", angle, " and height ", height, " must be finite");
    this->a = unit_axis(a, "Cone");
    if (!(angle > 0.0 && angle < 0.5 * pi))
        fail("Cone: the angle between axis and side must lie between 0 and pi/2 (in radians), got ", angle);
    if (!(height > 0.0)) fail("Cone: the height must be > 0, got ", height);
}

double Cone::base_radius() const { return height * std::tan(angle); }

Transformed::Transformed(const SceneObject& inner, const Mat3& A, const Vec3& b)
    : Object(inner.look()), A(A), b(b), shape(std::make_shared<const SceneObject>(inner)) {
    for (const Vec3& row : A.row)
        if (!is_finite(row)) fail("Transformed: the matrix A must hold finite numbers, got the row ", row);
    if (!is_finite(b)) fail("Transformed: the shift b ", b, " must be finite");
    const double det = determinant(A);
    if (!(det != 0.0) || !std::isfinite(det))
        fail("Transformed: the matrix A has no inverse (det A = ", det, "): it squashes the object flat");
    A_inv = inverse(A);
    for (const Vec3& row : A_inv.row)
        if (!is_finite(row)) fail("Transformed: the inverse of A cannot be computed in double precision (det A = ", det, ")");
}

}  // namespace rt
