#include "grader/images/references.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>

#include "core/error.h"
#include "grader/exercises.h"
#include "grader/images/image_compare.h"
#include "grader/messages/messages.h"
#include "grader/images/render_check.h"
#include "grader/images/sha256.h"

namespace rt::grader {

namespace {

[[noreturn]] void refuse(const std::string& problem) {
    throw ReferenceError(problem + "\n" + tr("ref.what_to_do"));
}

std::string bits(double x) {
    std::uint64_t b = 0;
    std::memcpy(&b, &x, sizeof b);
    char text[20];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(b));
    return text;
}

std::string bits(const Vec3& a) { return bits(a.x) + " " + bits(a.y) + " " + bits(a.z); }

std::string look_of(const Object& o) {
    std::string look = bits(o.color) + " " + bits(o.ambient) + " " + bits(o.diffuse) + " " + bits(o.reflection);
    // Glass (sheet 12) only where an object has it: the digests of the scenes
    // from before stay as they were.
    const Object plain;
    if (o.transparency != plain.transparency || o.refractive_index != plain.refractive_index)
        look += " glass " + bits(o.transparency) + " " + bits(o.refractive_index);
    return look;
}

struct Describer {
    std::string operator()(const Sphere& s) const { return "sphere " + bits(s.m) + " " + bits(s.r) + " " + look_of(s); }
    std::string operator()(const Plane& p) const { return "plane " + bits(p.n) + " " + bits(p.d) + " " + look_of(p); }
    std::string operator()(const Box& b) const { return "box " + bits(b.lower) + " " + bits(b.upper) + " " + look_of(b); }
    std::string operator()(const Cylinder& c) const {
        return "cylinder " + bits(c.c) + " " + bits(c.a) + " " + bits(c.r) + " " + bits(c.h0) + " " + bits(c.h1) + " " +
               look_of(c);
    }
    std::string operator()(const Cone& c) const {
        return "cone " + bits(c.apex) + " " + bits(c.a) + " " + bits(c.angle) + " " + bits(c.height) + " " + look_of(c);
    }
    std::string operator()(const Transformed& t) const {
        return "transformed " + bits(t.A.row[0]) + " " + bits(t.A.row[1]) + " " + bits(t.A.row[2]) + " " + bits(t.b) + " " +
               look_of(t) + " [" + std::visit(*this, t.shape->shape()) + "]";
    }
};

bool parse_count(const std::string& text, long long& value) {
    if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos) return false;
    value = std::stoll(text);
    return true;
}

bool is_hex_digest(const std::string& text) {
    return text.size() == 64 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// "image example1 320x240 png=<hex> scene=<hex> none=N sphere=N plane=N box=N cylinder=N cone=N"
bool parse_image_line(std::istringstream& words, ManifestEntry& entry) {
    std::string size;
    if (!(words >> entry.scene >> size)) return false;
    const std::size_t x = size.find('x');
    long long w = 0, h = 0;
    if (x == std::string::npos || !parse_count(size.substr(0, x), w) || !parse_count(size.substr(x + 1), h)) return false;
    entry.width = int(w), entry.height = int(h);
    std::string word;
    int seen = 0;
    while (words >> word) {
        const std::size_t equals = word.find('=');
        if (equals == std::string::npos) return false;
        const std::string key = word.substr(0, equals), value = word.substr(equals + 1);
        if (key == "png" && is_hex_digest(value)) entry.png_sha256 = value, seen |= 1;
        else if (key == "scene" && is_hex_digest(value)) entry.scene_sha256 = value, seen |= 2;
        else {
            bool known = false;
            for (int k = 0; k < object_kinds; ++k)
                if (key == object_kind_names[k] && parse_count(value, entry.coverage[std::size_t(k)])) known = true, seen |= 4 << k;
            if (!known) return false;
        }
    }
    return seen == (4 << object_kinds) - 1;
}

}  // namespace

const ManifestEntry* Manifest::find(const std::string& scene) const {
    for (const ManifestEntry& entry : entries)
        if (entry.scene == scene) return &entry;
    return nullptr;
}

std::string tolerance_text() {
    return "levels=" + std::to_string(image_tolerance.levels) + " pixels=" + std::to_string(image_tolerance.pixels);
}

std::string manifest_path(const std::string& folder) { return (std::filesystem::path(folder) / "manifest.txt").string(); }

std::string reference_path(const std::string& folder, const std::string& scene) {
    return (std::filesystem::path(folder) / (scene + ".png")).string();
}

Manifest read_manifest(const std::string& folder) {
    const std::string path = manifest_path(folder);
    std::ifstream in(path);
    if (!in) refuse(tr("ref.manifest_missing", {{"path", path}}));
    Manifest manifest;
    std::string line;
    int number = 0;
    bool format_seen = false;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string kind;
        words >> kind;
        bool ok = true;
        if (kind == "format") {
            std::string version;
            ok = (words >> version) && version == "1";
            format_seen = ok;
        } else if (kind == "tolerance") {
            std::getline(words >> std::ws, manifest.tolerance);
            ok = !manifest.tolerance.empty();
        } else if (kind == "image") {
            ManifestEntry entry;
            ok = parse_image_line(words, entry);
            manifest.entries.push_back(entry);
        } else {
            ok = false;
        }
        if (!ok || !format_seen)
            refuse(tr("ref.manifest_bad_line", {{"path", path}, {"line", std::to_string(number)}}));
    }
    if (!format_seen) refuse(tr("ref.manifest_bad_line", {{"path", path}, {"line", "1"}}));
    return manifest;
}

void write_manifest(const std::string& folder, const Manifest& manifest) {
    std::ostringstream text;
    text << "# The reference images of the grader, written by `grader-reference --regenerate`.\n"
         << "# Do not edit by hand: the grader checks every image against its line here.\n"
         << "#   image SCENE WIDTHxHEIGHT png=SHA-256-of-the-PNG scene=SHA-256-of-the-scene-definition\n"
         << "#         none=/sphere=/.../transformed= pixels whose camera ray hits nothing / a sphere / ...\n"
         << "format 1\n"
         << "tolerance " << manifest.tolerance << "\n";
    for (const ManifestEntry& e : manifest.entries) {
        text << "image " << e.scene << ' ' << e.width << 'x' << e.height << " png=" << e.png_sha256
             << " scene=" << e.scene_sha256;
        for (int k = 0; k < object_kinds; ++k) text << ' ' << object_kind_names[k] << '=' << e.coverage[std::size_t(k)];
        text << '\n';
    }
    const std::string path = manifest_path(folder);
    const std::string temporary = path + ".new";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text.str();
        out.close();
        if (!out) throw std::runtime_error("cannot write '" + temporary + "'");
    }
    std::filesystem::rename(temporary, path);
}

std::string describe_scene(const Scene& scene) {
    const Camera& c = scene.camera;
    std::string text = "camera " + bits(c.position()) + " " + bits(c.look_at()) + " " + bits(c.angle()) + " " +
                       std::to_string(c.pixels_x()) + " " + std::to_string(c.pixels_y()) + "\n";
    text += "exposure " + bits(scene.photo_exposure) + "\n";
    for (const Vec3& light : scene.lights) text += "light " + bits(light) + "\n";
    for (const SceneObject& object : scene.objects) text += std::visit(Describer{}, object.shape()) + "\n";
    return text;
}

std::string scene_sha256(const Scene& scene) { return sha256_hex(describe_scene(scene)); }

Image load_reference(const std::string& folder, const Manifest& manifest, const std::string& scene,
                     const std::string& current_scene_sha256, bool& definition_changed) {
    const std::string path = reference_path(folder, scene);
    const ManifestEntry* entry = manifest.find(scene);
    if (entry == nullptr) refuse(tr("ref.not_in_manifest", {{"scene", scene}, {"path", manifest_path(folder)}}));
    if (!std::filesystem::exists(path)) refuse(tr("ref.missing", {{"path", path}}));
    Image image;
    try {
        image = read_png(path, PngFormat::rgb8_only);
    } catch (const ImageError& error) {
        refuse(tr("ref.unreadable", {{"path", path}, {"reason", error.what()}}));
    }
    const std::string size = std::to_string(grading_width) + " x " + std::to_string(grading_height);
    if (image.width != grading_width || image.height != grading_height || entry->width != grading_width ||
        entry->height != grading_height)
        refuse(tr("ref.wrong_size", {{"path", path},
                                     {"size", std::to_string(image.width) + " x " + std::to_string(image.height)},
                                     {"expected", size}}));
    if (sha256_file(path) != entry->png_sha256) refuse(tr("ref.not_manifest", {{"path", path}}));
    definition_changed = entry->scene_sha256 != current_scene_sha256;
    return image;
}

}  // namespace rt::grader
