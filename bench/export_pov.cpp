// Writes a scene of exercises/scenes/ as a POV-Ray 3.7 scene file, for the
// side-by-side benchmark with POV-Ray (bench/run.py):
//
//   rt-bench-pov SCENE [--count N] [--seed S] -o FILE.pov
//
// The file uses the course's coordinates (right-handed, z up): the camera's
// `right` vector is negated, as POV-Ray's manual describes for right-handed
// systems. Materials map one to one: ambient, diffuse (Lambert, no
// highlight), reflection tinted by the object's colour (`metallic`); no
// anti-aliasing, max_trace_level 6 = the camera ray and 5 reflections.
// POV-Ray has no exposure curve; it costs nothing measurable either way.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <variant>

#include "core/scene_registry.h"
#include "tools/cli/args.h"

namespace {

// A vector in POV-Ray's notation <x, y, z>, with every digit of the double.
std::string pov(const rt::Vec3& v) {
    char text[128];
    std::snprintf(text, sizeof text, "<%.17g, %.17g, %.17g>", v.x, v.y, v.z);
    return text;
}

void write_look(std::ostream& out, const rt::Object& o) {
    out << "  pigment { color rgb " << pov(o.color) << " }\n"
        << "  finish { ambient " << o.ambient << " diffuse " << o.diffuse << " specular 0 phong 0";
    if (o.reflection > 0.0) out << " reflection { " << o.reflection << " metallic }";
    out << " }\n";
}

struct Writer {
    std::ostream& out;
    rt::Vec3 camera;
    void operator()(const rt::Sphere& s) const {
        out << "sphere { " << pov(s.m) << ", " << s.r << '\n';
        write_look(out, s);
        out << "}\n";
    }
    void operator()(const rt::Box& b) const {
        out << "box { " << pov(b.lower) << ", " << pov(b.upper) << '\n';
        write_look(out, b);
        out << "}\n";
    }
    void operator()(const rt::Cylinder& c) const {
        // POV-Ray's cylinder is closed by its two discs, as ours is.
        out << "cylinder { " << pov(c.c + c.h0 * c.a) << ", " << pov(c.c + c.h1 * c.a) << ", " << c.r << '\n';
        write_look(out, c);
        out << "}\n";
    }
    void operator()(const rt::Cone& c) const {
        // base point, base radius, cap point, cap radius (0: the tip); closed by its base disc.
        out << "cone { " << pov(c.apex + c.height * c.a) << ", " << c.base_radius() << ", " << pov(c.apex) << ", 0\n";
        write_look(out, c);
        out << "}\n";
    }
    void operator()(const rt::Transformed& t) const {
        // POV-Ray maps a point as a row vector, x' = x M + m3: M's rows are A's columns.
        out << "object {\n";
        std::visit(*this, t.shape->shape());
        out << "  matrix <";
        for (int i = 0; i < 3; ++i) out << t.A(0, i) << ", " << t.A(1, i) << ", " << t.A(2, i) << ", ";
        out << t.b.x << ", " << t.b.y << ", " << t.b.z << ">\n}\n";
    }
    void operator()(const rt::Plane& p) const {
        // n·x + d = 0  <=>  (n/|n|)·x = -d/|n|
        out << "plane { " << pov(rt::normalize(p.n)) << ", " << -p.d / rt::norm(p.n) << '\n';
        write_look(out, p);
        // The course's planes are seen from the front only; POV-Ray's are
        // solid half-spaces. A camera behind a plane looks through it in the
        // course (example5's wall x = -5): no_image hides it from camera rays
        // in POV-Ray too, while reflections still see its front.
        if (rt::dot(p.n, camera) + p.d < 0.0) out << "  no_image\n";
        out << "}\n";
    }
};

void write_pov(std::ostream& out, const rt::Scene& scene) {
    out.precision(17);
    const rt::Camera& c = scene.camera;
    out << "#version 3.7;\n"
        << "global_settings { assumed_gamma 1.0 max_trace_level 6 ambient_light rgb <1, 1, 1> }\n"
        << "camera {\n  perspective\n  location " << pov(c.position()) << "\n  sky <0, 0, 1>\n  up <0, 0, 1>\n"
        << "  right <-image_width / image_height, 0, 0>\n  angle " << c.angle() * 180.0 / rt::pi << "\n"
        << "  look_at " << pov(c.look_at()) << "\n}\n";
    for (const rt::Vec3& light : scene.lights) out << "light_source { " << pov(light) << " color rgb <1, 1, 1> }\n";
    for (const rt::SceneObject& object : scene.objects) std::visit(Writer{out, c.position()}, object.shape());
}

}  // namespace

int main(int argc, char** argv) {
    try {
        std::string name, output;
        rt::SceneParams params;
        for (int k = 1; k < argc; ++k) {
            const std::string a = argv[k];
            auto value = [&]() -> std::string {
                if (k + 1 >= argc) throw std::invalid_argument(a + " needs a value");
                return argv[++k];
            };
            if (a == "-o") output = value();
            else if (a == "--count") params.count = rt::cli::parse_integer(a, value(), 1, 10'000'000);
            else if (a == "--seed") params.seed = unsigned(rt::cli::parse_integer(a, value(), 0, 4294967295LL));
            else if (name.empty() && a[0] != '-') name = a;
            else throw std::invalid_argument("unknown argument '" + a + "'");
        }
        const rt::SceneInfo* info = rt::find_scene(name);
        if (info == nullptr || output.empty()) {
            std::cerr << "usage: rt-bench-pov SCENE [--count N] [--seed S] -o FILE.pov\n";
            return 2;
        }
        std::ofstream out(output);
        write_pov(out, info->make(params));
        if (!out) throw std::runtime_error("cannot write " + output);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    }
}
