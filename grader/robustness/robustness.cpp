// grader --robustness: the groups of stress cases, the children that run
// them on the student's code, and the records they send back.
#include "grader/robustness/robustness.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <new>
#include <set>
#include <stdexcept>

#include "grader/children/child_support.h"
#include "grader/exercises.h"
#include "grader/messages/messages.h"
#include "grader/children/protocol.h"
#include "grader/robustness/robustness_records.h"
#include "grader/report/utf8.h"
#include "grader/worker/wire.h"
#include "grader/worker/worker_process.h"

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

// ---- the child ----------------------------------------------------------------------------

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

void measure(const GradingSettings& settings, LessonGroup& group) {
    WorkerProcess worker(settings.worker, {"robustness", group.id, std::to_string(settings.seed)},
                         worker_limits(settings.limits), false, wire::max_frame + 4);
    if (!worker.started()) throw std::runtime_error("cannot start the worker that runs the student's code: " + worker.error());
    const WorkerEnd end = worker.finish();
    const std::string printed = printed_output(worker.output());
    const std::string during = tr("robust.during");
    auto trouble = [&](const WorkerTrouble& t) {
        const TroubleText text = trouble_text(t, "", settings.limits);
        group.state = text.timed_out ? LessonGroup::State::timed_out : LessonGroup::State::crashed;
        group.message = during + ": " + text.message + printed;
        group.cases.clear();
    };
    if (end.kind != WorkerEnd::Kind::exited || end.exit_code != 0) return trouble(trouble_from_end(end));
    const std::optional<std::string_view> payload = worker.single_answer();
    if (!payload) return trouble({WorkerTrouble::Kind::malformed, "", "not one whole answer"});
    bool finished = false;
    const bool available = stress::oracle_available();  // the same build: the judge knows it itself
    std::string exception;
    std::string_view text = *payload;
    while (!text.empty()) {
        const std::size_t end_of_line = text.find('\n');
        if (end_of_line == std::string_view::npos) break;  // a record without its line break is incomplete
        const Record r = decode_record(text.substr(0, end_of_line));
        text.remove_prefix(end_of_line + 1);
        if (r.empty()) continue;
        if (r[0] == "done") finished = true;
        else if (r[0] == "exception" && r.size() >= 2) exception = valid_utf8(cut_utf8(r[1], wire::max_message));
        else if (r[0] == "case") {
            stress::CaseResult c = decode_case(r);
            if (!has_lesson(c.name)) continue;  // only the cases the lesson knows: names come from the worker
            if (adopt(group.id, c)) group.cases.push_back(c);
        }
    }
    if (!exception.empty() || !finished) {
        group.state = LessonGroup::State::crashed;
        const std::string what = !exception.empty() ? exception_text(exception, settings.limits)
                                                    : tr("ui.malformed", {{"what", "no end of the records"}});
        group.message = with_hint(during + ": " + what, "common.hint.exception") + printed;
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

    for (LessonGroup& g : report.groups) {
        for (int number : g.exercises) {
            const Readiness r = readiness(units.at(number));
            if (r != Readiness::ready) g.not_ready.push_back({number, r});
        }
        if (!g.not_ready.empty()) g.state = LessonGroup::State::not_ready;
        else measure(settings, g);
    }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

}  // namespace rt::grader
