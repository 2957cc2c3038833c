// The worker's one-shot modes: rendering a graded scene, and the stress
// cases of grader --robustness. Each sends one answer frame and ends.
#include <exception>
#include <functional>
#include <new>

#include "core/scene_registry.h"
#include "core/shading.h"
#include "grader/exercises.h"
#include "grader/children/protocol.h"
#include "grader/images/render_check.h"
#include "grader/robustness/robustness_records.h"
#include "grader/worker/render_answer.h"
#include "grader/worker/serve.h"

namespace rt::grader::worker {

namespace {

// Runs work(); an exception from the student's code becomes its text.
template <class Work>
bool capture(std::string& what, Work&& work) {
    try {
        work();
        return true;
    } catch (const std::bad_alloc&) {
        what = "std::bad_alloc";
    } catch (const std::exception& e) {
        what = e.what();
    } catch (...) {
        what = "?";
    }
    return false;
}

stress::Kernels group_kernels(const std::string& group) {
    const stress::Kernels linked = stress::linked_kernels("your code");
    stress::Kernels k;
    k.name = linked.name;
    if (group == "sphere") k.sphere = linked.sphere;
    if (group == "plane") k.plane = linked.plane;
    if (group == "box") k.box = linked.box, k.box_normal = linked.box_normal;
    return k;
}

}  // namespace

int render(Channel& channel, const std::string& scene_name, bool student_grid) {
    const SceneInfo* info = find_scene(scene_name);
    if (info == nullptr) return 3;  // the judge asked for a scene this build does not have
    Scene scene = info->make({});
    scene.camera = scene.camera.with_resolution(grading_width, grading_height);
    CheckedRender result;
    std::string what;
    const bool done = capture(what, [&] { result = render_checked(scene, 0, student_grid); });
    return channel.write_frame(done ? wire::encode_render(result) : wire::encode_render_exception(what)) ? 0 : 1;
}

// Records: oracle TYPE 0|1 | case NAME key=value ... | exception WHAT | done
int robustness(Channel& channel, const std::string& group, std::uint64_t seed) {
    std::string records = encode_record({"oracle", stress::oracle_type(), stress::oracle_available() ? "1" : "0"});
    stress::Options options;
    options.trials = 10000;  // robustness_trials: the judge checks the count
    options.seed = seed;
    stress::Report report;
    std::string what;
    if (capture(what, [&] {
            if (group == "scenes") report = stress::run_scene_cases("your code", options);
            else report = stress::run_kernel_cases(group_kernels(group), options);
        })) {
        for (const stress::CaseResult& c : report.cases) records += encode_record(encode_case(c));
        records += encode_record({"done"});
    } else {
        records += encode_record({"exception", what.substr(0, 2000)});
    }
    return channel.write_frame(records) ? 0 : 1;
}

// How long one call of `function` takes: calls on fixed, ordinary inputs
// until 0.05 s of processor time have passed (at most 200 000). Answers the
// text "CALLS SECONDS"; 3 for a function it does not know.
int timing(Channel& channel, const std::string& function) {
    const Sphere sphere({5, 0, 1}, 1.0);
    const Plane plane({0, 0, 1}, 1.0);
    const Box box({0, 0, 0}, {1, 2, 3});
    Scene scene(Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * pi));
    scene.add(Box({-10, -10, -1}, {10, 10, 0}, {.ambient = 0.0, .reflection = 1.0}));
    scene.add(Box({4, -1, 4}, {6, 1, 6}));
    volatile double sink = 0.0;  // keeps the calls from being optimised away
    std::function<void(int)> call;
    if (function == "Sphere::intersect") call = [&](int k) { sink = sink + sphere.intersect({-1, 0, 1}, {1, 0.001 * (k % 64), 0}); };
    else if (function == "Sphere::get_normal") call = [&](int k) { sink = sink + sphere.get_normal({4, 0.0001 * (k % 64), 1}).x; };
    else if (function == "Plane::intersect") call = [&](int k) { sink = sink + plane.intersect({0, 0, 2}, {0.01 * (k % 64), 0, -1}); };
    else if (function == "Box::get_normal") call = [&](int k) { sink = sink + box.get_normal({0.5, 0.01 * (k % 64), 3}).z; };
    else if (function == "diffuse_shader") call = [&](int k) { sink = sink + diffuse_shader(normalize({0.01 * (k % 64), 0, 1}), {0, 0, 1}); };
    else if (function == "reflected_direction") call = [&](int k) { sink = sink + reflected_direction(normalize({-1, 0.01 * (k % 64), 1}), {0, 0, 1}).x; };
    else if (function == "reflection_shader")
        call = [&](int k) { sink = sink + reflection_shader(normalize({-1, 0.001 * (k % 64), 1}), {0, 0, 1}, {0, 0, 0}, scene, 1).x; };
    else return 3;
    const double start = process_cpu_seconds();
    long long calls = 0;
    std::string what;
    const bool done = capture(what, [&] {
        while (calls < 200000 && process_cpu_seconds() - start < 0.05)
            for (int k = 0; k < 16; ++k) call(int(calls++));
    });
    if (!done) return channel.write_frame("exception " + what.substr(0, 200)) ? 0 : 1;
    return channel.write_frame(std::to_string(calls) + " " + std::to_string(process_cpu_seconds() - start)) ? 0 : 1;
}

}  // namespace rt::grader::worker
