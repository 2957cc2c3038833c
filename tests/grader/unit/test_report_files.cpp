// results.json and JUnit XML: complete, parseable whatever the student's code
// printed, with scores that add up; written also when the grading could not
// run at all. (tests/grader/check_report_files.py reads real reports with
// Python's json and xml.etree too.)
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "grader/exercises.h"
#include "grader/children/protocol.h"
#include "grader/report/report.h"
#include "grader/scoring.h"
#include "grader/report/utf8.h"

using namespace rt::grader;
using nlohmann::json;

namespace {

CheckResult check(std::string id, std::string title, Outcome outcome, std::string message = {}, bool image = false) {
    CheckResult c;
    c.id = std::move(id), c.title = std::move(title), c.outcome = outcome, c.message = std::move(message), c.image = image;
    return c;
}

GradingReport sample_report() {
    GradingReport report;
    ExerciseResult e;
    e.exercise = find_exercise(2);
    CheckResult blocked = check("ex02.image.example1", "picture example1", Outcome::blocked, "needs 4", true);
    blocked.blocked_by = {4};
    e.checks = {check("ex02.head_on", "hits \"at\" <t>", Outcome::passed),
                check("ex02.inside", "inside & out", Outcome::failed, "expected inf\ngot 1"),
                check("ex02.tangent", "tangent", Outcome::crashed, "SIGSEGV"), blocked};
    report.exercises.push_back(e);
    report.seconds = 0.25;
    report.seed = 1234;
    return report;
}

json read_json(const std::string& path) { return json::parse(read_whole_file(path)); }

}  // namespace

TEST_SUITE("report files") {
    TEST_CASE("points: 6 for the unit checks, 4 for the pictures, 64ths that add up exactly") {
        GradingReport report = sample_report();
        ExerciseResult& e = report.exercises[0];
        std::vector<CheckScore> s = score_checks(e);
        CHECK(s[0].max + s[1].max + s[2].max == 6 * point_parts);
        CHECK(s[3].max == 4 * point_parts);
        CHECK(s[0].earned == 2 * point_parts);
        CHECK(exercise_points(e) == 2.0);
        // 13 unit checks: 384 64ths do not divide evenly; the maxima still add up to 6.
        e.checks.clear();
        for (int k = 0; k < 13; ++k) e.checks.push_back(check("ex02.c" + std::to_string(k), "c", Outcome::passed));
        e.checks.push_back(check("ex02.image.example1", "p", Outcome::passed, "", true));
        s = score_checks(e);
        double sum = 0.0;
        for (const CheckScore& c : s) sum += points(c.max);
        CHECK(sum == 10.0);  // exactly, in floating point
    }

    TEST_CASE("points: a stub earns nothing, however many checks pass") {
        GradingReport report = sample_report();
        report.exercises[0].not_implemented = true;
        CHECK(exercise_points(report.exercises[0]) == 0.0);
        CHECK(total_points(report) == 0.0);
        CHECK(max_points(report) == 10.0);
    }

    TEST_CASE("points: a check left out of the score leaves its share to the others") {
        GradingReport report = sample_report();
        ExerciseResult& e = report.exercises[0];
        e.checks[3].counted = false;  // the only picture: the unit checks carry all 10 points
        const std::vector<CheckScore> s = score_checks(e);
        CHECK(s[3].max == 0);
        CHECK(s[0].max + s[1].max + s[2].max == 10 * point_parts);
    }

    TEST_CASE("results.json for Gradescope") {
        const std::string path = (std::filesystem::temp_directory_path() / "grader-results-test.json").string();
        const GradingReport report = sample_report();
        write_gradescope_json(path, &report, {});
        const json j = read_json(path);
        CHECK(j["score"] == 2.0);
        CHECK(j["execution_time"] == 0.25);
        CHECK(j["tests"].size() == 4);
        CHECK(j["tests"][0]["name"].get<std::string>().find("hits \"at\" <t>") != std::string::npos);
        CHECK(j["tests"][1]["output"] == "expected inf\ngot 1");
        CHECK(j["tests"][2]["extra_data"]["outcome"] == "crashed");
        CHECK(j["tests"][3]["extra_data"]["blocked_by"] == json::array({4}));
        CHECK(j["tests"][3]["max_score"] == 4.0);
        CHECK(j["extra_data"]["seed"] == 1234);
        CHECK(j["extra_data"]["grader_version"].is_string());
        double sum = 0.0;
        for (const json& t : j["tests"]) sum += t["score"].get<double>();
        CHECK(sum == j["score"].get<double>());
        std::filesystem::remove(path);
    }

    TEST_CASE("results.json when grading could not start") {
        const std::string path = (std::filesystem::temp_directory_path() / "grader-results-error.json").string();
        write_gradescope_json(path, nullptr, {"reference images", "the reference image x.png is missing"});
        const json j = read_json(path);
        CHECK(j["score"] == 0);
        CHECK(j["output"] == "the reference image x.png is missing");
        CHECK(j["tests"].empty());
        CHECK(j["extra_data"]["grading_error"]["kind"] == "reference images");
        std::filesystem::remove(path);
    }

    TEST_CASE("hostile text from student code: valid UTF-8, capped, parseable") {
        const std::string hostile = std::string("quote \" backslash \\ nul ") + '\0' + " bell \a esc \x1b[31m " +
                                    "invalid \xff\xfe overlong \xc0\xaf surrogate \xed\xa0\x80 cut \xe2\x82" +
                                    " ]]> </failure> U+2028 \xe2\x80\xa8 & ' \u00e4";
        GradingReport report = sample_report();
        report.exercises[0].checks[1].message = hostile + std::string(1 << 20, 'x');  // and a megabyte more
        const std::string json_path = (std::filesystem::temp_directory_path() / "grader-hostile.json").string();
        const std::string xml_path = (std::filesystem::temp_directory_path() / "grader-hostile.xml").string();
        write_gradescope_json(json_path, &report, {});
        write_junit_xml(xml_path, &report, {});
        const std::string json_text = read_whole_file(json_path), xml_text = read_whole_file(xml_path);
        CHECK(valid_utf8(json_text) == json_text);
        CHECK(valid_utf8(xml_text) == xml_text);
        CHECK(json_text.size() < 100000);
        CHECK(xml_text.size() < 100000);
        const json j = json::parse(json_text);
        const std::string output = j["tests"][1]["output"];
        CHECK(output.find("quote \" backslash \\") == 0);
        CHECK(output.find("\xef\xbf\xbd") != std::string::npos);  // U+FFFD for what was not UTF-8
        CHECK(output.find("\u00e4") != std::string::npos);
        CHECK(xml_text.find("]]>") == std::string::npos);
        CHECK(xml_text.find("&lt;/failure&gt;") != std::string::npos);
        std::filesystem::remove(json_path);
        std::filesystem::remove(xml_path);
    }

    TEST_CASE("UTF-8: a cut never splits a character") {
        const std::string text = "ab\u00e4\u00e4";  // a, b, then two 2-byte characters
        CHECK(cut_utf8(text, 3) == "ab");
        CHECK(cut_utf8(text, 4) == "ab\u00e4");
        CHECK(cut_utf8(text, 100) == text);
        CHECK(valid_utf8("\xf4\x90\x80\x80") == "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");  // beyond U+10FFFF
    }

    TEST_CASE("a report file that cannot be written is an error") {
        const GradingReport report = sample_report();
        CHECK_THROWS(write_gradescope_json("/nonexistent-folder/results.json", &report, {}));
        CHECK_THROWS(write_junit_xml("/nonexistent-folder/junit.xml", &report, {}));
    }

    TEST_CASE("JUnit XML") {
        const std::string path = (std::filesystem::temp_directory_path() / "grader-junit-test.xml").string();
        const GradingReport report = sample_report();
        write_junit_xml(path, &report, {});
        const std::string xml = read_whole_file(path);
        CHECK(xml.find("<?xml version=\"1.0\" encoding=\"UTF-8\"?>") == 0);
        CHECK(xml.find("tests=\"4\" failures=\"2\" errors=\"1\"") != std::string::npos);
        CHECK(xml.find("name=\"hits &quot;at&quot; &lt;t&gt; (ex02.head_on)\"") != std::string::npos);
        CHECK(xml.find("inside &amp; out") != std::string::npos);
        CHECK(xml.find("<error type=\"crashed\" message=\"SIGSEGV\">") != std::string::npos);
        CHECK(xml.find("<failure type=\"blocked\"") != std::string::npos);
        CHECK(xml.find("<property name=\"seed\" value=\"1234\"/>") != std::string::npos);
        CHECK(xml.find("</testsuites>") != std::string::npos);
        std::filesystem::remove(path);
    }

    TEST_CASE("JUnit XML names a grading error by its kind") {
        const std::string path = (std::filesystem::temp_directory_path() / "grader-junit-error.xml").string();
        write_junit_xml(path, nullptr, {"grading", "cannot start the worker"});
        const std::string xml = read_whole_file(path);
        CHECK(xml.find("<testcase classname=\"grader\" name=\"grading\">") != std::string::npos);
        CHECK(xml.find("reference images") == std::string::npos);
        std::filesystem::remove(path);
    }
}
