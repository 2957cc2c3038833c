// The doctest side of the child: a reporter that turns doctest's events into
// records, one worker per check.
#include "grader/children/child.h"

#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <new>
#include <optional>
#include <string_view>

#include "grader/checks/check_support.h"
#include "grader/children/protocol.h"
#include "grader/worker/link.h"

namespace rt::grader {

namespace {

RecordWriter* record_writer = nullptr;  // set while run_unit_child runs
std::vector<std::string>* listed_names = nullptr;  // set while list_checks runs

std::string join(const std::vector<std::string>& names) {
    std::string joined;
    for (const std::string& name : names) joined += (joined.empty() ? "" : ",") + name;
    return joined;
}

// Turns doctest's events into records. One record per check start and end;
// a check ends at its first failure (fail_check throws).
struct GraderReporter : doctest::IReporter {
    explicit GraderReporter(const doctest::ContextOptions&) {}

    void report_query(const doctest::QueryData& query) override {
        if (listed_names == nullptr) return;
        for (unsigned k = 0; k < query.num_data; ++k) listed_names->push_back(query.data[k]->m_name);
    }
    void test_run_start() override {}
    void test_run_end(const doctest::TestRunStats&) override {}

    void test_case_start(const doctest::TestCaseData& data) override {
        name_ = data.m_name;
        failure_.reset();
        exception_.reset();
        take_failure();  // nothing from an earlier check may leak into this one
        if (record_writer == nullptr) return;
        WorkerLink::get().begin_check();
        record_writer->write({"start", name_});
    }
    void test_case_reenter(const doctest::TestCaseData&) override {}

    void test_case_end(const doctest::CurrentTestCaseStats& stats) override {
        if (record_writer == nullptr) return;
        const CheckWork work = WorkerLink::get().end_check();
        for (const auto& [function, timing] : work.timing)
            record_writer->write({"timing", name_, function, std::to_string(timing.calls), std::to_string(timing.seconds),
                                  std::to_string(timing.stub_answers)});
        if (!work.output.text.empty() || work.output.dropped > 0)
            record_writer->write({"output", name_, work.output.text, std::to_string(work.output.dropped)});
        // The worker's trouble decides: the check's own verdict may only
        // say that the call threw WorkerLost.
        if (work.trouble)
            record_writer->write({"trouble", name_, std::string(trouble_kind_name(work.trouble->kind)),
                                  work.trouble->function, work.trouble->detail});
        else if (exception_) record_writer->write({"exception", name_, *exception_});
        else if (failure_) record_writer->write({"fail", name_, failure_->hint, failure_->details});
        else if (stats.failure_flags != 0 || stats.numAssertsFailedCurrentTest > 0)
            record_writer->write({"fail", name_, "common.hint.none", "failed"});
        else record_writer->write({"pass", name_});
    }

    void test_case_exception(const doctest::TestCaseException& e) override {
        exception_ = std::string(e.error_string.c_str());
    }
    void subcase_start(const doctest::SubcaseSignature&) override {}
    void subcase_end() override {}

    void log_assert(const doctest::AssertData& data) override {
        if (!data.m_failed || failure_) return;
        if (auto recorded = take_failure()) {
            failure_ = std::move(*recorded);
        } else {  // a plain doctest assertion (none in the checks, but be safe)
            failure_ = RecordedFailure{"common.hint.none", std::string(data.m_expr) + ": " + data.m_decomp.c_str()};
        }
    }
    // fail_check ends a check with doctest's FAIL, which arrives here.
    void log_message(const doctest::MessageData& data) override {
        if (failure_) return;
        if (auto recorded = take_failure()) failure_ = std::move(*recorded);
        else if (data.m_severity & doctest::assertType::is_require)
            failure_ = RecordedFailure{"common.hint.none", data.m_string.c_str()};
    }
    void test_case_skipped(const doctest::TestCaseData&) override {}

private:
    std::string name_;
    std::optional<RecordedFailure> failure_;
    std::optional<std::string> exception_;
};

void configure(doctest::Context& context, const std::string& suite) {
    context.setOption("reporters", "grader");
    context.setOption("test-suite", suite.c_str());
    context.setOption("no-breaks", true);
    context.setOption("no-version", true);
    context.setOption("order-by", "file");
}

}  // namespace

DOCTEST_REGISTER_REPORTER("grader", 0, GraderReporter);

std::vector<std::string> list_checks(const std::string& exercise_id) {
    std::vector<std::string> names;
    doctest::Context context;
    configure(context, exercise_id);
    const char* list_flag[] = {"grader", "--list-test-cases"};  // a flag: setOption cannot set it
    context.applyCommandLine(2, list_flag);
    listed_names = &names;
    context.run();
    listed_names = nullptr;
    return names;
}

int run_unit_child(const std::string& exercise_id, const std::vector<std::string>& only, const std::string& result_path,
                   const std::string& worker, const WorkerLimits& limits) {
    WorkerLink::configure(worker, limits);
    RecordWriter writer = result_path.rfind("fd:", 0) == 0 ? RecordWriter(std::atoi(result_path.c_str() + 3))
                                                           : RecordWriter(result_path);
    record_writer = &writer;
    doctest::Context context;
    configure(context, exercise_id);
    if (!only.empty()) context.setOption("test-case", join(only).c_str());
    context.run();
    writer.write({"done"});
    record_writer = nullptr;
    return 0;
}

}  // namespace rt::grader
