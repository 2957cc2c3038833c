#include "grader/children/child_support.h"

#include <atomic>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "grader/messages/messages.h"
#include "grader/children/protocol.h"
#include "grader/report/utf8.h"

namespace fs = std::filesystem;

namespace rt::grader {

WorkFolder::WorkFolder() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("rt-grader-" + std::to_string(process_id()) + "-" + std::to_string(++counter));
    fs::create_directories(path_);
}

WorkFolder::~WorkFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
}

std::string with_hint(const std::string& details, std::string_view hint) {
    const std::string text = hint.empty() ? std::string() : tr(hint);
    if (text.empty()) return details;
    return details + "\n" + tr("ui.hint", {{"hint", text}});
}

std::string trouble_hint(std::string_view exercise_id, std::string_view kind) {
    const std::string own = std::string(exercise_id) + ".hint." + std::string(kind);
    if (has_message(own)) return own;
    return kind == "crash" ? "common.hint.crash" : "common.hint.timeout";
}

std::string printed_output(const std::string& text, std::size_t dropped) {
    // The start of the output: a debug print in the first call shows what went wrong first.
    constexpr std::size_t shown = 600;
    std::string valid = valid_utf8(text);
    std::size_t more = dropped;
    if (valid.size() > shown) {
        std::string cut = cut_utf8(valid, shown);
        more += valid.size() - cut.size();
        valid = std::move(cut);
    }
    while (!valid.empty() && (valid.back() == '\n' || valid.back() == '\r')) valid.pop_back();
    if (valid.empty() && more == 0) return {};
    if (more > 0) valid += "\n" + tr("ui.printed_more", {{"bytes", std::to_string(more)}});
    // std::string("\n"): GCC 12 warns falsely (-Wrestrict) about "\n" + a temporary string here.
    return std::string("\n") + tr("ui.printed", {{"output", valid}});
}

std::string printed_output(const WorkerOutput& output) { return printed_output(output.text, output.dropped); }

TroubleText trouble_text(const WorkerTrouble& t, std::string_view exercise_id, const ChildLimits& limits) {
    using Kind = WorkerTrouble::Kind;
    TroubleText text;
    std::string what;
    switch (t.kind) {
        case Kind::crashed: {
            ChildOutcome outcome;
            outcome.crash_name = t.detail.empty() ? "?" : t.detail;
            what = crash_text(outcome);
            text.hint = trouble_hint(exercise_id, "crash");
            break;
        }
        case Kind::exited:
            what = tr("ui.exited", {{"code", t.detail}});
            text.hint = "common.hint.exit";
            break;
        case Kind::cpu_time:
            what = tr("ui.timed_out", {{"seconds", seconds_text(std::max(1.0, std::ceil(limits.timeout_seconds)))}});
            text.hint = trouble_hint(exercise_id, "timeout");
            text.timed_out = true;
            break;
        case Kind::wall_time:
            what = tr("ui.wall_time", {{"seconds", seconds_text(worker_limits(limits).wall_seconds)}});
            text.hint = "common.hint.waiting";
            text.timed_out = true;
            break;
        case Kind::file_size:
            what = tr("ui.file_size", {{"limit", std::to_string(worker_limits(limits).file_mb)}});
            text.hint = "common.hint.file_size";
            break;
        case Kind::malformed:
            what = tr("ui.malformed", {{"what", t.detail}});
            text.hint = "common.hint.malformed";
            break;
        case Kind::not_run:
            text.not_run = true;
            text.message = tr("ui.not_run");
            return text;
        case Kind::no_worker:
            throw std::runtime_error("cannot start the worker that runs the student's code: " + t.detail);
    }
    if (!t.function.empty()) what += " " + tr("ui.in_function", {{"function", t.function}});
    else if (t.kind != Kind::cpu_time && t.kind != Kind::wall_time) what += " " + tr("ui.outside_calls");
    text.message = with_hint(what, text.hint);
    return text;
}

WorkerLimits worker_limits(const ChildLimits& limits) {
    WorkerLimits w;
    w.cpu_seconds = limits.timeout_seconds;
    w.wall_seconds = 3.0 * std::max(1.0, std::ceil(limits.timeout_seconds)) + 5.0;
    w.memory_mb = limits.memory_mb;
    return w;
}

std::string crash_text(const ChildOutcome& outcome) {
    const std::string key = "signal." + outcome.crash_name;
    const std::string description = has_message(key) ? tr(key) : tr("signal.other");
    return tr("ui.crashed", {{"signal", outcome.crash_name}, {"description", description}});
}

std::string exception_text(const std::string& what, const ChildLimits& limits) {
    if (what == "std::bad_alloc") return tr("ui.out_of_memory", {{"limit", std::to_string(limits.memory_mb)}});
    return tr("ui.exception", {{"what", what}});
}

std::string seconds_text(double seconds) {
    std::ostringstream text;
    text << seconds;
    return text.str();
}

}  // namespace rt::grader
