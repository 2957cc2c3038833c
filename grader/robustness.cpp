// grader --robustness: the groups of stress cases, the children that run
// them on the student's code, and the records they send back.
#include "grader/robustness.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <new>
#include <set>
#include <stdexcept>

#include "grader/child_support.h"
#include "grader/exercises.h"
#include "grader/messages.h"
#include "grader/protocol.h"

namespace rt::grader {

int LessonGroup::fragile() const {
    return int(std::count_if(cases.begin(), cases.end(), [](const stress::CaseResult& c) { return !c.passed; }));
}

bool RobustnessReport::crashed() const {
    return std::any_of(groups.begin(), groups.end(), [](const LessonGroup& g) {
        if (g.state == LessonGroup::State::crashed || g.state == LessonGroup::State::timed_out) return true;
        return std::any_of(g.not_ready.begin(), g.not_ready.end(),
                           [](const auto& e) { return e.second == Readiness::crashed; });
    });
}

namespace {

struct GroupSpec {
    std::string_view id;
    std::vector<int> exercises;  // whose code the cases measure
    std::vector<int> asked_by;   // the exercise numbers on the command line that ask for it
};

const std::vector<GroupSpec>& group_specs() {
    static const std::vector<GroupSpec> list = {
        {"sphere", {2}, {2}},
        {"plane", {7}, {7}},
        {"box", {8}, {8}},
        {"scenes", {2, 4, 5, 7, 8, 9, 10}, {4, 5, 9, 10}},
    };
    return list;
}

// ---- the records of one case: "case NAME key=value ..." ---------------------------------

std::string figure(double x) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}

Record encode_case(const stress::CaseResult& c) {
    Record r = {"case", c.name, "passed=" + std::string(c.passed ? "1" : "0")};
    auto add = [&](const char* key, double value) { r.push_back(std::string(key) + "=" + figure(value)); };
    add("trials", double(c.trials)), add("skipped", double(c.skipped)), add("hits", double(c.hits));
    add("misclassified", double(c.misclassified)), add("misclassified_outside", double(c.misclassified_outside));
    add("ulp_max", c.ulp_max), add("ulp_median", c.ulp_median), add("ulp_p99", c.ulp_p99);
    add("ulp_max_clear", c.ulp_max_clear);
    add("wrong_normals", double(c.wrong_normals)), add("wrong_normals_outside", double(c.wrong_normals_outside));
    add("nan_results", double(c.nan_results));
    add("lit", double(c.lit)), add("false_shadows", double(c.false_shadows));
    add("shadowed", double(c.shadowed)), add("false_lights", double(c.false_lights));
    add("spawned", double(c.spawned)), add("reintersections", double(c.reintersections));
    add("bad_frames", double(c.bad_frames)), add("slowdown", c.slowdown);
    return r;
}

stress::CaseResult decode_case(const Record& r) {
    stress::CaseResult c;
    c.name = r.size() > 1 ? r[1] : "";
    std::map<std::string, double> values;
    for (std::size_t k = 2; k < r.size(); ++k) {
        const std::size_t eq = r[k].find('=');
        if (eq != std::string::npos) values[r[k].substr(0, eq)] = std::strtod(r[k].c_str() + eq + 1, nullptr);
    }
    auto count = [&](const char* key) { return values.count(key) ? (long long)values[key] : -1LL; };
    auto real = [&](const char* key) { return values.count(key) ? values[key] : -1.0; };
    c.passed = count("passed") == 1;
    c.trials = count("trials"), c.skipped = count("skipped"), c.hits = count("hits");
    c.misclassified = count("misclassified"), c.misclassified_outside = count("misclassified_outside");
    c.ulp_max = real("ulp_max"), c.ulp_median = real("ulp_median"), c.ulp_p99 = real("ulp_p99");
    c.ulp_max_clear = real("ulp_max_clear");
    c.wrong_normals = count("wrong_normals"), c.wrong_normals_outside = count("wrong_normals_outside");
    c.nan_results = std::max(0LL, count("nan_results"));
    c.lit = count("lit"), c.false_shadows = count("false_shadows");
    c.shadowed = count("shadowed"), c.false_lights = count("false_lights");
    c.spawned = count("spawned"), c.reintersections = count("reintersections");
    c.bad_frames = count("bad_frames"), c.slowdown = real("slowdown");
    return c;
}

// ---- the child ----------------------------------------------------------------------------

stress::Kernels group_kernels(const std::string& group) {
    const stress::Kernels linked = stress::linked_kernels("your code");
    stress::Kernels k;
    k.name = linked.name;
    if (group == "sphere") k.sphere = linked.sphere;
    if (group == "plane") k.plane = linked.plane;
    if (group == "box") k.box = linked.box, k.box_normal = linked.box_normal;
    return k;
}

// ---- the parent ---------------------------------------------------------------------------

// Whether a case judges the group's code, and its verdict as the lesson
// gives it. The library's verdict stands, with two exceptions: the time
// NaN inputs take is not judged (the children run side by side with other
// work, too briefly to time), and in the box group only the face
// Box::get_normal names counts (a wrong hit or miss there is the given
// Box::intersect's).
bool adopt(const std::string& group, stress::CaseResult& c) {
    if (core_only_case(c.name)) return false;      // the core's camera, not the student's code
    if (c.trials <= 0) return false;               // a case of another shape
    if (c.name == "nan and inf") {
        if (group == "box") return false;          // only the given Box::intersect sees the NaN
        c.passed = c.misclassified == 0 && c.nan_results == 0;
    }
    if (group == "box") c.passed = !(c.wrong_normals_outside > 0) && c.nan_results == 0;
    return true;
}

Readiness readiness(const ExerciseResult& e) {
    if (e.unit_checks_crashed()) return Readiness::crashed;
    if (e.not_implemented) return Readiness::not_implemented;
    return e.unit_checks_passed() ? Readiness::ready : Readiness::failing;
}

void measure(const GradingSettings& settings, const WorkFolder& work, LessonGroup& group, std::string& oracle) {
    const std::string records = work.file("robustness-" + group.id + ".txt");
    const std::string log = work.file("robustness-" + group.id + ".log");
    const ChildOutcome outcome =
        run_child(settings.program,
                  {"--internal-child", "robustness", group.id, "--result", records, "--seed", std::to_string(settings.seed),
                   "--lang", std::string(language_code(current_language()))},
                  settings.limits, log);
    if (outcome.kind == ChildOutcome::Kind::failed_to_start) throw std::runtime_error(outcome.error);
    bool finished = false, available = true;
    std::string exception;
    for (const Record& r : read_records(records)) {
        if (r.empty()) continue;
        if (r[0] == "done") finished = true;
        else if (r[0] == "oracle" && r.size() >= 3) oracle = r[1], available = r[2] == "1";
        else if (r[0] == "exception" && r.size() >= 2) exception = r[1];
        else if (r[0] == "case") {
            stress::CaseResult c = decode_case(r);
            if (adopt(group.id, c)) group.cases.push_back(c);
        }
    }
    const std::string during = tr("robust.during");
    if (outcome.kind == ChildOutcome::Kind::timed_out) {
        group.state = LessonGroup::State::timed_out;
        group.message = during + ": " + tr("ui.timed_out", {{"seconds", seconds_text(settings.limits.timeout_seconds)}});
        group.message = with_hint(group.message, "common.hint.timeout") + printed_output(log);
    } else if (outcome.kind == ChildOutcome::Kind::crashed) {
        group.state = LessonGroup::State::crashed;
        group.message = with_hint(during + ": " + crash_text(outcome), "common.hint.crash") + printed_output(log);
    } else if (!exception.empty() || !finished || outcome.exit_code != 0) {
        group.state = LessonGroup::State::crashed;
        const std::string what = !exception.empty() ? exception_text(exception, settings.limits)
                                                    : tr("ui.exited", {{"code", std::to_string(outcome.exit_code)}});
        group.message = with_hint(during + ": " + what, "common.hint.exception") + printed_output(log);
    } else if (!available) {
        group.state = LessonGroup::State::no_oracle;
    }
    if (group.state != LessonGroup::State::measured) group.cases.clear();
}

std::vector<LessonGroup> plan_groups(const std::vector<int>& requested) {
    std::vector<LessonGroup> groups;
    for (const GroupSpec& spec : group_specs()) {
        const bool asked = requested.empty() || std::any_of(spec.asked_by.begin(), spec.asked_by.end(), [&](int n) {
                               return std::find(requested.begin(), requested.end(), n) != requested.end();
                           });
        if (!asked) continue;
        LessonGroup g;
        g.id = spec.id;
        g.exercises = spec.exercises;
        groups.push_back(g);
    }
    return groups;
}

}  // namespace

int run_robustness_child(const std::string& group, const std::string& result_path, std::uint64_t seed) {
    RecordWriter writer(result_path);
    writer.write({"oracle", stress::oracle_type(), stress::oracle_available() ? "1" : "0"});
    stress::Options options;
    options.trials = robustness_trials;
    options.seed = seed;
    stress::Report report;
    const bool finished = run_or_report_exception(writer, [&] {
        if (group == "scenes") report = stress::run_scene_cases("your code", options);
        else report = stress::run_kernel_cases(group_kernels(group), options);
    });
    if (!finished) return 1;
    for (const stress::CaseResult& c : report.cases) writer.write(encode_case(c));
    writer.write({"done"});
    return 0;
}

RobustnessReport run_robustness(const GradingSettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    RobustnessReport report;
    report.seed = settings.seed;
    report.oracle = stress::oracle_type();
    report.groups = plan_groups(settings.exercises);

    std::set<int> needed;
    for (const LessonGroup& g : report.groups) needed.insert(g.exercises.begin(), g.exercises.end());
    GradingSettings units_settings = settings;
    units_settings.exercises.assign(needed.begin(), needed.end());
    const std::map<int, ExerciseResult> units = check_units(units_settings);

    const WorkFolder work;
    for (LessonGroup& g : report.groups) {
        for (int number : g.exercises) {
            const Readiness r = readiness(units.at(number));
            if (r != Readiness::ready) g.not_ready.push_back({number, r});
        }
        if (!g.not_ready.empty()) g.state = LessonGroup::State::not_ready;
        else measure(settings, work, g, report.oracle);
    }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

}  // namespace rt::grader
