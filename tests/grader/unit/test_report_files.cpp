// results.json and JUnit XML: escaped, complete, with the scores Gradescope
// adds up; written also when the grading could not run at all.
#include <doctest/doctest.h>

#include <filesystem>

#include "grader/exercises.h"
#include "grader/protocol.h"
#include "grader/report.h"

using namespace rt::grader;

namespace {

GradingReport sample_report() {
    GradingReport report;
    ExerciseResult e;
    e.exercise = find_exercise(2);
    CheckResult pass{"ex02.head_on", "hits \"at\" <t>", Outcome::passed, "", "", {}, false, {}};
    CheckResult fail{"ex02.inside", "inside & out", Outcome::failed, "ex02.hint.inside", "expected inf\ngot 1", {}, false, {}};
    CheckResult crash{"ex02.tangent", "tangent", Outcome::crashed, "common.hint.crash", "SIGSEGV", {}, false, {}};
    CheckResult image{"ex02.image.example1", "picture example1", Outcome::blocked, "", "needs 4", {4}, true, {}};
    e.checks = {pass, fail, crash, image};
    report.exercises.push_back(e);
    report.seconds = 0.25;
    return report;
}

}  // namespace

TEST_SUITE("report files") {
    TEST_CASE("points: 6 for the unit checks, 4 for the pictures of an exercise") {
        const GradingReport report = sample_report();
        const ExerciseResult& e = report.exercises[0];
        CHECK(check_points(e, e.checks[0]) == doctest::Approx(2.0));
        CHECK(check_points(e, e.checks[3]) == doctest::Approx(4.0));
    }

    TEST_CASE("results.json for Gradescope") {
        const std::string path = (std::filesystem::temp_directory_path() / "grader-results-test.json").string();
        const GradingReport report = sample_report();
        write_gradescope_json(path, &report, "");
        const std::string json = read_whole_file(path);
        CHECK(json.find("\"score\": 2,") != std::string::npos);
        CHECK(json.find("\"execution_time\": 0.25") != std::string::npos);
        CHECK(json.find("hits \\\"at\\\" <t>") != std::string::npos);
        CHECK(json.find("expected inf\\ngot 1") != std::string::npos);
        CHECK(json.find("\"outcome\": \"crashed\"") != std::string::npos);
        CHECK(json.find("\"blocked_by\": [4]") != std::string::npos);
        CHECK(json.find("\"max_score\": 4") != std::string::npos);
        std::filesystem::remove(path);
    }

    TEST_CASE("results.json when grading could not start") {
        const std::string path = (std::filesystem::temp_directory_path() / "grader-results-error.json").string();
        write_gradescope_json(path, nullptr, "the reference image x.png is missing");
        const std::string json = read_whole_file(path);
        CHECK(json.find("\"score\": 0") != std::string::npos);
        CHECK(json.find("\"output\": \"the reference image x.png is missing\"") != std::string::npos);
        CHECK(json.find("\"tests\": [\n  ]") != std::string::npos);
        std::filesystem::remove(path);
    }

    TEST_CASE("JUnit XML") {
        const std::string path = (std::filesystem::temp_directory_path() / "grader-junit-test.xml").string();
        const GradingReport report = sample_report();
        write_junit_xml(path, &report, "");
        const std::string xml = read_whole_file(path);
        CHECK(xml.find("<?xml version=\"1.0\" encoding=\"UTF-8\"?>") == 0);
        CHECK(xml.find("tests=\"4\" failures=\"2\" errors=\"1\"") != std::string::npos);
        CHECK(xml.find("name=\"hits &quot;at&quot; &lt;t&gt; (ex02.head_on)\"") != std::string::npos);
        CHECK(xml.find("inside &amp; out") != std::string::npos);
        CHECK(xml.find("<error type=\"crashed\" message=\"SIGSEGV\">") != std::string::npos);
        CHECK(xml.find("<failure type=\"blocked\"") != std::string::npos);
        CHECK(xml.find("</testsuites>") != std::string::npos);
        std::filesystem::remove(path);
    }
}
