// The judge's definitions of the exercise contract (core/sphere.h, plane.h,
// box.h, cylinder.h, cone.h, transformed.h, shading.h, glass.h). The judge links these instead of any student or
// teacher code: each function sends its inputs to the check's worker and
// returns the worker's answer. So the checks in grader/checks/ call
// "the student's function" as they always did, and the student's code runs
// only in the worker; its answers come back as plain numbers, which the
// judge then compares with what it computes on its own.
#include <algorithm>

#include "core/box.h"
#include "core/cone.h"
#include "core/cylinder.h"
#include "core/glass.h"
#include "core/grid.h"
#include "core/plane.h"
#include "core/scene.h"
#include "core/shading.h"
#include "core/sphere.h"
#include "core/transformed.h"
#include "grader/checks/check_support.h"
#include "grader/worker/link.h"
#include "grader/worker/wire.h"

namespace rt {

namespace {

using grader::WorkerLink;
using grader::wire::Function;
using grader::wire::Reader;
using grader::wire::Writer;

double answer_number(Function f, const Writer& request) {
    const std::string value = WorkerLink::get().call(f, request.bytes(), sizeof(double));
    Reader in(value);
    const double x = in.f64();
    in.expect_end();
    return x;
}

Vec3 answer_vector(Function f, const Writer& request) {
    const std::string value = WorkerLink::get().call(f, request.bytes(), 3 * sizeof(double));
    Reader in(value);
    const Vec3 a = in.vec();
    in.expect_end();
    return a;
}

Writer ray_request(const SceneObject& object, const Vec3& v, const Vec3& w) {
    Writer out;
    out.object(object);
    out.vec(v), out.vec(w);
    return out;
}

Writer point_request(const SceneObject& object, const Vec3& p) {
    Writer out;
    out.object(object);
    out.vec(p);
    return out;
}

}  // namespace

double Sphere::intersect(const Vec3& v, const Vec3& w) const {
    return answer_number(Function::sphere_intersect, ray_request(*this, v, w));
}
Vec3 Sphere::get_normal(const Vec3& p) const { return answer_vector(Function::sphere_get_normal, point_request(*this, p)); }

double Plane::intersect(const Vec3& v, const Vec3& w) const {
    return answer_number(Function::plane_intersect, ray_request(*this, v, w));
}
Vec3 Plane::get_normal(const Vec3& p) const { return answer_vector(Function::plane_get_normal, point_request(*this, p)); }

double Box::intersect(const Vec3& v, const Vec3& w) const {
    return answer_number(Function::box_intersect, ray_request(*this, v, w));
}
Vec3 Box::get_normal(const Vec3& p) const { return answer_vector(Function::box_get_normal, point_request(*this, p)); }

double Cylinder::intersect(const Vec3& v, const Vec3& w) const {
    return answer_number(Function::cylinder_intersect, ray_request(*this, v, w));
}
Vec3 Cylinder::get_normal(const Vec3& p) const {
    return answer_vector(Function::cylinder_get_normal, point_request(*this, p));
}

double Cone::intersect(const Vec3& v, const Vec3& w) const {
    return answer_number(Function::cone_intersect, ray_request(*this, v, w));
}
Vec3 Cone::get_normal(const Vec3& p) const { return answer_vector(Function::cone_get_normal, point_request(*this, p)); }

double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    return answer_number(Function::transformed_intersect, ray_request(*this, v, w));
}
Vec3 Transformed::get_normal(const Vec3& p) const {
    return answer_vector(Function::transformed_get_normal, point_request(*this, p));
}

double diffuse_shader(const Vec3& l, const Vec3& n) {
    Writer out;
    out.vec(l), out.vec(n);
    return answer_number(Function::diffuse_shader, out);
}

Vec3 reflected_direction(const Vec3& c, const Vec3& n) {
    Writer out;
    out.vec(c), out.vec(n);
    return answer_vector(Function::reflected_direction, out);
}

Vec3 reflection_shader(const Vec3& c, const Vec3& n, const Vec3& p, const Scene& scene, int depth) {
    Writer out;
    out.vec(c), out.vec(n), out.vec(p);
    out.scene(scene);
    out.i32(depth);
    return answer_vector(Function::reflection_shader, out);
}

namespace {

// A scene and one object of it, by its place; an object outside the scene
// is sent as one more object of it. (The worker rebuilds the scene, so a
// call that names an object of it names it by its place.)
void scene_with(Writer& out, const Scene& scene, const SceneObject& object) {
    const auto found = std::find_if(scene.objects.begin(), scene.objects.end(),
                                    [&object](const SceneObject& o) { return &o == &object; });
    if (found != scene.objects.end()) {
        out.scene(scene);
        out.u32(std::uint32_t(found - scene.objects.begin()));
    } else {
        Scene with_object = scene;
        with_object.objects.push_back(object);
        out.scene(with_object);
        out.u32(std::uint32_t(with_object.objects.size() - 1));
    }
}

}  // namespace

Vec3 SceneObject::shader(const Vec3& p, const Vec3& c, const Scene& scene, int depth) const {
    Writer out;
    scene_with(out, scene, *this);
    out.vec(p), out.vec(c);
    out.i32(depth);
    return answer_vector(Function::object_shader, out);
}

Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta) {
    Writer out;
    out.vec(c), out.vec(n), out.f64(eta);
    return answer_vector(Function::refracted_direction, out);
}

double reflectance(double cos_i, double eta) {
    Writer out;
    out.f64(cos_i), out.f64(eta);
    return answer_number(Function::reflectance, out);
}

Vec3 refraction_shader(const Vec3& c, const Vec3& n, const Vec3& p, const SceneObject& object, const Scene& scene,
                       int depth) {
    Writer out;
    out.vec(c), out.vec(n), out.vec(p);
    scene_with(out, scene, object);
    out.i32(depth);
    return answer_vector(Function::refraction_shader, out);
}

Cell cell_of(const Grid& grid, const Vec3& p) {
    Writer out;
    out.grid(grid);
    out.vec(p);
    const std::string value = WorkerLink::get().call(Function::cell_of, out.bytes(), 3 * sizeof(std::int32_t));
    Reader in(value);
    Cell c;
    c.i = in.i32(), c.j = in.i32(), c.k = in.i32();
    in.expect_end();
    return c;
}

void fill_grid(Grid& grid, const Scene& scene) {
    Writer out;
    out.grid(grid);
    out.scene(scene);
    const std::string value = WorkerLink::get().call(Function::fill_grid, out.bytes(), WorkerLink::any_size);
    Reader in(value);
    in.cells(grid, scene.objects.size());  // checked: the judge's own cell count, places in the scene
    in.expect_end();
}

Obstacle grid_nearest(const Grid& grid, const Scene& scene, const Vec3& v, const Vec3& w) {
    Writer out;
    out.grid(grid);
    out.scene(scene);
    out.vec(v), out.vec(w);
    const std::string value = WorkerLink::get().call(Function::grid_nearest, out.bytes(),
                                                     sizeof(std::int32_t) + sizeof(double) + sizeof(std::uint64_t));
    Reader in(value);
    const std::int32_t place = in.i32();
    const double t = in.f64();
    grader::set_last_grid_intersect_calls(in.u64());
    in.expect_end();
    if (place < 0) return {};
    if (std::size_t(place) >= scene.objects.size()) throw grader::wire::WireError("grid_nearest named an object that is not in the scene");
    return {&scene.objects[std::size_t(place)], t};
}

}  // namespace rt
