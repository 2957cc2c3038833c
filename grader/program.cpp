#include "grader/program.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <random>
#include <string>

#include "grader/checks/check_support.h"
#include "grader/children/child.h"
#include "grader/children/child_support.h"
#include "grader/exercises.h"
#include "grader/grading.h"
#include "grader/messages/messages.h"
#include "grader/options.h"
#include "grader/children/process.h"
#include "grader/images/references.h"
#include "grader/report/index_page.h"
#include "grader/report/report.h"
#include "grader/scoring.h"
#include "grader/robustness/robustness.h"
#include "grader/worker/worker_process.h"
#include "tools/cli/open_file.h"
#include "tools/cli/terminal.h"

#ifndef RT_VERSION
#define RT_VERSION "?"
#endif
#ifndef RT_GRADER_REFERENCES
#define RT_GRADER_REFERENCES "grader/references"
#endif
#ifndef RT_MANIFEST_SHA256
#define RT_MANIFEST_SHA256 ""
#endif
#ifndef RT_STUDENT_FOLDER
#define RT_STUDENT_FOLDER ""
#endif
#ifndef RT_REFERENCE_FOLDER
#define RT_REFERENCE_FOLDER ""
#endif

namespace rt::grader {

namespace {

int run_child_mode(const Options& o) {
    set_check_seed(o.seed.value_or(1));
    if (o.child_kind == "unit" && !o.worker.empty())
        return run_unit_child(o.child_target, o.only, o.result, o.worker,
                              worker_limits({o.timeout_seconds, o.memory_mb}));
    return 2;
}

// A seed nobody can know before the run (so that no table of answers
// harvested from an earlier run can pass), small enough to type again.
std::uint64_t fresh_seed() {
    std::random_device device;
    const std::uint64_t mixed = (std::uint64_t(device()) << 32) ^ std::uint64_t(device()) ^
                                std::uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
    return 1 + mixed % 999999999;
}

// The worker next to this program: grader-worker (the student's code), or
// for grader-reference grader-worker-reference (the teacher's).
std::string default_worker(const std::string& program, bool teacher) {
    std::filesystem::path path(program);
    std::string name = teacher ? "grader-worker-reference" : "grader-worker";
#if defined(_WIN32)
    name += ".exe";
#endif
    return (path.parent_path() / name).string();
}

void list_exercises() {
    std::printf("%s\n", tr("ui.list_heading").c_str());
    for (const Exercise& e : exercises()) {
        std::string scenes;
        for (std::string_view s : e.scenes) scenes += (scenes.empty() ? "" : ", ") + std::string(s);
        std::string where = tr("ui.list_sheet", {{"sheet", std::to_string(e.sheet)}}) + " · " +
                            tr("ui.list_images", {{"scenes", scenes}});
        if (!e.counts_by_default) where += " · " + tr("ui.list_optional");
        std::printf("  %2d  %-21s %-13s %s\n      %s\n", e.number, std::string(e.function).c_str(),
                    std::string(e.file).c_str(), tr(std::string(e.id) + ".title").c_str(), where.c_str());
    }
    std::string theory;
    for (int n : theory_exercises()) theory += (theory.empty() ? "" : ", ") + std::to_string(n);
    std::printf("%s\n", tr("ui.list_theory", {{"list", theory}}).c_str());
}

// Returns false (and says why) if a report file cannot be written: the
// grading run then ends with status 2, as a teacher's script must notice.
bool write_report_files(const Options& o, const GradingReport* report, const GradingError& error,
                        const RobustnessReport* lesson = nullptr) {
    // No process of the student's may outlive the grading and touch the files.
    kill_stray_workers();
    try {
        if (!o.json.empty()) write_gradescope_json(o.json, report, error, lesson);
        if (!o.junit.empty()) write_junit_xml(o.junit, report, error, lesson);
        return true;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", tr("ui.error", {{"text", e.what()}}).c_str());
        return false;
    }
}

GradingError grading_error(const std::exception& e) {
    const bool references = dynamic_cast<const ReferenceError*>(&e) != nullptr;
    return {references ? "reference images" : "grading", e.what()};
}

GradingSettings settings_from(const Options& o, const char* argv0, bool teacher) {
    GradingSettings settings;
    settings.exercises = o.exercises;
    settings.program = own_executable(argv0);
    settings.worker = o.worker.empty() ? default_worker(settings.program, teacher) : o.worker;
    settings.swap_workers = find_swap_workers(settings.worker);
    const std::string reference = default_worker(settings.program, true);
    std::error_code missing;
    if (std::filesystem::is_regular_file(reference, missing)) settings.reference_worker = reference;
    settings.references = o.references.empty() ? RT_GRADER_REFERENCES : o.references;
    if (o.references.empty() && !o.regenerate) settings.expected_manifest = RT_MANIFEST_SHA256;
    if (o.worker.empty()) settings.student_folder = teacher ? RT_REFERENCE_FOLDER : RT_STUDENT_FOLDER;
    settings.output = o.output;
    settings.limits = {o.timeout_seconds, o.memory_mb};
    // --seed, else the teacher's points file, else a fresh one.
    settings.seed = o.seed ? *o.seed : points_policy().seed ? *points_policy().seed : fresh_seed();
    return settings;
}

// The grading run. With --robustness alone only the lesson runs (its exit
// status says only whether the code crashed or hung); with a report file
// too, the grading runs as well, because the file must carry the grade, and
// the lesson is added to it as tests worth 0 points.
int grade_and_report(const Options& o, const char* argv0, bool teacher) {
    const GradingSettings settings = settings_from(o, argv0, teacher);
    const bool grading = !o.robustness || !o.json.empty() || !o.junit.empty();
    GradingReport report;
    int status = 0;
    if (grading) {
        try {
            report = grade(settings);
        } catch (const std::exception& e) {  // ReferenceError and every other reason the work cannot be done
            std::fprintf(stderr, "%s\n", tr("ui.error", {{"text", e.what()}}).c_str());
            write_report_files(o, nullptr, grading_error(e));
            return 2;
        }
        print_report(stdout, report, {cli::use_colour(stdout), o.verbose});
        try {
            const std::string page = write_index_page(settings.output, report);
            std::printf("%s\n", tr("ui.page.written", {{"path", page}}).c_str());
            if (o.open) cli::open_with_viewer(page);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s\n", tr("ui.error", {{"text", e.what()}}).c_str());
        }
        // What the exit status says (GitHub Classroom scores each exercise by
        // it): every check that counts passes; one that waits for another
        // exercise, left out of the score, does not fail this one. An
        // exercise that does not count (sheet 10 by default) is shown but
        // decides the status only where it was asked for by number.
        status = 0;
        for (const ExerciseResult& e : report.exercises) {
            const bool asked = std::find(o.exercises.begin(), o.exercises.end(), e.exercise->number) != o.exercises.end();
            if (!e.judged_passed() && (asked || points_policy().of(e.exercise->number).counts)) status = 1;
        }
        if (!report.errors.empty()) status = 2;  // stale references: the grade cannot be trusted
    }
    if (!o.robustness) return write_report_files(o, &report, {}) ? status : 2;
    RobustnessReport lesson;
    try {
        lesson = run_robustness(settings);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", tr("ui.error", {{"text", e.what()}}).c_str());
        write_report_files(o, grading ? &report : nullptr, grading ? GradingError{} : grading_error(e));
        return 2;
    }
    if (grading) std::printf("\n");
    print_lesson(stdout, lesson, cli::use_colour(stdout));
    if (!write_report_files(o, grading ? &report : nullptr, {}, &lesson)) return 2;
    return lesson.crashed() ? 1 : status;
}

}  // namespace

int run_program(int argc, char** argv, bool teacher) {
    // Neither the judge nor its unit-check children may be reached by a
    // worker of the same user through /proc (their pipes, memory, environment).
    keep_out_of_reach();
    set_language(language_option(argc, argv).value_or(language_from_environment()));
    Options o;
    try {
        o = parse_options(argc, argv, teacher);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "%s\n%s\n", tr("ui.error", {{"text", e.what()}}).c_str(), tr("ui.see_help").c_str());
        return 2;
    }
    if (!o.child_kind.empty()) return run_child_mode(o);
    if (o.help) {
        std::printf("%s", tr(teacher ? "ui.usage_teacher" : "ui.usage").c_str());
        return 0;
    }
    if (o.version) {
        std::printf("%s %s (the raytracing course in C++)\n", teacher ? "grader-reference" : "grader", RT_VERSION);
        return 0;
    }
    if (o.list) {
        list_exercises();
        return 0;
    }
    if (!o.points.empty()) {
        try {
            set_points_policy(read_points(o.points));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s\n", tr("ui.error", {{"text", e.what()}}).c_str());
            return 2;
        }
    }
    if (o.regenerate) return regenerate_references(settings_from(o, argv[0], teacher));
    return grade_and_report(o, argv[0], teacher);
}

}  // namespace rt::grader
