// What crosses between the judge and a worker: the calls of the exercise
// functions with their inputs, and the answers.
//
// The judge (the grader program) holds no student code. A worker (the
// program grader-worker, linked with the student's four files) computes;
// the judge decides. Everything a worker sends is untrusted data: the
// Reader checks every length and throws WireError on anything malformed,
// which the judge counts as a fault of the exercise whose code was running.
//
// A message is a frame: a 4-byte length, then that many bytes. Numbers are
// sent as their bytes in the machine's order (judge and worker are the same
// build on the same machine).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/grid.h"
#include "core/scene.h"
#include "core/vec3.h"

namespace rt::grader::wire {

// The functions of the contract a worker answers for (core/sphere.h, ...).
enum class Function : std::uint8_t {
    sphere_intersect = 1,
    sphere_get_normal,
    plane_intersect,
    plane_get_normal,
    box_intersect,
    box_get_normal,
    diffuse_shader,
    reflected_direction,
    reflection_shader,
    object_shader,  // SceneObject::shader, given code in shading.cpp
    cylinder_intersect,
    cylinder_get_normal,
    cone_intersect,
    cone_get_normal,
    transformed_intersect,
    transformed_get_normal,
    refracted_direction,
    reflectance,
    refraction_shader,
    cell_of,
    fill_grid,
    grid_nearest,
    intersect_all,  // SceneObject::intersect of every object of a scene for some rays (the checks' plain search in one call)
    grid_nearest_rays,  // grid_nearest for many rays of one scene, with the intersect calls of each
};
inline constexpr int function_count = 24;

// "Sphere::intersect", ... as the student knows it; "?" for no function.
std::string_view function_name(Function f);
// The exercise a function belongs to (2, 4, 5, ..., 23, 24), 0 for given code.
int function_exercise(Function f);
// For a shape's member function (Sphere::intersect, Cone::get_normal, ...):
// the shape's place in SceneObject::Shape, which the object of the call must
// have; -1 for the other functions.
int function_shape(Function f);
// The intersect functions: they answer a t (and the stub's answer is rt::inf).
bool answers_t(Function f);

struct WireError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The largest frame either side accepts: a scene of a few thousand objects,
// or the pixels of a render at the grading size, fit with room to spare.
inline constexpr std::size_t max_frame = 8u << 20;
// The longest exception message a worker may send (longer ones are cut).
inline constexpr std::size_t max_message = 2000;

class Writer {
public:
    void u8(std::uint8_t x) { bytes_.push_back(char(x)); }
    void u32(std::uint32_t x) { raw(&x, sizeof x); }
    void u64(std::uint64_t x) { raw(&x, sizeof x); }
    void i32(std::int32_t x) { raw(&x, sizeof x); }
    void f64(double x) { raw(&x, sizeof x); }
    void vec(const Vec3& a) { f64(a.x), f64(a.y), f64(a.z); }
    void text(std::string_view s);
    void object(const SceneObject& o);
    void scene(const Scene& s);
    void grid(const Grid& g);
    void cells(const Grid& g);  // only the cells' lists of objects
    const std::string& bytes() const { return bytes_; }

private:
    void raw(const void* data, std::size_t size) { bytes_.append(static_cast<const char*>(data), size); }
    std::string bytes_;
};

class Reader {
public:
    explicit Reader(std::string_view bytes) : rest_(bytes) {}
    std::uint8_t u8();
    std::uint32_t u32();
    std::uint64_t u64();
    std::int32_t i32();
    double f64();
    Vec3 vec();
    std::string text();
    SceneObject object();  // throws WireError also for a shape the core refuses
    Scene scene();
    Grid grid();
    // The cells' lists into g (whose cell counts must match); every place
    // must be below `objects`.
    void cells(Grid& g, std::size_t objects);
    bool at_end() const { return rest_.empty(); }
    std::size_t remaining() const { return rest_.size(); }
    void expect_end() const;  // throws WireError if bytes are left over

private:
    void raw(void* data, std::size_t size);
    SceneObject object_at_depth(int depth);
    std::string_view rest_;
};

// The frame around a message: its length in 4 bytes, then the bytes.
std::string frame(const std::string& payload);

// ---- answers -------------------------------------------------------------------
// A worker's answer to a call: the value, or the exception the student's
// code threw; with the processor time the call took in the worker.
enum class Status : std::uint8_t { value = 0, exception = 1 };

}  // namespace rt::grader::wire
