#include "grader/worker/wire.h"

#include <cstring>
#include <exception>
#include <type_traits>
#include <variant>

namespace rt::grader::wire {

namespace {

// No scene of the course has more than about a hundred objects; the limit
// only keeps a malformed count from allocating gigabytes.
constexpr std::uint32_t max_objects = 100000;
// How many maps of maps a message may hold: a scene nests one or two, and
// the limit keeps a malformed message from recursing the worker's stack away.
constexpr int max_nesting = 8;
// More cells along an axis than make_grid ever chooses is a malformed grid.
constexpr int max_cells_per_axis = 256;

}  // namespace

std::string_view function_name(Function f) {
    switch (f) {
        case Function::sphere_intersect: return "Sphere::intersect";
        case Function::sphere_get_normal: return "Sphere::get_normal";
        case Function::plane_intersect: return "Plane::intersect";
        case Function::plane_get_normal: return "Plane::get_normal";
        case Function::box_intersect: return "Box::intersect";
        case Function::box_get_normal: return "Box::get_normal";
        case Function::diffuse_shader: return "diffuse_shader";
        case Function::reflected_direction: return "reflected_direction";
        case Function::reflection_shader: return "reflection_shader";
        case Function::object_shader: return "SceneObject::shader";
        case Function::cylinder_intersect: return "Cylinder::intersect";
        case Function::cylinder_get_normal: return "Cylinder::get_normal";
        case Function::cone_intersect: return "Cone::intersect";
        case Function::cone_get_normal: return "Cone::get_normal";
        case Function::transformed_intersect: return "Transformed::intersect";
        case Function::transformed_get_normal: return "Transformed::get_normal";
        case Function::refracted_direction: return "refracted_direction";
        case Function::reflectance: return "reflectance";
        case Function::refraction_shader: return "refraction_shader";
        case Function::cell_of: return "cell_of";
        case Function::fill_grid: return "fill_grid";
        case Function::grid_nearest: return "grid_nearest";
        case Function::intersect_all: return "SceneObject::intersect";
        case Function::grid_nearest_rays: return "grid_nearest";
    }
    return "?";
}

int function_exercise(Function f) {
    switch (f) {
        case Function::sphere_intersect: return 2;
        case Function::sphere_get_normal: return 4;
        case Function::diffuse_shader: return 5;
        case Function::plane_intersect: return 7;
        case Function::box_get_normal: return 8;
        case Function::reflected_direction: return 9;
        case Function::reflection_shader: return 10;
        case Function::cylinder_intersect: return 12;
        case Function::cylinder_get_normal: return 13;
        case Function::cone_intersect: return 15;
        case Function::cone_get_normal: return 16;
        case Function::transformed_intersect: return 18;
        case Function::transformed_get_normal: return 19;
        case Function::refracted_direction: return 22;
        case Function::reflectance: return 23;
        case Function::refraction_shader: return 24;
        case Function::cell_of: return 27;
        case Function::fill_grid: return 28;
        case Function::grid_nearest:
        case Function::grid_nearest_rays: return 29;
        default: return 0;
    }
}

namespace {

// The place of Shape in SceneObject::Shape.
template <class Shape, std::size_t k = 0>
constexpr int shape_index() {
    if constexpr (std::is_same_v<std::variant_alternative_t<k, SceneObject::Shape>, Shape>) return int(k);
    else return shape_index<Shape, k + 1>();
}

}  // namespace

int function_shape(Function f) {
    switch (f) {
        case Function::sphere_intersect:
        case Function::sphere_get_normal: return shape_index<Sphere>();
        case Function::plane_intersect:
        case Function::plane_get_normal: return shape_index<Plane>();
        case Function::box_intersect:
        case Function::box_get_normal: return shape_index<Box>();
        case Function::cylinder_intersect:
        case Function::cylinder_get_normal: return shape_index<Cylinder>();
        case Function::cone_intersect:
        case Function::cone_get_normal: return shape_index<Cone>();
        case Function::transformed_intersect:
        case Function::transformed_get_normal: return shape_index<Transformed>();
        default: return -1;
    }
}

bool answers_t(Function f) {
    switch (f) {
        case Function::sphere_intersect:
        case Function::plane_intersect:
        case Function::box_intersect:
        case Function::cylinder_intersect:
        case Function::cone_intersect:
        case Function::transformed_intersect: return true;
        default: return false;
    }
}

void Writer::text(std::string_view s) {
    u32(std::uint32_t(s.size()));
    bytes_.append(s.data(), s.size());
}

void Writer::object(const SceneObject& o) {
    u8(std::uint8_t(o.shape().index()));
    const Object& look = o.look();
    vec(look.color), f64(look.ambient), f64(look.diffuse), f64(look.reflection);
    f64(look.transparency), f64(look.refractive_index);
    std::visit(
        [&](const auto& s) {
            using Shape = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<Shape, Sphere>) vec(s.m), f64(s.r);
            else if constexpr (std::is_same_v<Shape, Plane>) vec(s.n), f64(s.d);
            else if constexpr (std::is_same_v<Shape, Box>) vec(s.lower), vec(s.upper);
            else if constexpr (std::is_same_v<Shape, Cylinder>) vec(s.c), vec(s.a), f64(s.r), f64(s.h0), f64(s.h1);
            else if constexpr (std::is_same_v<Shape, Cone>) vec(s.apex), vec(s.a), f64(s.angle), f64(s.height);
            else {  // the map, then the shape in its own coordinates
                for (const Vec3& row : s.A.row) vec(row);
                vec(s.b);
                object(*s.shape);
            }
        },
        o.shape());
}

void Writer::scene(const Scene& s) {
    u32(std::uint32_t(s.lights.size()));
    for (const Vec3& light : s.lights) vec(light);
    u32(std::uint32_t(s.objects.size()));
    for (const SceneObject& o : s.objects) object(o);
    f64(s.photo_exposure);
}

void Writer::grid(const Grid& g) {
    vec(g.box.lower), vec(g.box.upper);
    i32(g.nx), i32(g.ny), i32(g.nz);
    vec(g.cell_size);
    cells(g);
    u32(std::uint32_t(g.unbounded.size()));
    for (int place : g.unbounded) i32(place);
}

void Writer::cells(const Grid& g) {
    u32(std::uint32_t(g.cells.size()));
    for (const std::vector<int>& cell : g.cells) {
        u32(std::uint32_t(cell.size()));
        for (int place : cell) i32(place);
    }
}

void Reader::raw(void* data, std::size_t size) {
    if (rest_.size() < size) throw WireError("the message ends too early");
    std::memcpy(data, rest_.data(), size);
    rest_.remove_prefix(size);
}

std::uint8_t Reader::u8() {
    std::uint8_t x;
    raw(&x, sizeof x);
    return x;
}
std::uint32_t Reader::u32() {
    std::uint32_t x;
    raw(&x, sizeof x);
    return x;
}
std::uint64_t Reader::u64() {
    std::uint64_t x;
    raw(&x, sizeof x);
    return x;
}
std::int32_t Reader::i32() {
    std::int32_t x;
    raw(&x, sizeof x);
    return x;
}
double Reader::f64() {
    double x;
    raw(&x, sizeof x);
    return x;
}
Vec3 Reader::vec() {
    const double x = f64(), y = f64(), z = f64();
    return {x, y, z};
}

std::string Reader::text() {
    const std::uint32_t size = u32();
    if (size > rest_.size()) throw WireError("a text is longer than the message");
    std::string s(rest_.substr(0, size));
    rest_.remove_prefix(size);
    return s;
}

SceneObject Reader::object() { return object_at_depth(0); }

SceneObject Reader::object_at_depth(int depth) {
    const std::uint8_t kind = u8();
    Object look;
    look.color = vec();
    look.ambient = f64(), look.diffuse = f64(), look.reflection = f64();
    look.transparency = f64(), look.refractive_index = f64();
    if (kind == 5) {  // Transformed: a map of a shape, which may be mapped itself (a few times at most)
        if (depth >= max_nesting) throw WireError("objects mapped inside each other too deeply");
        Mat3 A;
        for (Vec3& row : A.row) row = vec();
        const Vec3 b = vec();
        const SceneObject inner = object_at_depth(depth + 1);
        try {
            Transformed t(inner, A, b);
            static_cast<Object&>(t) = look;
            return t;
        } catch (const std::exception& e) {
            throw WireError(std::string("an object the core refuses: ") + e.what());
        }
    }
    const Vec3 a = vec();
    try {
        switch (kind) {
            case 0: return Sphere(a, f64(), look);
            case 1: return Plane(a, f64(), look);
            case 2: return Box(a, vec(), look);
            case 3: {
                const Vec3 axis = vec();
                const double r = f64(), h0 = f64(), h1 = f64();
                Cylinder c(a, axis, r, h0, h1, look);
                c.a = axis;  // the sender's unit axis bit for bit (normalising it again could move an ulp)
                return c;
            }
            case 4: {
                const Vec3 axis = vec();
                const double angle = f64(), height = f64();
                Cone c(a, axis, angle, height, look);
                c.a = axis;
                return c;
            }
            default: break;
        }
    } catch (const WireError&) {
        throw;
    } catch (const std::exception& e) {  // SceneError: a shape the core refuses
        throw WireError(std::string("an object the core refuses: ") + e.what());
    }
    throw WireError("an unknown kind of object");
}

Scene Reader::scene() {
    Scene s(Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * pi));  // the shaders never look at the camera
    const std::uint32_t lights = u32();
    if (lights > max_objects) throw WireError("too many lights");
    for (std::uint32_t k = 0; k < lights; ++k) s.lights.push_back(vec());
    const std::uint32_t objects = u32();
    if (objects > max_objects) throw WireError("too many objects");
    s.objects.reserve(objects);
    for (std::uint32_t k = 0; k < objects; ++k) s.objects.push_back(object());
    s.photo_exposure = f64();
    return s;
}

Grid Reader::grid() {
    Grid g;
    g.box.lower = vec(), g.box.upper = vec();
    g.nx = i32(), g.ny = i32(), g.nz = i32();
    for (int n : {g.nx, g.ny, g.nz})
        if (n < 1 || n > max_cells_per_axis) throw WireError("a grid with a wrong number of cells");
    g.cell_size = vec();
    const std::size_t cell_count = std::size_t(g.nx) * std::size_t(g.ny) * std::size_t(g.nz);
    if (cell_count * sizeof(std::uint32_t) > rest_.size()) throw WireError("a grid with more cells than the message holds");
    g.cells.assign(cell_count, {});
    cells(g, max_objects);
    const std::uint32_t unbounded = u32();
    if (unbounded > max_objects || unbounded * sizeof(std::int32_t) > rest_.size()) throw WireError("too many unbounded objects");
    for (std::uint32_t k = 0; k < unbounded; ++k) {
        const std::int32_t place = i32();
        if (place < 0 || std::uint32_t(place) >= max_objects) throw WireError("an object that is not in the scene");
        g.unbounded.push_back(place);
    }
    return g;
}

void Reader::cells(Grid& g, std::size_t objects) {
    if (u32() != g.cells.size()) throw WireError("a grid with the wrong number of cells");
    for (std::vector<int>& cell : g.cells) {
        const std::uint32_t count = u32();
        if (count * sizeof(std::int32_t) > rest_.size()) throw WireError("a cell longer than the message");
        cell.clear();
        cell.reserve(count);
        for (std::uint32_t k = 0; k < count; ++k) {
            const std::int32_t place = i32();
            if (place < 0 || std::size_t(place) >= objects) throw WireError("a cell names an object that is not in the scene");
            cell.push_back(place);
        }
    }
}

void Reader::expect_end() const {
    if (!rest_.empty()) throw WireError("the message is longer than expected");
}

std::string frame(const std::string& payload) {
    const std::uint32_t size = std::uint32_t(payload.size());
    std::string framed(reinterpret_cast<const char*>(&size), sizeof size);
    return framed + payload;
}

}  // namespace rt::grader::wire
