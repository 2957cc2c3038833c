#include "grader/child_support.h"

#include <atomic>
#include <sstream>

#include "grader/messages.h"
#include "grader/protocol.h"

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

namespace {

std::string read_tail(const std::string& path, std::size_t max_chars = 600) {
    std::string text = read_whole_file(path);
    if (text.size() > max_chars) text = "..." + text.substr(text.size() - max_chars);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return text;
}

}  // namespace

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

std::string printed_output(const std::string& log) {
    const std::string tail = read_tail(log);
    // std::string("\n"): GCC 12 warns falsely (-Wrestrict) about "\n" + a temporary string here.
    return tail.empty() ? std::string() : std::string("\n") + tr("ui.printed", {{"output", tail}});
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
