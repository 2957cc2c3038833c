// The reference images the grader compares with, and their manifest.
//
// grader/references/ holds one PNG per graded scene and manifest.txt, which
// a teacher's `grader-reference --regenerate` writes. Per image it records
// the resolution, the SHA-256 of the PNG file, the SHA-256 of the scene's
// definition (camera, lights, objects: see describe_scene) and how many
// pixels show each kind of object; and once, the tolerance in force.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/scene.h"
#include "grader/images/render_check.h"

namespace rt::grader {

// A problem with the reference images; the message (in the current
// language) says what is wrong and what to do.
struct ReferenceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct ManifestEntry {
    std::string scene;
    int width = 0, height = 0;
    std::string png_sha256;
    std::string scene_sha256;
    std::array<long long, object_kinds> coverage{};  // pixels: nothing, spheres, ..., mapped objects
};

struct Manifest {
    std::string tolerance;  // as written by tolerance_text()
    std::vector<ManifestEntry> entries;
    const ManifestEntry* find(const std::string& scene) const;
};

std::string tolerance_text();  // the tolerance in force, e.g. "levels=2 pixels=40"

std::string manifest_path(const std::string& folder);
std::string reference_path(const std::string& folder, const std::string& scene);

// Throws ReferenceError if the file is missing or malformed (with its line).
Manifest read_manifest(const std::string& folder);
// Writes manifest.txt atomically (a temporary file, then renamed).
void write_manifest(const std::string& folder, const Manifest& manifest);

// The scene as canonical text: every number as the 16 hex digits of its bits,
// so that the smallest change to a scene file changes its hash.
std::string describe_scene(const Scene& scene);
std::string scene_sha256(const Scene& scene);

// The reference image of `scene`, checked: readable, 8-bit RGB, of the
// grading size, and the very file the manifest names. Throws ReferenceError.
// Sets `definition_changed` if the scene is no longer the one the image
// was made from (a warning, not an error).
Image load_reference(const std::string& folder, const Manifest& manifest, const std::string& scene,
                     const std::string& current_scene_sha256, bool& definition_changed);

}  // namespace rt::grader
