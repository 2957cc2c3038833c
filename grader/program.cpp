#include "grader/program.h"

#include <cstdio>
#include <exception>
#include <string>

#include "grader/check_support.h"
#include "grader/child.h"
#include "grader/exercises.h"
#include "grader/grading.h"
#include "grader/messages.h"
#include "grader/options.h"
#include "grader/process.h"
#include "grader/references.h"
#include "grader/report.h"
#include "grader/robustness.h"
#include "tools/terminal.h"

#ifndef RT_GRADER_REFERENCES
#define RT_GRADER_REFERENCES "grader/references"
#endif

namespace rt::grader {

namespace {

int run_child_mode(const Options& o) {
    set_check_seed(o.seed);
    if (o.child_kind == "unit") return run_unit_child(o.child_target, o.only, o.result);
    if (o.child_kind == "render") return run_render_child(o.child_target, o.result, o.pixels);
    if (o.child_kind == "robustness") return run_robustness_child(o.child_target, o.result, o.seed);
    return 2;
}

void list_exercises() {
    std::printf("%s\n", tr("ui.list_heading").c_str());
    for (const Exercise& e : exercises()) {
        std::string scenes;
        for (std::string_view s : e.scenes) scenes += (scenes.empty() ? "" : ", ") + std::string(s);
        std::printf("  %2d  %-20s %-12s %s\n      %s\n", e.number, std::string(e.function).c_str(),
                    std::string(e.file).c_str(), tr(std::string(e.id) + ".title").c_str(),
                    tr("ui.list_images", {{"scenes", scenes}}).c_str());
    }
    std::string theory;
    for (int n : theory_exercises()) theory += (theory.empty() ? "" : ", ") + std::to_string(n);
    std::printf("%s\n", tr("ui.list_theory", {{"list", theory}}).c_str());
}

void write_report_files(const Options& o, const GradingReport* report, const std::string& error,
                        const RobustnessReport* lesson = nullptr) {
    try {
        if (!o.json.empty()) write_gradescope_json(o.json, report, error, lesson);
        if (!o.junit.empty()) write_junit_xml(o.junit, report, error, lesson);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", tr("ui.error", {{"text", e.what()}}).c_str());
    }
}

GradingSettings settings_from(const Options& o, const char* argv0) {
    GradingSettings settings;
    settings.exercises = o.exercises;
    settings.program = own_executable(argv0);
    settings.references = o.references.empty() ? RT_GRADER_REFERENCES : o.references;
    settings.output = o.output;
    settings.limits = {o.timeout_seconds, o.memory_mb};
    settings.seed = o.seed;
    return settings;
}

// The grading run. With --robustness alone only the lesson runs (its exit
// status says only whether the code crashed or hung); with a report file
// too, the grading runs as well, because the file must carry the grade, and
// the lesson is added to it as tests worth 0 points.
int grade_and_report(const Options& o, const char* argv0) {
    const GradingSettings settings = settings_from(o, argv0);
    const bool grading = !o.robustness || !o.json.empty() || !o.junit.empty();
    GradingReport report;
    int status = 0;
    if (grading) {
        try {
            report = grade(settings);
        } catch (const std::exception& e) {  // ReferenceError and every other reason the work cannot be done
            std::fprintf(stderr, "%s\n", tr("ui.error", {{"text", e.what()}}).c_str());
            write_report_files(o, nullptr, e.what());
            return 2;
        }
        print_report(stdout, report, {cli::use_colour(stdout), o.verbose});
        status = report.all_passed() ? 0 : 1;
    }
    if (!o.robustness) {
        write_report_files(o, &report, "");
        return status;
    }
    RobustnessReport lesson;
    try {
        lesson = run_robustness(settings);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", tr("ui.error", {{"text", e.what()}}).c_str());
        write_report_files(o, grading ? &report : nullptr, grading ? "" : e.what());
        return 2;
    }
    if (grading) std::printf("\n");
    print_lesson(stdout, lesson, cli::use_colour(stdout));
    write_report_files(o, grading ? &report : nullptr, "", &lesson);
    return lesson.crashed() ? 1 : status;
}

}  // namespace

int run_program(int argc, char** argv, bool teacher) {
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
    if (o.list) {
        list_exercises();
        return 0;
    }
    if (o.regenerate) return regenerate_references(o.references.empty() ? RT_GRADER_REFERENCES : o.references);
    return grade_and_report(o, argv[0]);
}

}  // namespace rt::grader
