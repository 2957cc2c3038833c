// The list of scenes the programs know, filled by the files in
// exercises/scenes/. Each of those files describes one scene like this:
//
//     RT_SCENE(example1, "One red sphere, no light") {
//         rt::Scene scene(rt::Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * rt::pi));
//         ...
//         return scene;
//     }
//
// The build compiles every .cpp file in exercises/scenes/, and RT_SCENE
// enters the scene in the list under its name: `render --list` shows it.
#pragma once

#include <string>
#include <vector>

#include "core/scene.h"

namespace rt {

// Settings a generated scene may use (`render random --count N --seed S`);
// the tutorial's scenes ignore them.
struct SceneParams {
    long long count = 1000;  // how many objects
    unsigned seed = 1;       // seed of the random numbers
};

using SceneFactory = Scene (*)(const SceneParams&);

struct SceneInfo {
    std::string name;
    std::string description;
    SceneFactory make;
};

// All known scenes, sorted by name.
std::vector<SceneInfo> all_scenes();

// The scene of that name, or nullptr.
const SceneInfo* find_scene(const std::string& name);

// Enters a scene into the list (RT_SCENE does this for you).
struct SceneRegistration {
    SceneRegistration(const char* name, const char* description, SceneFactory make);
};

}  // namespace rt

#define RT_SCENE(name, description)                                                         \
    static rt::Scene rt_scene_##name(const rt::SceneParams& params);                        \
    static const rt::SceneRegistration rt_registration_##name(#name, description, &rt_scene_##name); \
    static rt::Scene rt_scene_##name([[maybe_unused]] const rt::SceneParams& params)
