#include "grader/grading.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "core/parallel.h"
#include "core/scene_registry.h"
#include "grader/children/child.h"
#include "grader/children/child_support.h"
#include "grader/images/image_compare.h"
#include "grader/messages/messages.h"
#include "grader/children/protocol.h"
#include "grader/images/references.h"
#include "grader/images/sha256.h"
#include "grader/images/render_check.h"
#include "grader/report/utf8.h"
#include "grader/worker/render_answer.h"
#include "grader/worker/wire.h"
#include "grader/worker/worker_process.h"

namespace fs = std::filesystem;

namespace rt::grader {

std::string_view outcome_name(Outcome outcome) {
    switch (outcome) {
        case Outcome::passed: return "passed";
        case Outcome::failed: return "failed";
        case Outcome::blocked: return "blocked";
        case Outcome::crashed: return "crashed";
        case Outcome::timed_out: return "timed_out";
        case Outcome::not_run: return "not_run";
    }
    return "?";
}

int ExerciseResult::count(bool images, bool passed_only) const {
    int n = 0;
    for (const CheckResult& c : checks)
        if (c.image == images && (!passed_only || c.outcome == Outcome::passed)) ++n;
    return n;
}

bool ExerciseResult::passed() const {
    return std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.outcome == Outcome::passed; });
}

bool ExerciseResult::unit_checks_passed() const { return count(false, true) == count(false, false); }

bool ExerciseResult::unit_checks_crashed() const {
    return std::any_of(checks.begin(), checks.end(), [](const CheckResult& c) {
        return !c.image && (c.outcome == Outcome::crashed || c.outcome == Outcome::timed_out);
    });
}

bool ExerciseResult::unit_checks_blocked() const {
    return std::any_of(checks.begin(), checks.end(),
                       [](const CheckResult& c) { return !c.image && c.outcome == Outcome::blocked; });
}

bool GradingReport::all_passed() const {
    return std::all_of(exercises.begin(), exercises.end(), [](const ExerciseResult& e) { return e.passed(); });
}

bool ExerciseResult::judged_passed() const {
    if (not_implemented) return false;
    return std::all_of(checks.begin(), checks.end(),
                       [](const CheckResult& c) { return c.outcome == Outcome::passed || !c.counted; });
}

bool GradingReport::judged_passed() const {
    return std::all_of(exercises.begin(), exercises.end(), [](const ExerciseResult& e) { return e.judged_passed(); });
}

namespace {

// ---- unit checks ------------------------------------------------------------------

struct UnitRun {
    const GradingSettings& settings;
    const WorkFolder& work;
    const Exercise& exercise;
    const std::string& worker;
    std::map<std::string, CheckResult> done;
    std::map<std::string, CallTiming> calls;

    CheckResult& result(const std::string& name) {
        CheckResult& r = done[name];
        r.id = name;
        r.title = tr(name);
        return r;
    }

    // One child runs the checks `names`; returns false if it did not get
    // through all of them. The child is the grader itself (no student code):
    // a crash of the student's code ends only that check's worker, and the
    // child reports it as a "trouble" record.
    void run_checks(const std::vector<std::string>& names) {
        const std::string tag(exercise.id);
        const std::string records = work.file(tag + ".txt"), log = work.file(tag + ".log");
        std::string only;
        for (const std::string& n : names) only += (only.empty() ? "" : ",") + n;
        // The child waits for at most one worker at a time, each bounded by its limits.
        ChildLimits child_limits = settings.limits;
        child_limits.timeout_seconds = double(names.size() + 1) * (worker_limits(settings.limits).wall_seconds + 1.0);
        // The records come back through a pipe (no file another process of
        // the user could rewrite); Windows: a file in the private work folder.
#if defined(_WIN32)
        const std::string result_to = records;
        std::string* channel = nullptr;
#else
        const std::string result_to = "fd:3";
        std::string channel_text;
        std::string* channel = &channel_text;
#endif
        const ChildOutcome outcome = run_child(
            settings.program,
            {"--internal-child", "unit", std::string(exercise.id), "--result", result_to, "--only", only, "--lang",
             std::string(language_code(current_language())), "--seed", std::to_string(settings.seed), "--worker",
             worker, "--timeout", seconds_text(settings.limits.timeout_seconds), "--memory",
             std::to_string(settings.limits.memory_mb)},
            child_limits, log, channel);
        if (outcome.kind == ChildOutcome::Kind::failed_to_start) throw std::runtime_error(outcome.error);
        std::string running;
        bool finished = false;
        for (const Record& r : channel != nullptr ? parse_records(*channel) : read_records(records)) {
            if (r.empty()) continue;
            if (r[0] == "start" && r.size() >= 2) running = r[1];
            else if (r[0] == "done") finished = true;
            else if (r[0] == "pass" && r.size() >= 2) result(r[1]).outcome = Outcome::passed, running.clear();
            else if (r[0] == "timing" && r.size() >= 6) {
                CallTiming& t = calls[valid_utf8(r[2])];
                t.calls += std::strtoll(r[3].c_str(), nullptr, 10);
                t.seconds += std::strtod(r[4].c_str(), nullptr);
                t.stub_answers += std::strtoll(r[5].c_str(), nullptr, 10);
            } else if (r[0] == "output" && r.size() >= 4)
                result(r[1]).printed = printed_output(r[2], std::size_t(std::strtoull(r[3].c_str(), nullptr, 10)));
            else if (r[0] == "fail" && r.size() >= 4) {
                CheckResult& c = result(r[1]);
                c.outcome = Outcome::failed, c.hint = r[2], c.message = with_hint(r[3], c.hint) + c.printed;
                running.clear();
            } else if (r[0] == "exception" && r.size() >= 3) {
                CheckResult& c = result(r[1]);
                c.outcome = Outcome::crashed, c.hint = "common.hint.exception";
                c.message = with_hint(exception_text(r[2], settings.limits), c.hint) + c.printed;
                running.clear();
            } else if (r[0] == "trouble" && r.size() >= 5) {
                const auto kind = trouble_kind_from_name(r[2]);
                if (!kind) continue;
                CheckResult& c = result(r[1]);
                const TroubleText text = trouble_text({*kind, r[3], r[4]}, exercise.id, settings.limits);
                c.outcome = text.not_run ? Outcome::not_run : text.timed_out ? Outcome::timed_out : Outcome::crashed;
                c.hint = text.hint;
                c.message = text.message + c.printed;
                running.clear();
            }
        }
        if (finished && outcome.kind == ChildOutcome::Kind::exited) return;
        // The child itself ended in the middle of a check: a fault of the
        // grader, not of the student's code (which runs only in workers).
        throw std::runtime_error("the unit-check child of " + std::string(exercise.id) + " ended unexpectedly" +
                                 (outcome.kind == ChildOutcome::Kind::crashed ? " (" + outcome.crash_name + ")" : "") +
                                 (running.empty() ? "" : " during " + running));
    }

    // `names`: the checks of the exercise (list_checks; not thread-safe, so the caller lists them).
    std::vector<CheckResult> run(const std::vector<std::string>& names) {
        run_checks(names);
        std::vector<CheckResult> results;
        for (const std::string& name : names) {
            const bool ran = done.count(name) != 0;
            CheckResult& c = result(name);
            if (!ran) c.message = tr("ui.not_run");
            results.push_back(c);
        }
        return results;
    }
};

// ---- image checks -----------------------------------------------------------------

// "your sphere covers 1 204 pixels, the reference 3 318" for each kind of
// object whose silhouette differs by more than the tolerance allows.
std::string silhouette_text(const std::string& scene_name, const CheckedRender& render,
                            const std::array<long long, object_kinds>& reference) {
    std::array<int, object_kinds> objects{};
    if (const SceneInfo* info = find_scene(scene_name))
        for (const SceneObject& o : info->make({}).objects) ++objects[1 + o.shape().index()];
    std::string text;
    for (int kind = spheres; kind < object_kinds; ++kind) {
        const long long mine = render.coverage[std::size_t(kind)], theirs = reference[std::size_t(kind)];
        if (std::llabs(mine - theirs) <= image_tolerance.pixels) continue;
        const std::string key = std::string("ui.silhouette.") + object_kind_names[kind] +
                                (objects[std::size_t(kind)] == 1 ? ".one" : ".many");
        text += "\n" + tr(key, {{"yours", group_digits(mine)}, {"reference", group_digits(theirs)}});
    }
    return text.empty() ? text : "\n" + tr("ui.silhouette_heading") + text;
}

std::string bad_colour_text(const CheckedRender& render) {
    std::string text;
    if (render.nan_pixels > 0) text += tr("ui.nan_pixels", {{"count", group_digits(render.nan_pixels)}}) + " ";
    if (render.infinite_pixels > 0) text += tr("ui.infinite_pixels", {{"count", group_digits(render.infinite_pixels)}}) + " ";
    return text + tr("ui.first_bad_pixel", {{"row", std::to_string(render.first_bad_row)},
                                            {"column", std::to_string(render.first_bad_column)}});
}

// The pictures of sheet 13 are rendered with the student's grid as the
// search: a right grid gives the plain search's picture exactly, so no
// pixel may differ at all. Every other picture has the measured tolerance.
const ImageTolerance exact_tolerance{0, 0};
const ImageTolerance& tolerance_for(const std::string& scene) {
    const GradedScene* s = find_graded_scene(scene);
    return s != nullptr && s->student_grid ? exact_tolerance : image_tolerance;
}

struct ScenePictures {
    std::vector<std::string> paths;  // render, difference, strip
    Comparison comparison;
};

ScenePictures write_pictures(const std::string& folder, const std::string& scene, const Image& mine, const Image& reference) {
    ScenePictures result;
    result.comparison = compare_images(mine, reference, tolerance_for(scene));
    const Image difference = difference_picture(mine, reference);
    const Image strip = side_by_side(mine, reference, difference);
    const fs::path base(folder);
    result.paths = {(base / (scene + ".png")).string(), (base / (scene + "-difference.png")).string(),
                    (base / (scene + "-strip.png")).string()};
    write_png(result.paths[0], mine);
    write_png(result.paths[1], difference);
    write_png(result.paths[2], strip);
    return result;
}

void remove_pictures(const std::string& folder, const std::string& scene) {
    std::vector<std::string> names{scene};
    for (const Exercise& e : exercises()) names.push_back(scene + "-" + std::string(e.id));  // the swap-in renders
    for (const std::string& name : names)
        for (const char* suffix : {".png", "-difference.png", "-strip.png"}) {
            std::error_code ignored;
            fs::remove(fs::path(folder) / (name + suffix), ignored);
        }
}

void judge_image(CheckResult& check, const WorkerRender& rendered, const ScenePictures& pictures,
                 const ManifestEntry& entry) {
    check.pictures = pictures.paths;
    const Comparison& c = pictures.comparison;
    const CheckedRender& r = rendered.render;
    const std::string where = tr("ui.pictures", {{"path", pictures.paths[2]}});
    const double percent = 100.0 * double(c.differing) / double(grading_width * grading_height);
    std::ostringstream share;
    share.precision(percent < 1.0 ? 2 : 3);
    share << percent;
    const ImageTolerance& tolerance = tolerance_for(entry.scene);
    const std::string numbers = tr("ui.image_numbers", {{"count", group_digits(c.differing)}, {"percent", share.str()},
                                                        {"levels", std::to_string(tolerance.levels)},
                                                        {"largest", std::to_string(c.largest)},
                                                        {"allowed", std::to_string(tolerance.pixels)}});
    if (r.nan_pixels > 0 || r.infinite_pixels > 0) {
        check.outcome = Outcome::failed, check.hint = "common.hint.bad_colour";
        check.message = with_hint(bad_colour_text(r), check.hint) + "\n" + where;
    } else if (!c.passed) {
        check.outcome = Outcome::failed, check.hint = "common.hint.image";
        check.message = with_hint(numbers + silhouette_text(entry.scene, r, entry.coverage), check.hint) + "\n" + where;
    } else {
        check.outcome = Outcome::passed;
        check.message = numbers;  // shown with --verbose
    }
}

std::string list_numbers(const std::vector<int>& numbers) {
    std::string text;
    for (std::size_t k = 0; k < numbers.size(); ++k) {
        if (k > 0) text += k + 1 == numbers.size() ? tr("ui.and") : ", ";
        text += std::to_string(numbers[k]);
    }
    return text;
}

std::string needs_text(const std::vector<int>& numbers) {
    return tr(numbers.size() == 1 ? "ui.needs_one" : "ui.needs_many", {{"list", list_numbers(numbers)}});
}

// ---- the whole run ----------------------------------------------------------------

// The exercises whose unit checks must run: the requested ones, all those
// their checks and pictures depend on, and what those depend on in turn
// (exercise 12's picture needs exercise 10, whose checks need exercise 8).
std::vector<int> unit_exercises(const std::vector<int>& requested) {
    std::set<int> needed(requested.begin(), requested.end());
    for (int number : requested) {
        const Exercise* e = find_exercise(number);
        for (std::string_view scene : e->scenes) {
            const GradedScene* s = find_graded_scene(scene);
            needed.insert(s->runs.begin(), s->runs.end());
        }
    }
    for (bool grew = true; grew;) {
        grew = false;
        for (int number : std::set<int>(needed))
            for (int n : find_exercise(number)->unit_needs) grew |= needed.insert(n).second;
    }
    return {needed.begin(), needed.end()};
}

struct References {
    Manifest manifest;
    std::map<std::string, Image> images;
    std::set<std::string> stale;  // scenes changed since their image was made
};

References load_references(const GradingSettings& settings, const std::vector<int>& requested,
                           std::vector<std::string>& warnings) {
    References refs;
    refs.manifest = read_manifest(settings.references);
    if (refs.manifest.tolerance != tolerance_text())
        warnings.push_back(tr("ref.tolerance_changed", {{"made", refs.manifest.tolerance}, {"now", tolerance_text()}}));
    for (int number : requested)
        for (std::string_view scene_view : find_exercise(number)->scenes) {
            const std::string scene(scene_view);
            if (refs.images.count(scene)) continue;
            const SceneInfo* info = find_scene(scene);
            if (info == nullptr) throw std::runtime_error("the scene " + scene + " is not built into the grader");
            Scene definition = info->make({});
            definition.camera = definition.camera.with_resolution(grading_width, grading_height);
            bool changed = false;
            refs.images[scene] =
                load_reference(settings.references, refs.manifest, scene, scene_sha256(definition), changed);
            if (changed) refs.stale.insert(scene);
        }
    return refs;
}

// What an exercise waits for if it fails only because it waits (its unit
// checks are blocked): the root causes, not the exercise in between.
std::set<int> root_causes(int d, const std::map<int, ExerciseResult>& units) {
    const ExerciseResult& r = units.at(d);
    std::set<int> causes;
    for (const CheckResult& c : r.checks) {
        if (c.outcome == Outcome::passed) continue;
        if (c.outcome != Outcome::blocked) return {d};
        causes.insert(c.blocked_by.begin(), c.blocked_by.end());
    }
    return causes.empty() ? std::set<int>{d} : causes;
}

// The exercises (other than `self`) an image check of `scene` waits for.
std::vector<int> image_blockers(const GradedScene& scene, int self, const std::map<int, ExerciseResult>& units) {
    std::set<int> blockers;
    for (int d : scene.needs)
        if (d != self && !units.at(d).unit_checks_passed()) blockers.merge(root_causes(d, units));
    for (int d : scene.runs)
        if (d != self && units.at(d).unit_checks_crashed()) blockers.insert(d);
    blockers.erase(self);
    return {blockers.begin(), blockers.end()};
}

void block_units(ExerciseResult& result, const std::map<int, ExerciseResult>& units) {
    std::vector<int> failing;
    for (int d : result.exercise->unit_needs)
        if (!units.at(d).unit_checks_passed()) failing.push_back(d);
    if (failing.empty()) return;
    // A wrong answer, crash or time-out here may well come from the other
    // exercise, and so may the checks not run after such time-outs.
    for (CheckResult& c : result.checks)
        if (c.outcome == Outcome::failed || c.outcome == Outcome::crashed || c.outcome == Outcome::timed_out ||
            c.outcome == Outcome::not_run) {
            c.outcome = Outcome::blocked, c.blocked_by = failing, c.hint.clear(), c.counted = false;
            c.message = needs_text(failing) + " " + tr("ui.left_out");
        }
}


// Runs the tasks on a few threads (each task mostly waits for its child
// process); the first exception is passed on.
void run_parallel(const std::vector<std::function<void()>>& tasks) {
    parallel_for(int(tasks.size()), std::clamp(int(std::thread::hardware_concurrency()), 2, 8),
                 [&](int k, int) { tasks[std::size_t(k)](); });
}

std::map<int, ExerciseResult> run_unit_checks(const GradingSettings& settings, const WorkFolder& work,
                                              const std::vector<int>& requested) {
    std::map<int, ExerciseResult> units;  // its elements stay where they are: the tasks fill them in
    std::vector<std::function<void()>> tasks;
    for (int number : unit_exercises(requested)) {
        ExerciseResult& r = units[number];
        r.exercise = find_exercise(number);
        std::vector<std::string> names = list_checks(std::string(r.exercise->id));
        // Checks that call other exercises too (10 calls 8 and 9) run with
        // the teacher's code for those where the build has swap-in.
        const bool swap = !r.exercise->unit_needs.empty() && settings.swap_workers.count(number) != 0;
        const std::string& worker = swap ? settings.swap_workers.at(number) : settings.worker;
        tasks.push_back([&settings, &work, &r, names, swap, &worker] {
            UnitRun run{settings, work, *r.exercise, worker, {}, {}};
            r.checks = run.run(names);
            r.calls = run.calls;
            if (swap)
                for (CheckResult& c : r.checks) c.swapped = r.exercise->unit_needs;
            // Not implemented: the function answered, and only as the stub does.
            const auto own = r.calls.find(std::string(r.exercise->function));
            r.not_implemented = own != r.calls.end() && own->second.calls > 0 &&
                                own->second.stub_answers == own->second.calls && !r.unit_checks_crashed();
            // The first check saw only stub-like answers, the others did not:
            // the function has code, so the first check must not say "stub".
            const std::string first = std::string(r.exercise->id) + ".implemented";
            for (CheckResult& c : r.checks)
                if (!r.not_implemented && c.id == first && c.outcome == Outcome::failed &&
                    c.hint == std::string(r.exercise->id) + ".hint.not_implemented") {
                    c.hint.clear();
                    c.message = tr("common.stub_here", {{"function", std::string(r.exercise->function)}}) + c.printed;
                }
        });
    }
    run_parallel(tasks);
    for (auto& [number, r] : units)
        if (r.checks.empty() || r.checks.front().swapped.empty()) block_units(r, units);
    return units;
}

// The image checks, scene by scene, each with the exercise it belongs to.
using ImageChecks = std::map<std::string, std::vector<std::pair<int, CheckResult>>>;

ImageChecks plan_image_checks(const GradingSettings& settings, const std::vector<int>& requested,
                              const std::map<int, ExerciseResult>& units) {
    ImageChecks plan;
    const bool swap = !settings.swap_workers.empty();
    for (int number : requested) {
        const Exercise& e = *find_exercise(number);
        for (std::string_view scene : e.scenes) {
            CheckResult check;
            check.id = std::string(e.id) + ".image." + std::string(scene);
            check.title = tr("ui.image_title", {{"scene", std::string(scene)}});
            check.image = true;
            // With swap-in the picture of N is judged with the teacher's code for
            // everything else, so it waits for nothing; without, it waits for
            // the exercises it needs, and is left out of the score meanwhile.
            if (!swap) check.blocked_by = image_blockers(*find_graded_scene(scene), number, units);
            if (units.at(number).unit_checks_crashed()) {
                check.outcome = Outcome::blocked, check.blocked_by = {number}, check.message = tr("ui.image_own_crash");
            } else if (units.at(number).not_implemented && !units.at(number).unit_checks_blocked()) {
                check.outcome = Outcome::failed, check.hint = std::string(e.id) + ".hint.not_implemented";
                check.message = with_hint(tr("ui.image_not_implemented", {{"function", std::string(e.function)}}), check.hint);
            } else if (!check.blocked_by.empty()) {
                check.outcome = Outcome::blocked, check.message = needs_text(check.blocked_by) + " " + tr("ui.left_out");
                check.counted = false;
            }
            plan[std::string(scene)].push_back({number, check});
        }
    }
    return plan;
}

// ---- slow functions ----------------------------------------------------------------

// Seconds per call of `function` in `worker` (its `time` mode); nullopt if
// it did not finish (a call that alone takes longer than the limit is +inf).
std::optional<double> seconds_per_call(const std::string& worker, const std::string& function, const ChildLimits& limits) {
    WorkerLimits w = worker_limits(limits);
    w.cpu_seconds = std::min(2.0, limits.timeout_seconds);
    w.wall_seconds = 3.0 * w.cpu_seconds + 2.0;
    WorkerProcess timing(worker, {"time", function}, w, false, 256);
    if (!timing.started()) return std::nullopt;
    const WorkerEnd end = timing.finish();
    if (end.kind == WorkerEnd::Kind::cpu_time || end.kind == WorkerEnd::Kind::wall_time) return inf;
    const std::optional<std::string_view> payload = timing.single_answer();
    if (end.kind != WorkerEnd::Kind::exited || end.exit_code != 0 || !payload) return std::nullopt;
    const std::string text(*payload);
    long long calls = 0;
    double seconds = 0.0;
    if (std::sscanf(text.c_str(), "%lld %lf", &calls, &seconds) != 2 || calls <= 0 || !(seconds >= 0.0)) return std::nullopt;
    return seconds / double(calls);
}

std::string per_call_text(double seconds) {
    if (seconds == inf) return tr("ui.slow.forever");
    char text[40];
    if (seconds >= 1e-3) std::snprintf(text, sizeof text, "%.3g ms", seconds * 1e3);
    else std::snprintf(text, sizeof text, "%.3g \u00b5s", seconds * 1e6);
    return text;
}

struct SlowFunction {
    int exercise = 0;
    std::string words;  // "your Sphere::intersect takes 40 µs per call, the teacher's 0.05 µs"
};

// Of the exercises whose code rendering ran, the one whose function is
// slowest against the teacher's (or, without the teacher's worker, slowest).
std::optional<SlowFunction> slowest(const GradingSettings& settings, const std::vector<int>& suspects) {
    std::optional<SlowFunction> worst;
    double worst_ratio = 0.0;
    for (int number : suspects) {
        const Exercise& e = *find_exercise(number);
        const std::string function(e.function);
        const std::optional<double> mine = seconds_per_call(settings.worker, function, settings.limits);
        if (!mine) continue;
        std::optional<double> teacher;
        if (!settings.reference_worker.empty())
            teacher = seconds_per_call(settings.reference_worker, function, settings.limits);
        const double ratio = teacher && *teacher > 0.0 ? *mine / *teacher : *mine / 1e-7;
        if (worst && ratio <= worst_ratio) continue;
        worst_ratio = ratio;
        SlowFunction slow{number, tr("ui.slow.mine", {{"function", function}, {"time", per_call_text(*mine)}})};
        if (teacher) slow.words += tr("ui.slow.teacher", {{"time", per_call_text(*teacher)}});
        worst = slow;
    }
    // Only a function clearly slower than it needs to be is named.
    if (worst && worst_ratio < 20.0) return std::nullopt;
    return worst;
}

// A picture that timed out because of a slow function: that, not "a loop that never ends".
void slow_message(CheckResult& check, const GradingSettings& settings, const std::string& scene, const SlowFunction& slow,
                  const std::string& printed) {
    check.hint = "common.hint.slow";
    check.message = with_hint(tr("ui.rendering", {{"scene", scene}}) + ": " +
                                  tr("ui.timed_out", {{"seconds", seconds_text(std::max(1.0, std::ceil(settings.limits.timeout_seconds)))}}) +
                                  "\n" + slow.words,
                              check.hint) +
                    printed;
}

bool decided(const CheckResult& c) {
    return c.outcome == Outcome::blocked || c.outcome == Outcome::failed || !c.counted;
}

// The exercises other than `self` that rendering the scene runs and that do not pass their checks.
std::vector<int> failing_others(const GradedScene& scene, int self, const std::map<int, ExerciseResult>& units) {
    std::vector<int> failing;
    for (int d : scene.runs)
        if (d != self && units.count(d) && !units.at(d).unit_checks_passed()) failing.push_back(d);
    return failing;
}

// Renders the scene (unless every check of it is decided already), writes
// its pictures and judges its checks. The student's own render is what the
// pictures show; where it does not match and the build has swap-in, each
// exercise is judged on a render with only its own function the student's.
void run_scene(const GradingSettings& settings, const References& refs, const std::map<int, ExerciseResult>& units,
               const std::string& scene, std::vector<std::pair<int, CheckResult>>& checks) {
    const bool wanted = std::any_of(checks.begin(), checks.end(), [](const auto& c) { return !decided(c.second); });
    remove_pictures(settings.output, scene);  // old pictures would show another state of the code
    if (!wanted) return;
    const GradedScene& graded = *find_graded_scene(scene);
    // An exercise whose checks ran out of time would make the student's own
    // render run out of time too: with swap-in, go straight to the renders
    // that judge each exercise alone.
    const bool hopeless = !settings.swap_workers.empty() && std::any_of(graded.runs.begin(), graded.runs.end(), [&](int d) {
        return units.count(d) && units.at(d).unit_checks_crashed();
    });
    WorkerRender rendered;
    if (hopeless) rendered.outcome = Outcome::timed_out, rendered.message = tr("ui.rendering", {{"scene", scene}});
    else rendered = render_in_worker(settings, scene, settings.worker);
    ScenePictures pictures;
    if (rendered.ok) pictures = write_pictures(settings.output, scene, rendered.render.image, refs.images.at(scene));
    const ManifestEntry& entry = *refs.manifest.find(scene);
    const bool own_render_passes = rendered.ok && pictures.comparison.passed && rendered.render.nan_pixels == 0 &&
                                   rendered.render.infinite_pixels == 0;
    std::optional<SlowFunction> slow;
    bool slow_checked = false;
    for (auto& [number, check] : checks) {
        if (decided(check)) continue;
        if (own_render_passes || settings.swap_workers.empty()) {
            if (rendered.ok) {
                judge_image(check, rendered, pictures, entry);
                check.printed = rendered.printed;
            } else if (rendered.outcome == Outcome::timed_out) {
                // Charged to the function that is slow: it times out; the
                // others wait for it (and are left out of the score meanwhile).
                if (!slow_checked) slow = slowest(settings, graded.runs), slow_checked = true;
                if (slow && slow->exercise != number) {
                    check.outcome = Outcome::blocked, check.blocked_by = {slow->exercise}, check.counted = false;
                    check.message = tr("ui.slow.waits", {{"number", std::to_string(slow->exercise)}}) + " " + tr("ui.left_out");
                } else {
                    check.outcome = rendered.outcome, check.hint = rendered.hint, check.message = rendered.message;
                    if (slow) slow_message(check, settings, scene, *slow, rendered.printed);
                }
            } else {
                check.outcome = rendered.outcome, check.message = rendered.message, check.hint = rendered.hint;
            }
            continue;
        }
        // Swap-in: the student's function of this exercise, the teacher's code for the rest.
        const Exercise& e = *find_exercise(number);
        const WorkerRender alone = render_in_worker(settings, scene, settings.swap_workers.at(number));
        for (int d : graded.runs)
            if (d != number) check.swapped.push_back(d);
        if (!alone.ok) {
            check.outcome = alone.outcome, check.message = alone.message, check.hint = alone.hint;
            if (alone.outcome == Outcome::timed_out)
                if (const auto slow_one = slowest(settings, {number})) slow_message(check, settings, scene, *slow_one, alone.printed);
            continue;
        }
        const std::string name = scene + "-" + std::string(e.id);
        const ScenePictures own = write_pictures(settings.output, name, alone.render.image, refs.images.at(scene));
        judge_image(check, alone, own, entry);
        check.printed = alone.printed;
        const std::string note = tr(check.outcome == Outcome::passed ? "ui.swap_passed" : "ui.swap_failed",
                                    {{"function", std::string(e.function)}, {"scene", scene}});
        const std::vector<int> others = failing_others(graded, number, units);
        check.message = note + (check.outcome == Outcome::passed && !others.empty()
                                    ? " " + tr("ui.swap_culprits", {{"list", list_numbers(others)}})
                                    : std::string()) +
                        "\n" + check.message;
    }
}

}  // namespace

// Renders the scene in a worker. Its answer is data: its size and counts
// are checked before it is used.
WorkerRender render_in_worker(const GradingSettings& settings, const std::string& scene, const std::string& program) {
    std::vector<std::string> arguments{"render", scene};
    if (const GradedScene* graded = find_graded_scene(scene); graded != nullptr && graded->student_grid)
        arguments.push_back("grid");  // sheet 13: the student's grid is the search
    WorkerProcess worker(program, arguments, worker_limits(settings.limits), false, wire::max_frame + 4);
    if (!worker.started()) throw std::runtime_error("cannot start the worker that runs the student's code: " + worker.error());
    const WorkerEnd end = worker.finish();
    WorkerRender result;
    const std::string what = tr("ui.rendering", {{"scene", scene}});
    const std::string printed = printed_output(worker.output());
    auto trouble = [&](const WorkerTrouble& t) {
        const TroubleText text = trouble_text(t, "", settings.limits);
        result.outcome = text.timed_out ? Outcome::timed_out : Outcome::crashed;
        result.hint = text.hint;
        result.message = what + ": " + text.message + printed;
        return result;
    };
    if (end.kind != WorkerEnd::Kind::exited || end.exit_code != 0) return trouble(trouble_from_end(end));
    const std::optional<std::string_view> payload = worker.single_answer();
    if (!payload) return trouble({WorkerTrouble::Kind::malformed, "", "not one whole answer"});
    wire::RenderAnswer answer;
    try {
        answer = wire::decode_render(*payload, grading_width, grading_height);
    } catch (const wire::WireError& e) {
        return trouble({WorkerTrouble::Kind::malformed, "", e.what()});
    }
    if (!answer.render) {
        result.outcome = Outcome::crashed, result.hint = "common.hint.exception";
        result.message = with_hint(what + ": " + exception_text(answer.exception, settings.limits), result.hint) + printed;
        return result;
    }
    result.render = std::move(*answer.render);
    result.printed = printed;
    result.ok = true;
    return result;
}

std::vector<GradedFile> graded_files(const GradingSettings& settings) {
    std::vector<GradedFile> files;
    if (settings.student_folder.empty()) return files;
    std::error_code error;
    const auto built = fs::last_write_time(settings.worker, error);
    for (const char* name : {"sphere.cpp", "plane.cpp", "box.cpp", "shading.cpp"}) {
        const fs::path path = fs::path(settings.student_folder) / name;
        GradedFile f{name, "", false};
        try {
            f.sha256 = sha256_file(path.string());
        } catch (const std::exception&) {
            // unreadable: recorded without a digest
        }
        std::error_code ignored;
        const auto changed = fs::last_write_time(path, ignored);
        f.newer_than_worker = !error && !ignored && changed > built;
        files.push_back(f);
    }
    return files;
}

std::map<int, std::string> find_swap_workers(const std::string& worker) {
    std::map<int, std::string> found;
    fs::path path(worker);
    std::string extension = path.extension().string();  // ".exe" on Windows
    path.replace_extension();
    for (const Exercise& e : exercises()) {
        const std::string candidate = path.string() + "-swap-" + std::to_string(e.number) + extension;
        std::error_code error;
        if (!fs::is_regular_file(candidate, error)) return {};
        found[e.number] = candidate;
    }
    return found;
}

std::map<int, ExerciseResult> check_units(const GradingSettings& settings) {
    std::vector<int> requested = settings.exercises;
    if (requested.empty())
        for (const Exercise& e : exercises()) requested.push_back(e.number);
    const WorkFolder work;
    return run_unit_checks(settings, work, requested);
}

GradingReport grade(const GradingSettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    GradingReport report;
    report.output = settings.output;
    report.seed = settings.seed;
    std::vector<int> requested = settings.exercises;
    if (requested.empty())
        for (const Exercise& e : exercises()) requested.push_back(e.number);

    if (!settings.expected_manifest.empty() && sha256_file(manifest_path(settings.references)) != settings.expected_manifest)
        throw ReferenceError(tr("ref.manifest_changed", {{"path", manifest_path(settings.references)}}));
    hide_from_workers(settings.references);  // as root: no worker may read the reference images
    const References refs = load_references(settings, requested, report.warnings);  // refuse before any work
    for (const std::string& scene : refs.stale) report.errors.push_back(tr("ref.definition_changed", {{"scene", scene}}));
    report.manifest_sha256 = sha256_file(manifest_path(settings.references));
    report.files = graded_files(settings);
    report.swap_in = !settings.swap_workers.empty();
    std::error_code error;
    fs::create_directories(settings.output, error);
    if (!fs::is_directory(settings.output))
        throw std::runtime_error(tr("ui.output_unwritable", {{"path", settings.output}}));

    const WorkFolder work;
    const std::map<int, ExerciseResult> units = run_unit_checks(settings, work, requested);
    ImageChecks images = plan_image_checks(settings, requested, units);
    // A picture of a scene that changed since its reference image was made
    // cannot be judged: left out of the score, and an error of the report.
    for (auto& [scene, checks] : images)
        if (refs.stale.count(scene))
            for (auto& [number, check] : checks)
                check.outcome = Outcome::not_run, check.counted = false,
                check.message = tr("ref.definition_changed", {{"scene", scene}});
    std::vector<std::function<void()>> tasks;
    for (auto& [scene, checks] : images) {
        auto task = [&, &scene = scene, &checks = checks] { run_scene(settings, refs, units, scene, checks); };
        // The scene with the 100 boxes and the mirrors takes longest: start it first.
        if (scene == "example5") tasks.insert(tasks.begin(), task);
        else tasks.push_back(task);
    }
    run_parallel(tasks);

    for (int number : requested) {
        ExerciseResult result = units.at(number);
        for (const auto& [scene, checks] : images)
            for (const auto& [owner, check] : checks)
                if (owner == number) result.checks.push_back(check);
        report.exercises.push_back(std::move(result));
    }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

}  // namespace rt::grader
