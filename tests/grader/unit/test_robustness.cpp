// grader --robustness, its parts: every stress case has its lesson in both
// languages, the lesson's tests in results.json and JUnit are worth nothing,
// and a crash is the only thing that counts.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <regex>

#include "grader/exercises.h"
#include "grader/messages/messages.h"
#include "grader/children/protocol.h"
#include "grader/report/report.h"
#include "grader/robustness/robustness.h"
#include "grader/robustness/stress/compared_kernels.h"

using namespace rt::grader;

namespace {

rt::stress::CaseResult far_sphere(bool passed) {
    rt::stress::CaseResult c;
    c.name = "sphere far 1e7";
    c.trials = 10000, c.hits = 5000;
    c.misclassified = passed ? 0 : 12, c.misclassified_outside = c.misclassified;
    c.ulp_median = passed ? 0.6 : 1.6e6, c.ulp_max = c.ulp_max_clear = passed ? 5 : 1.5e8;
    c.passed = passed;
    return c;
}

RobustnessReport sample_lesson() {
    RobustnessReport lesson;
    lesson.oracle = "__float128";
    LessonGroup sphere;
    sphere.id = "sphere", sphere.exercises = {2};
    sphere.cases = {far_sphere(true), far_sphere(false)};
    LessonGroup box;
    box.id = "box", box.exercises = {8};
    box.state = LessonGroup::State::not_ready;
    box.not_ready = {{8, Readiness::not_implemented}};
    lesson.groups = {sphere, box};
    lesson.seconds = 0.5;
    return lesson;
}

std::string printed(const RobustnessReport& lesson) {
    std::FILE* file = std::tmpfile();
    REQUIRE(file != nullptr);
    print_lesson(file, lesson, false);
    std::rewind(file);
    std::string text;
    for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) text += char(c);
    std::fclose(file);
    return text;
}

GradingReport one_passed_check() {
    GradingReport report;
    ExerciseResult e;
    e.exercise = find_exercise(2);
    CheckResult check;
    check.id = "ex02.head_on", check.title = "head on", check.outcome = Outcome::passed;
    e.checks = {check};
    report.exercises.push_back(e);
    return report;
}

}  // namespace

TEST_SUITE("robustness") {
    TEST_CASE("every stress case of the library has a lesson, or measures only the core") {
        rt::stress::Options few;
        few.trials = 40;
        std::vector<rt::stress::CaseResult> cases = rt::stress::run_kernel_cases(rt::stress::robust_kernels(), few).cases;
        const auto scenes = rt::stress::run_scene_cases("reference", few).cases;
        cases.insert(cases.end(), scenes.begin(), scenes.end());
        if (!rt::stress::oracle_available()) return;  // no case runs without the oracle
        REQUIRE(cases.size() >= 15);
        for (const auto& c : cases) {
            CAPTURE(c.name);
            CHECK((has_lesson(c.name) || core_only_case(c.name)));
            if (!has_lesson(c.name)) continue;
            rt::stress::CaseResult fragile = c;  // with its explanation
            fragile.passed = false;
            for (Language language : {Language::en, Language::de}) {
                set_language(language);
                const std::string title = case_title(c), lesson = case_lesson(fragile);
                CHECK(title != c.name);  // translated, not the library's own name
                CHECK(lesson.find("missing message") == std::string::npos);
                CHECK(lesson.find(language == Language::en ? "\nWhy: " : "\nWarum: ") != std::string::npos);
                CHECK(title.find("{") == std::string::npos);
                CHECK(lesson.find("{") == std::string::npos);
            }
            set_language(Language::en);
        }
    }

    TEST_CASE("a fragile case says why and the robust way, a robust one only its figures") {
        set_language(Language::en);
        const std::string fragile = case_lesson(far_sphere(false));
        CHECK(fragile.find("fragile: hit or miss wrong for 12 of 10 000 rays (0.12") == 0);
        CHECK(fragile.find("largest 1.5e8") != std::string::npos);
        CHECK(fragile.find("Why: far from a small sphere") != std::string::npos);
        CHECK(fragile.find("The robust way:") != std::string::npos);
        const std::string robust = case_lesson(far_sphere(true));
        CHECK(robust.find("ok: hit or miss right for all 10 000 rays") == 0);
        CHECK(robust.find("Why") == std::string::npos);
        set_language(Language::de);
        CHECK(case_lesson(far_sphere(false)).find("anfällig: Treffer oder nicht: falsch für 12 von 10 000") == 0);
        CHECK(case_title(far_sphere(false)) == "eine kleine Kugel weit weg, Abstand/Radius 10^6 bis 10^7");
        set_language(Language::en);
    }

    TEST_CASE("only a crash or a hang counts") {
        RobustnessReport lesson = sample_lesson();
        CHECK(!lesson.crashed());  // fragile cases and a missing exercise are no trouble
        lesson.groups[1].not_ready = {{8, Readiness::crashed}};
        CHECK(lesson.crashed());
        lesson = sample_lesson();
        lesson.groups[0].state = LessonGroup::State::timed_out;
        CHECK(lesson.crashed());
        CHECK(sample_lesson().groups[0].fragile() == 1);
    }

    TEST_CASE("the printed lesson: figures, why once per kind of failure, and the summary") {
        set_language(Language::en);
        RobustnessReport lesson = sample_lesson();
        lesson.groups[0].cases.push_back(far_sphere(false));
        const std::string text = printed(lesson);
        CHECK(text.find("does not change your grade") != std::string::npos);
        CHECK(text.find("  ok       a small sphere far away, distance/radius 10^6 to 10^7\n") != std::string::npos);
        CHECK(text.find("  fragile  a small sphere far away") != std::string::npos);
        const auto why = text.find("Why: far from a small sphere");
        REQUIRE(why != std::string::npos);
        CHECK(text.find("Why: far from a small sphere", why + 1) == std::string::npos);  // two fragile cases, one explanation
        CHECK(text.find("Exercise 8 (Box::get_normal) is not implemented yet") != std::string::npos);
        CHECK(text.find("In short: 2 of 3 cases") != std::string::npos);
    }

    TEST_CASE("without a type wider than double the lesson says so once") {
        set_language(Language::de);
        RobustnessReport lesson = sample_lesson();
        for (LessonGroup& g : lesson.groups) g.state = LessonGroup::State::no_oracle, g.cases.clear();
        const std::string text = printed(lesson);
        const auto said = text.find("Die Härtefälle brauchen");
        CHECK(said != std::string::npos);
        CHECK(text.find("Die Härtefälle brauchen", said + 1) == std::string::npos);
        CHECK(text.find("Noch wurde nichts gemessen") == std::string::npos);
        CHECK(text.find("Aufgabe 2:") == std::string::npos);
        set_language(Language::en);
    }

    TEST_CASE("results.json: the lesson tests are worth 0 of 0 points and the score stays") {
        set_language(Language::en);
        const std::string path = (std::filesystem::temp_directory_path() / "grader-robustness-test.json").string();
        const GradingReport report = one_passed_check();
        const RobustnessReport lesson = sample_lesson();
        write_gradescope_json(path, &report, {}, &lesson);
        const std::string json = read_whole_file(path);
        const nlohmann::json parsed = nlohmann::json::parse(json);
        CHECK(parsed["score"] == 10.0);
        int count = 0;
        for (const auto& t : parsed["tests"])
            if (t["tags"][0] == "robustness" && t["score"] == 0 && t["max_score"] == 0 && t["status"] == "passed") ++count;
        CHECK(count == 3);  // two cases, and the group that was not measured
        CHECK(json.find("Robustness, exercise 2: a small sphere far away, distance/radius 10^6 to 10^7") != std::string::npos);
        CHECK(json.find("\"robust\": false") != std::string::npos);
        CHECK(json.find("\"robust\": true") != std::string::npos);
        CHECK(json.find("\"robustness_case\"") != std::string::npos);
        CHECK(json.find("Exercise 8 (Box::get_normal) is not implemented yet") != std::string::npos);
        std::filesystem::remove(path);
    }

    TEST_CASE("JUnit: a suite of its own that fails only for a crash") {
        const std::string path = (std::filesystem::temp_directory_path() / "grader-robustness-test.xml").string();
        const GradingReport report = one_passed_check();
        RobustnessReport lesson = sample_lesson();
        write_junit_xml(path, &report, {}, &lesson);
        std::string xml = read_whole_file(path);
        CHECK(xml.find("<testsuite name=\"robustness\" tests=\"3\" failures=\"0\" errors=\"0\">") != std::string::npos);
        CHECK(xml.find("<system-out>fragile: hit or miss wrong") != std::string::npos);
        lesson.groups[1].state = LessonGroup::State::crashed;
        lesson.groups[1].message = "in the stress cases: the program crashed: SIGSEGV";
        write_junit_xml(path, &report, {}, &lesson);
        xml = read_whole_file(path);
        CHECK(xml.find("<testsuite name=\"robustness\" tests=\"3\" failures=\"0\" errors=\"1\">") != std::string::npos);
        CHECK(xml.find("<error type=\"crashed\" message=\"in the stress cases: the program crashed: SIGSEGV\"") != std::string::npos);
        std::filesystem::remove(path);
    }
}
