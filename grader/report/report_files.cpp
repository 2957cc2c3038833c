// results.json for Gradescope and JUnit XML for CI: the same results as the
// table, for programs. Whatever the student's code printed or threw, the
// files are valid: every text goes through valid_utf8 and is capped, the
// JSON is written by nlohmann::json, the XML is escaped here.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grader/messages/messages.h"
#include "grader/report/report.h"
#include "grader/robustness/robustness.h"
#include "grader/scoring.h"
#include "grader/report/utf8.h"

#ifndef RT_VERSION
#define RT_VERSION "?"
#endif

namespace rt::grader {

namespace {

using nlohmann::json;

// The longest text of one test in a report file: enough for every message
// of the grader, not for a student's megabyte of output.
constexpr std::size_t max_test_text = 8000;

std::string safe(const std::string& text, std::size_t max = max_test_text) {
    const std::string valid = valid_utf8(text);
    if (valid.size() <= max) return valid;
    return cut_utf8(valid, max) + "\n[...]";
}

std::string xml_text(const std::string& text) {
    std::string out;
    for (char c : safe(text)) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else if (c == '\'') out += "&apos;";
        else out += c;  // valid_utf8 left no control character but tab and line break
    }
    return out;
}

std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", std::fabs(x) < 5e-7 ? 0.0 : x);
    return text;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// Written next to the target and renamed: a reader never sees half a file.
void write_atomically(const std::string& path, const std::string& content) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << content;
        out.close();
        if (!out) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw std::runtime_error("cannot write '" + path + "'");
        }
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) throw std::runtime_error("cannot write '" + path + "': " + error.message());
}

std::string test_name(const ExerciseResult& e, const CheckResult& c) {
    return tr("ui.test_name", {{"number", std::to_string(e.exercise->number)}, {"title", c.title}});
}

// A package's extra checks (their ids say so: exNN.extra.*) are hidden unless
// the points file says otherwise.
std::string visibility_of(const CheckResult& c) {
    if (c.id.find(".extra.") != std::string::npos) return points_policy().extra_visibility;
    return c.image ? points_policy().pictures_visibility : points_policy().checks_visibility;
}

std::string check_output(const CheckResult& c) {
    std::string text = c.message;
    // A passing check's printed lines are shown too (a failing one has them in its message).
    if (c.outcome == Outcome::passed && !c.printed.empty()) text += c.printed;
    return text;
}

json provenance(const GradingReport* report) {
    json p = {{"grader_version", RT_VERSION}};
    if (report == nullptr) return p;
    p["seed"] = report->seed;
    p["manifest_sha256"] = report->manifest_sha256;
    p["swap_in"] = report->swap_in;
    json files = json::object();
    for (const GradedFile& f : report->files)
        files[f.name] = {{"sha256", f.sha256}, {"changed_after_build", f.newer_than_worker}};
    p["student_files"] = files;
    p["errors"] = json::array();
    for (const std::string& e : report->errors) p["errors"].push_back(safe(e));
    return p;
}

// One informational test of the lesson: 0 of 0 points, so that it never
// changes the score; "failed" only where the student code crashed or hung.
struct LessonTest {
    std::string name, output, group, case_name;
    bool trouble = false;  // a crash or a time-out
    int robust = -1;       // 1 robust, 0 fragile, -1 not measured
};

std::vector<LessonTest> lesson_tests(const RobustnessReport& lesson) {
    std::vector<LessonTest> tests;
    for (const LessonGroup& g : lesson.groups) {
        const std::string group = group_name(g);
        if (g.state != LessonGroup::State::measured) {
            const bool trouble = g.state == LessonGroup::State::crashed || g.state == LessonGroup::State::timed_out ||
                                 std::any_of(g.not_ready.begin(), g.not_ready.end(),
                                             [](const auto& e) { return e.second == Readiness::crashed; });
            tests.push_back({tr("robust.test_name", {{"group", group}, {"title", tr("robust.not_measured")}}),
                             group_status(g), g.id, "", trouble, -1});
            continue;
        }
        for (const stress::CaseResult& c : g.cases)
            tests.push_back({tr("robust.test_name", {{"group", group}, {"title", case_title(c)}}), case_lesson(c), g.id,
                             c.name, false, c.passed ? 1 : 0});
    }
    return tests;
}

std::string junit_lesson_suite(const RobustnessReport& lesson, int& total, int& errors) {
    std::ostringstream cases;
    int suite_errors = 0, n = 0;
    for (const LessonTest& t : lesson_tests(lesson)) {
        ++n;
        cases << "    <testcase classname=\"robustness." << xml_text(t.group) << "\" name=\"" << xml_text(t.name) << "\">";
        if (t.trouble) {
            ++suite_errors;
            cases << "\n      <error type=\"crashed\" message=\"" << xml_text(first_line(t.output)) << "\">"
                  << xml_text(t.output) << "</error>\n    ";
        } else {
            cases << "\n      <system-out>" << xml_text(t.output) << "</system-out>\n    ";
        }
        cases << "</testcase>\n";
    }
    total += n, errors += suite_errors;
    std::ostringstream suite;
    suite << "  <testsuite name=\"robustness\" tests=\"" << n << "\" failures=\"0\" errors=\"" << suite_errors << "\">\n"
          << cases.str() << "  </testsuite>\n";
    return suite.str();
}

}  // namespace

void write_gradescope_json(const std::string& path, const GradingReport* report, const GradingError& error,
                           const RobustnessReport* lesson) {
    int earned = 0;
    json tests = json::array();
    if (report != nullptr)
        for (const ExerciseResult& e : report->exercises) {
            const std::vector<CheckScore> scores = score_checks(e);
            for (std::size_t k = 0; k < e.checks.size(); ++k) {
                const CheckResult& c = e.checks[k];
                earned += scores[k].earned;
                json test = {
                    {"name", safe(test_name(e, c), 300)},
                    {"number", std::to_string(e.exercise->number) + "." + std::to_string(k + 1)},
                    {"score", points(scores[k].earned)},
                    {"max_score", points(scores[k].max)},
                    {"status", c.outcome == Outcome::passed && !e.not_implemented ? "passed" : "failed"},
                    {"output", safe(check_output(c))},
                    {"tags", {std::string(e.exercise->id)}},
                    {"visibility", visibility_of(c)},
                    {"extra_data",
                     {{"check", c.id},
                      {"outcome", std::string(outcome_name(c.outcome))},
                      {"hint", c.hint},
                      {"blocked_by", c.blocked_by},
                      {"swapped", c.swapped},
                      {"counted", c.counted},
                      {"not_implemented", e.not_implemented}}}};
                tests.push_back(std::move(test));
            }
        }
    if (lesson != nullptr) {
        int index = 0;
        for (const LessonTest& t : lesson_tests(*lesson))
            tests.push_back({{"name", safe(t.name, 300)},
                             {"number", "R." + std::to_string(++index)},
                             {"score", 0},
                             {"max_score", 0},
                             {"status", t.trouble ? "failed" : "passed"},
                             {"output", safe(t.output)},
                             {"tags", {"robustness", t.group}},
                             {"visibility", "visible"},
                             {"extra_data",
                              {{"robustness_case", t.case_name},
                               {"group", t.group},
                               {"robust", t.robust < 0 ? json(nullptr) : json(t.robust == 1)}}}});
    }
    std::string output = error.text;
    if (report != nullptr && error.text.empty()) {
        output = report->all_passed() ? tr("ui.summary.all_passed") : tr("ui.summary.not_all");
        for (const std::string& e : report->errors) output = tr("ui.error", {{"text", e}}) + "\n" + output;
    }
    json results = {{"score", points(earned)},
                    {"execution_time", (report != nullptr ? report->seconds : 0.0) + (lesson != nullptr ? lesson->seconds : 0.0)},
                    {"output", safe(output)},
                    {"visibility", "visible"},
                    {"stdout_visibility", "visible"},
                    {"tests", tests},
                    {"extra_data", provenance(report)}};
    if (!error.text.empty()) results["extra_data"]["grading_error"] = {{"kind", error.kind}, {"text", safe(error.text)}};
    write_atomically(path, results.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
}

void write_junit_xml(const std::string& path, const GradingReport* report, const GradingError& error,
                     const RobustnessReport* lesson) {
    std::ostringstream suites;
    int total = 0, failures = 0, errors = 0;
    if (report != nullptr)
        for (const ExerciseResult& e : report->exercises) {
            std::ostringstream cases;
            int suite_failures = 0, suite_errors = 0;
            for (const CheckResult& c : e.checks) {
                cases << "    <testcase classname=\"" << e.exercise->id << "\" name=\"" << xml_text(c.title) << " ("
                      << xml_text(c.id) << ")\">";
                const bool error_like = c.outcome == Outcome::crashed || c.outcome == Outcome::timed_out ||
                                        c.outcome == Outcome::not_run;
                if (c.outcome != Outcome::passed || e.not_implemented) {
                    const char* tag = error_like ? "error" : "failure";
                    ++(error_like ? suite_errors : suite_failures);
                    const std::string text = check_output(c);
                    cases << "\n      <" << tag << " type=\"" << outcome_name(c.outcome) << "\" message=\""
                          << xml_text(first_line(text)) << "\">" << xml_text(text) << "</" << tag << ">\n    ";
                } else if (!c.printed.empty()) {
                    cases << "\n      <system-out>" << xml_text(c.printed) << "</system-out>\n    ";
                }
                cases << "</testcase>\n";
            }
            const int n = int(e.checks.size());
            suites << "  <testsuite name=\"" << e.exercise->id << "\" tests=\"" << n << "\" failures=\"" << suite_failures
                   << "\" errors=\"" << suite_errors << "\">\n"
                   << cases.str() << "  </testsuite>\n";
            total += n, failures += suite_failures, errors += suite_errors;
        }
    std::vector<std::pair<std::string, std::string>> grading_errors;  // kind, text
    if (!error.text.empty()) grading_errors.push_back({error.kind, error.text});
    if (report != nullptr)
        for (const std::string& e : report->errors) grading_errors.push_back({"stale reference images", e});
    if (!grading_errors.empty()) {
        suites << "  <testsuite name=\"grader\" tests=\"" << grading_errors.size() << "\" failures=\"0\" errors=\""
               << grading_errors.size() << "\">\n";
        for (const auto& [kind, text] : grading_errors)
            suites << "    <testcase classname=\"grader\" name=\"" << xml_text(kind) << "\">\n      <error type=\"grader\" message=\""
                   << xml_text(first_line(text)) << "\">" << xml_text(text) << "</error>\n    </testcase>\n";
        suites << "  </testsuite>\n";
        total += int(grading_errors.size()), errors += int(grading_errors.size());
    }
    if (lesson != nullptr) suites << junit_lesson_suite(*lesson, total, errors);
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"grader\" tests=\"" << total
        << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" time=\""
        << number(report != nullptr ? report->seconds : 0.0) << "\">\n"
        << "  <properties>\n    <property name=\"grader_version\" value=\"" << xml_text(RT_VERSION) << "\"/>\n";
    if (report != nullptr) {
        out << "    <property name=\"seed\" value=\"" << report->seed << "\"/>\n"
            << "    <property name=\"manifest_sha256\" value=\"" << xml_text(report->manifest_sha256) << "\"/>\n";
        for (const GradedFile& f : report->files)
            out << "    <property name=\"sha256 " << xml_text(f.name) << "\" value=\"" << xml_text(f.sha256) << "\"/>\n";
    }
    out << "  </properties>\n" << suites.str() << "</testsuites>\n";
    write_atomically(path, out.str());
}

}  // namespace rt::grader
