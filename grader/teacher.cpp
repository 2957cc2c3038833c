// grader-reference --regenerate: the teacher's command that makes the
// reference images. Everything is rendered first and written under
// temporary names; only then are the images renamed into place and the
// manifest written, so an interrupted run leaves the old images intact.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>

#include "core/image.h"
#include "core/scene_registry.h"
#include "grader/exercises.h"
#include "grader/grading.h"
#include "grader/messages/messages.h"
#include "grader/program.h"
#include "grader/images/references.h"
#include "grader/images/render_check.h"
#include "grader/images/sha256.h"

namespace fs = std::filesystem;

namespace rt::grader {

namespace {

struct Pending {
    std::string temporary, final;
};

void remove_all(const std::vector<Pending>& pending) {
    for (const Pending& p : pending) {
        std::error_code ignored;
        fs::remove(p.temporary, ignored);
    }
}

ManifestEntry render_one(const GradingSettings& settings, const std::string& name, std::vector<Pending>& pending) {
    const std::string& folder = settings.references;
    const SceneInfo* info = find_scene(name);
    if (info == nullptr) throw std::runtime_error("the scene " + name + " is not built into grader-reference");
    Scene scene = info->make({});
    scene.camera = scene.camera.with_resolution(grading_width, grading_height);
    // The teacher's code renders in a worker too: the judge holds no exercise code at all.
    const WorkerRender rendered = render_in_worker(settings, name, settings.worker);
    if (!rendered.ok) throw std::runtime_error(rendered.message);
    const CheckedRender& render = rendered.render;
    if (render.nan_pixels > 0 || render.infinite_pixels > 0)
        throw std::runtime_error(tr("teacher.bad_colours", {{"scene", name}}));
    const Pending files{reference_path(folder, name) + ".new", reference_path(folder, name)};
    pending.push_back(files);
    write_png(files.temporary, render.image);
    return {name, grading_width, grading_height, sha256_file(files.temporary), scene_sha256(scene), render.coverage};
}

bool same_pixels(const std::map<std::string, Image>& old_images, const std::string& scene, const std::string& folder) {
    const auto found = old_images.find(scene);
    if (found == old_images.end()) return false;
    try {
        const Image now = read_png(reference_path(folder, scene));
        return now.width == found->second.width && now.height == found->second.height && now.rgb == found->second.rgb;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace

int regenerate_references(const GradingSettings& settings) {
    const std::string& folder = settings.references;
    std::vector<Pending> pending;
    Manifest manifest;
    manifest.tolerance = tolerance_text();
    try {
        fs::create_directories(folder);
        Manifest old;
        try {
            old = read_manifest(folder);
        } catch (const ReferenceError&) {
            // no usable manifest yet: every image counts as new
        }
        // The old pictures, to say afterwards which ones really changed.
        std::map<std::string, Image> old_images;
        for (const GradedScene& scene : graded_scenes()) {
            try {
                old_images[std::string(scene.name)] = read_png(reference_path(folder, std::string(scene.name)));
            } catch (const std::exception&) {
                // missing or unreadable: it counts as changed
            }
        }
        for (const GradedScene& scene : graded_scenes())
            manifest.entries.push_back(render_one(settings, std::string(scene.name), pending));
        for (const Pending& p : pending) fs::rename(p.temporary, p.final);
        pending.clear();
        write_manifest(folder, manifest);
        for (const ManifestEntry& e : manifest.entries) {
            // "changed" only where the pixels changed: a new encoder may write
            // other bytes for the same picture.
            const char* key = old.find(e.scene) == nullptr ? "teacher.new"
                              : same_pixels(old_images, e.scene, folder) ? "teacher.same"
                                                                         : "teacher.changed";
            std::printf("%s\n", tr(key, {{"path", reference_path(folder, e.scene)},
                                         {"size", std::to_string(e.width) + " x " + std::to_string(e.height)}})
                                    .c_str());
        }
        std::printf("%s\n", tr("teacher.done", {{"path", manifest_path(folder)}, {"tolerance", manifest.tolerance}}).c_str());
        return 0;
    } catch (const std::exception& e) {
        remove_all(pending);
        std::fprintf(stderr, "%s\n", tr("ui.error", {{"text", e.what()}}).c_str());
        return 1;
    }
}

}  // namespace rt::grader
