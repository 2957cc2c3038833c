// The manifest: written and read back; scene digests that notice changes;
// and the committed references match the committed manifest.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "core/scene_registry.h"
#include "grader/exercises.h"
#include "grader/images/references.h"

using namespace rt::grader;
namespace fs = std::filesystem;

namespace {

fs::path fresh_folder(const char* name) {
    const fs::path folder = fs::temp_directory_path() / name;
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

rt::Scene graded(const std::string& name) {
    rt::Scene scene = rt::find_scene(name)->make({});
    scene.camera = scene.camera.with_resolution(grading_width, grading_height);
    return scene;
}

}  // namespace

TEST_SUITE("references") {
    TEST_CASE("a manifest is read back as written") {
        const fs::path folder = fresh_folder("grader-manifest-test");
        Manifest m;
        m.tolerance = tolerance_text();
        m.entries.push_back({"example1", 320, 240, std::string(64, 'a'), std::string(64, 'b'), {1, 2, 3, 4, 5, 6, 7}});
        write_manifest(folder.string(), m);
        const Manifest back = read_manifest(folder.string());
        REQUIRE(back.entries.size() == 1);
        CHECK(back.tolerance == m.tolerance);
        CHECK(back.find("example1")->png_sha256 == std::string(64, 'a'));
        CHECK(back.find("example1")->coverage == std::array<long long, object_kinds>{1, 2, 3, 4, 5, 6, 7});
        CHECK(back.find("main") == nullptr);
        CHECK_FALSE(fs::exists(folder / "manifest.txt.new"));
        fs::remove_all(folder);
    }

    TEST_CASE("a damaged manifest is refused with its line number") {
        const fs::path folder = fresh_folder("grader-manifest-bad");
        std::ofstream(folder / "manifest.txt") << "format 1\ntolerance x\nimage example1 320x240 png=zz\n";
        try {
            read_manifest(folder.string());
            FAIL("no error");
        } catch (const ReferenceError& e) {
            CHECK(std::string(e.what()).find("line 3") != std::string::npos);
            CHECK(std::string(e.what()).find("grader-reference --regenerate") != std::string::npos);
        }
        CHECK_THROWS_AS(read_manifest((folder / "nowhere").string()), ReferenceError);
        fs::remove_all(folder);
    }

    TEST_CASE("the scene digest changes with every number of the scene") {
        const rt::Scene scene = graded("main");
        const std::string digest = scene_sha256(scene);
        CHECK(digest == scene_sha256(graded("main")));
        rt::Scene moved = scene;
        moved.lights[0].x += 1e-12;
        CHECK(scene_sha256(moved) != digest);
        rt::Scene brighter = scene;
        brighter.photo_exposure = 1.0000001;
        CHECK(scene_sha256(brighter) != digest);
        rt::Scene other = scene;
        other.camera = other.camera.with_resolution(640, 480);
        CHECK(scene_sha256(other) != digest);
        CHECK(describe_scene(scene).find("sphere ") != std::string::npos);
    }

    TEST_CASE("the committed reference images are the ones the manifest lists") {
        const Manifest manifest = read_manifest(RT_GRADER_REFERENCE_DIR);
        CHECK(manifest.tolerance == tolerance_text());
        for (const GradedScene& s : graded_scenes()) {
            const std::string name(s.name);
            CAPTURE(name);
            bool changed = true;
            const rt::Image image =
                load_reference(RT_GRADER_REFERENCE_DIR, manifest, name, scene_sha256(graded(name)), changed);
            CHECK_FALSE(changed);
            CHECK(image.width == grading_width);
        }
    }
}
