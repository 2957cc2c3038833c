// The worker's side of the calls: decode a request, call the student's
// function, send back the answer. Only this program holds student code.
#include "grader/worker/serve.h"

#include <exception>
#include <functional>
#include <new>
#include <utility>
#include <vector>

#include "core/glass.h"
#include "core/grid.h"
#include "core/shading.h"
#include "grader/worker/channel.h"
#include "grader/worker/wire.h"

namespace rt::grader::worker {

namespace {

using wire::Function;

// The object of a request, which must have the shape the function belongs to.
SceneObject object_for(Function f, wire::Reader& in) {
    SceneObject o = in.object();
    if (int(o.shape().index()) != wire::function_shape(f)) throw wire::WireError("the object has the wrong shape");
    return o;
}

// The grid's places must name objects of the scene (the judge's grid does).
void check_places(const Grid& grid, const Scene& scene) {
    for (const std::vector<int>& cell : grid.cells)
        for (int place : cell)
            if (std::size_t(place) >= scene.objects.size()) throw wire::WireError("a cell names no object of the scene");
    for (int place : grid.unbounded)
        if (std::size_t(place) >= scene.objects.size()) throw wire::WireError("an unbounded object not in the scene");
}

// grid_nearest's answer: the object's place (-1 for none, or for an object
// that is not in the scene), its t, and the intersect calls it made.
void answer_grid_nearest(const Grid& grid, const Scene& scene, const Vec3& v, const Vec3& w, wire::Writer& out) {
    const std::uint64_t before = IntersectCounter::calls();
    const Obstacle hit = grid_nearest(grid, scene, v, w);
    const std::uint64_t calls = IntersectCounter::calls() - before;
    const std::less<const SceneObject*> less;
    const bool in_scene = hit && !less(hit.object, scene.objects.data()) && less(hit.object, scene.objects.data() + scene.objects.size());
    out.i32(in_scene ? std::int32_t(hit.object - scene.objects.data()) : -1);
    out.f64(hit.t);
    out.u64(calls);
}

// Decodes the inputs, calls the function, writes the value into `out`.
void call(Function f, wire::Reader& in, wire::Writer& out) {
    switch (f) {
        case Function::sphere_intersect:
        case Function::plane_intersect:
        case Function::box_intersect:
        case Function::cylinder_intersect:
        case Function::cone_intersect:
        case Function::transformed_intersect: {
            const SceneObject o = object_for(f, in);
            const Vec3 v = in.vec(), w = in.vec();
            in.expect_end();
            out.f64(o.intersect(v, w));
            return;
        }
        case Function::sphere_get_normal:
        case Function::plane_get_normal:
        case Function::box_get_normal:
        case Function::cylinder_get_normal:
        case Function::cone_get_normal:
        case Function::transformed_get_normal: {
            const SceneObject o = object_for(f, in);
            const Vec3 p = in.vec();
            in.expect_end();
            out.vec(o.get_normal(p));
            return;
        }
        case Function::diffuse_shader: {
            const Vec3 l = in.vec(), n = in.vec();
            in.expect_end();
            out.f64(diffuse_shader(l, n));
            return;
        }
        case Function::reflected_direction: {
            const Vec3 c = in.vec(), n = in.vec();
            in.expect_end();
            out.vec(reflected_direction(c, n));
            return;
        }
        case Function::reflection_shader: {
            const Vec3 c = in.vec(), n = in.vec(), p = in.vec();
            const Scene scene = in.scene();
            const int depth = in.i32();
            in.expect_end();
            out.vec(reflection_shader(c, n, p, scene, depth));
            return;
        }
        case Function::object_shader: {
            const Scene scene = in.scene();
            const std::uint32_t index = in.u32();
            const Vec3 p = in.vec(), c = in.vec();
            const int depth = in.i32();
            in.expect_end();
            if (index >= scene.objects.size()) throw wire::WireError("no such object in the scene");
            out.vec(scene.objects[index].shader(p, c, scene, depth));
            return;
        }
        case Function::refracted_direction: {
            const Vec3 c = in.vec(), n = in.vec();
            const double eta = in.f64();
            in.expect_end();
            out.vec(refracted_direction(c, n, eta));
            return;
        }
        case Function::reflectance: {
            const double cos_i = in.f64(), eta = in.f64();
            in.expect_end();
            out.f64(reflectance(cos_i, eta));
            return;
        }
        case Function::refraction_shader: {
            const Vec3 c = in.vec(), n = in.vec(), p = in.vec();
            const Scene scene = in.scene();
            const std::uint32_t index = in.u32();
            const int depth = in.i32();
            in.expect_end();
            if (index >= scene.objects.size()) throw wire::WireError("no such object in the scene");
            out.vec(refraction_shader(c, n, p, scene.objects[index], scene, depth));
            return;
        }
        case Function::cell_of: {
            const Grid grid = in.grid();
            const Vec3 p = in.vec();
            in.expect_end();
            const Cell c = cell_of(grid, p);
            out.i32(c.i), out.i32(c.j), out.i32(c.k);
            return;
        }
        case Function::fill_grid: {
            Grid grid = in.grid();
            const Scene scene = in.scene();
            in.expect_end();
            fill_grid(grid, scene);
            out.cells(grid);
            return;
        }
        case Function::intersect_all: {
            const Scene scene = in.scene();
            const std::uint32_t rays = in.u32();
            if (rays > in.remaining() / (6 * sizeof(double))) throw wire::WireError("more rays than the message holds");
            std::vector<std::pair<Vec3, Vec3>> list(rays);
            for (auto& [v, w] : list) v = in.vec(), w = in.vec();
            in.expect_end();
            out.u32(rays), out.u32(std::uint32_t(scene.objects.size()));
            for (const auto& [v, w] : list)
                for (const SceneObject& o : scene.objects) out.f64(o.intersect(v, w));
            return;
        }
        case Function::grid_nearest: {
            const Grid grid = in.grid();
            const Scene scene = in.scene();
            const Vec3 v = in.vec(), w = in.vec();
            in.expect_end();
            check_places(grid, scene);
            answer_grid_nearest(grid, scene, v, w, out);
            return;
        }
        case Function::grid_nearest_rays: {
            const Grid grid = in.grid();
            const Scene scene = in.scene();
            const std::uint32_t rays = in.u32();
            if (rays > in.remaining() / (6 * sizeof(double))) throw wire::WireError("more rays than the message holds");
            std::vector<std::pair<Vec3, Vec3>> list(rays);
            for (auto& [v, w] : list) v = in.vec(), w = in.vec();
            in.expect_end();
            check_places(grid, scene);
            out.u32(rays);
            for (const auto& [v, w] : list) answer_grid_nearest(grid, scene, v, w, out);
            return;
        }
    }
    throw wire::WireError("an unknown function");
}

}  // namespace

int serve(Channel& channel) {
    std::string request;
    while (channel.read_frame(request)) {
        wire::Reader in(request);
        wire::Writer value;
        wire::Status status = wire::Status::value;
        std::string what;
        const double start = process_cpu_seconds();
        try {
            call(Function(in.u8()), in, value);
        } catch (const wire::WireError& e) {
            return 3;  // the judge sent something this worker does not understand: a bug, not the student's
        } catch (const std::bad_alloc&) {
            status = wire::Status::exception, what = "std::bad_alloc";
        } catch (const std::exception& e) {
            status = wire::Status::exception, what = e.what();
        } catch (...) {
            status = wire::Status::exception, what = "?";
        }
        wire::Writer answer;
        answer.u8(std::uint8_t(status));
        answer.f64(process_cpu_seconds() - start);
        if (status == wire::Status::value) {
            std::string bytes = answer.bytes() + value.bytes();
            if (!channel.write_frame(bytes)) return 0;
        } else {
            if (what.size() > wire::max_message) what.resize(wire::max_message);
            answer.text(what);
            if (!channel.write_frame(answer.bytes())) return 0;
        }
    }
    return 0;
}

}  // namespace rt::grader::worker
