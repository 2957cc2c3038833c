// results.json for Gradescope and JUnit XML for CI: the same results as the
// table, for programs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "grader/messages.h"
#include "grader/report.h"
#include "grader/robustness.h"

namespace rt::grader {

namespace {

std::string json_string(const std::string& text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        if (c == '"') out += "\\\"";
        else if (c == '\\') out += "\\\\";
        else if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (c == '\r') out += "\\r";
        else if (c < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
            out += escaped;
        } else out += char(c);  // UTF-8 passes through
    }
    return out + "\"";
}

std::string xml_text(const std::string& text) {
    std::string out;
    for (unsigned char c : text) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else if (c < 0x20 && c != '\n' && c != '\t') out += ' ';  // not allowed in XML 1.0
        else out += char(c);
    }
    return out;
}

std::string number(double x) {
    std::ostringstream text;
    text.precision(6);
    text << (std::fabs(x) < 5e-7 ? 0.0 : x);
    return text.str();
}

// Written next to the target and renamed: a reader never sees half a file.
void write_atomically(const std::string& path, const std::string& content) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << content;
        out.close();
        if (!out) throw std::runtime_error("cannot write '" + path + "'");
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) throw std::runtime_error("cannot write '" + path + "': " + error.message());
}

std::string test_name(const ExerciseResult& e, const CheckResult& c) {
    return tr("ui.test_name", {{"number", std::to_string(e.exercise->number)}, {"title", c.title}});
}

std::string json_test(const ExerciseResult& e, const CheckResult& c, int index) {
    const double max = check_points(e, c);
    std::string blocked;
    for (int d : c.blocked_by) blocked += (blocked.empty() ? "" : ", ") + std::to_string(d);
    std::ostringstream out;
    out << "    {\"name\": " << json_string(test_name(e, c))
        << ", \"number\": " << json_string(std::to_string(e.exercise->number) + "." + std::to_string(index))
        << ", \"score\": " << number(c.outcome == Outcome::passed ? max : 0.0) << ", \"max_score\": " << number(max)
        << ", \"status\": \"" << (c.outcome == Outcome::passed ? "passed" : "failed") << "\""
        << ", \"output\": " << json_string(c.message) << ", \"tags\": [" << json_string(std::string(e.exercise->id))
        << "], \"visibility\": \"visible\""
        << ", \"extra_data\": {\"check\": " << json_string(c.id) << ", \"outcome\": \"" << outcome_name(c.outcome)
        << "\", \"hint\": " << json_string(c.hint) << ", \"blocked_by\": [" << blocked << "]}}";
    return out.str();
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

std::string json_lesson_test(const LessonTest& t, int index) {
    std::ostringstream out;
    out << "    {\"name\": " << json_string(t.name) << ", \"number\": " << json_string("R." + std::to_string(index))
        << ", \"score\": 0, \"max_score\": 0, \"status\": \"" << (t.trouble ? "failed" : "passed") << "\""
        << ", \"output\": " << json_string(t.output) << ", \"tags\": [\"robustness\", " << json_string(t.group)
        << "], \"visibility\": \"visible\", \"extra_data\": {\"robustness_case\": " << json_string(t.case_name)
        << ", \"group\": " << json_string(t.group) << ", \"robust\": "
        << (t.robust < 0 ? "null" : t.robust ? "true" : "false") << "}}";
    return out.str();
}

std::string junit_lesson_suite(const RobustnessReport& lesson, int& total, int& errors) {
    std::ostringstream cases;
    int suite_errors = 0, n = 0;
    for (const LessonTest& t : lesson_tests(lesson)) {
        ++n;
        cases << "    <testcase classname=\"robustness." << t.group << "\" name=\"" << xml_text(t.name) << "\">";
        if (t.trouble) {
            ++suite_errors;
            cases << "\n      <error type=\"crashed\" message=\"" << xml_text(t.output.substr(0, t.output.find('\n')))
                  << "\">" << xml_text(t.output) << "</error>\n    ";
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

void write_gradescope_json(const std::string& path, const GradingReport* report, const std::string& error,
                           const RobustnessReport* lesson) {
    double score = 0.0;
    std::string tests;
    if (report != nullptr)
        for (const ExerciseResult& e : report->exercises) {
            int index = 0;
            for (const CheckResult& c : e.checks) {
                if (c.outcome == Outcome::passed) score += check_points(e, c);
                tests += (tests.empty() ? "" : ",\n") + json_test(e, c, ++index);
            }
        }
    if (lesson != nullptr) {
        int index = 0;
        for (const LessonTest& t : lesson_tests(*lesson)) tests += (tests.empty() ? "" : ",\n") + json_lesson_test(t, ++index);
    }
    std::string output = error;
    if (report != nullptr && error.empty())
        output = report->all_passed() ? tr("ui.summary.all_passed") : tr("ui.summary.not_all");
    std::ostringstream out;
    out << "{\n  \"score\": " << number(score) << ",\n  \"execution_time\": "
        << number((report != nullptr ? report->seconds : 0.0) + (lesson != nullptr ? lesson->seconds : 0.0))
        << ",\n  \"output\": " << json_string(output)
        << ",\n  \"visibility\": \"visible\",\n  \"stdout_visibility\": \"visible\",\n  \"tests\": [\n"
        << tests << (tests.empty() ? "" : "\n") << "  ]\n}\n";
    write_atomically(path, out.str());
}

void write_junit_xml(const std::string& path, const GradingReport* report, const std::string& error,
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
                if (c.outcome != Outcome::passed) {
                    const char* tag = error_like ? "error" : "failure";
                    ++(error_like ? suite_errors : suite_failures);
                    const std::string first_line = c.message.substr(0, c.message.find('\n'));
                    cases << "\n      <" << tag << " type=\"" << outcome_name(c.outcome) << "\" message=\""
                          << xml_text(first_line) << "\">" << xml_text(c.message) << "</" << tag << ">\n    ";
                }
                cases << "</testcase>\n";
            }
            const int n = int(e.checks.size());
            suites << "  <testsuite name=\"" << e.exercise->id << "\" tests=\"" << n << "\" failures=\"" << suite_failures
                   << "\" errors=\"" << suite_errors << "\">\n"
                   << cases.str() << "  </testsuite>\n";
            total += n, failures += suite_failures, errors += suite_errors;
        }
    if (!error.empty()) {
        suites << "  <testsuite name=\"grader\" tests=\"1\" failures=\"0\" errors=\"1\">\n"
               << "    <testcase classname=\"grader\" name=\"reference images\">\n      <error type=\"grader\" message=\""
               << xml_text(error.substr(0, error.find('\n'))) << "\">" << xml_text(error) << "</error>\n    </testcase>\n"
               << "  </testsuite>\n";
        ++total, ++errors;
    }
    if (lesson != nullptr) suites << junit_lesson_suite(*lesson, total, errors);
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"grader\" tests=\"" << total
        << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" time=\""
        << number(report != nullptr ? report->seconds : 0.0) << "\">\n"
        << suites.str() << "</testsuites>\n";
    write_atomically(path, out.str());
}

}  // namespace rt::grader
