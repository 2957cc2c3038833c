#include "core/scene_registry.h"

#include <algorithm>

namespace rt {

namespace {

// A function-local static: filled by the registrations, which run before
// main() in an order C++ leaves open.
std::vector<SceneInfo>& registry() {
    static std::vector<SceneInfo> scenes;
    return scenes;
}

}  // namespace

SceneRegistration::SceneRegistration(const char* name, const char* description, SceneFactory make) {
    registry().push_back({name, description, make});
}

std::vector<SceneInfo> all_scenes() {
    std::vector<SceneInfo> scenes = registry();
    std::sort(scenes.begin(), scenes.end(), [](const SceneInfo& a, const SceneInfo& b) { return a.name < b.name; });
    return scenes;
}

const SceneInfo* find_scene(const std::string& name) {
    for (const SceneInfo& scene : registry())
        if (scene.name == name) return &scene;
    return nullptr;
}

}  // namespace rt
