#include "grader/report/report.h"

#include <algorithm>
#include <string_view>

#include "grader/messages/messages.h"

namespace rt::grader {

namespace {

// Width on the terminal: counts characters, not the bytes of UTF-8.
std::size_t display_width(std::string_view text) {
    return std::size_t(std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

std::string padded(const std::string& text, std::size_t width) {
    const std::size_t w = display_width(text);
    return w >= width ? text : text + std::string(width - w, ' ');
}

enum class Tone { good, bad, waiting };

std::string painted(const std::string& text, Tone tone, bool colour) {
    if (!colour) return text;
    const char* code = tone == Tone::good ? "\033[32m" : tone == Tone::bad ? "\033[31;1m" : "\033[33m";
    return code + text + "\033[0m";
}

std::vector<int> blockers_of(const ExerciseResult& e) {
    std::vector<int> all;
    for (const CheckResult& c : e.checks)
        for (int d : c.blocked_by)
            if (d != e.exercise->number && std::find(all.begin(), all.end(), d) == all.end()) all.push_back(d);
    std::sort(all.begin(), all.end());
    return all;
}

bool has(const ExerciseResult& e, Outcome outcome) {
    return std::any_of(e.checks.begin(), e.checks.end(), [&](const CheckResult& c) { return c.outcome == outcome; });
}

std::pair<std::string, Tone> verdict(const ExerciseResult& e) {
    if (e.passed()) return {tr("ui.verdict.passed"), Tone::good};
    // Stub-like answers of checks that wait for another exercise may be that
    // exercise's doing: then the table says what it waits for.
    if (e.not_implemented && !has(e, Outcome::blocked)) return {tr("ui.verdict.not_implemented"), Tone::waiting};
    if (has(e, Outcome::crashed)) return {tr("ui.verdict.crashed"), Tone::bad};
    if (has(e, Outcome::timed_out)) return {tr("ui.verdict.timed_out"), Tone::bad};
    if (has(e, Outcome::failed)) return {tr("ui.verdict.failed"), Tone::bad};
    const std::vector<int> waits = blockers_of(e);
    std::string list;
    for (int d : waits) list += (list.empty() ? "" : ", ") + std::to_string(d);
    if (!waits.empty()) return {tr("ui.verdict.waits", {{"list", list}}), Tone::waiting};
    return {tr("ui.verdict.failed"), Tone::bad};
}

std::string fraction(int passed, int total) { return std::to_string(passed) + "/" + std::to_string(total); }

void print_table(std::FILE* out, const GradingReport& report, const PrintStyle& style) {
    const std::size_t name_width = 26;
    std::fprintf(out, "%s %s %s %s\n", padded(tr("ui.column.exercise"), name_width + 4).c_str(),
                 padded(tr("ui.column.units"), 12).c_str(), padded(tr("ui.column.images"), 8).c_str(),
                 tr("ui.column.verdict").c_str());
    for (const ExerciseResult& e : report.exercises) {
        const auto [text, tone] = verdict(e);
        char number[8];
        std::snprintf(number, sizeof number, "%3d ", e.exercise->number);
        std::fprintf(out, "%s%s %s %s %s\n", number, padded(std::string(e.exercise->function), name_width).c_str(),
                     padded(fraction(e.count(false, true), e.count(false, false)), 12).c_str(),
                     padded(fraction(e.count(true, true), e.count(true, false)), 8).c_str(),
                     painted(text, tone, style.colour).c_str());
    }
}

// Indents every line of a message.
std::string indented(const std::string& text, const std::string& indent) {
    std::string result = indent;
    for (char c : text) {
        result += c;
        if (c == '\n') result += indent;
    }
    return result;
}

// `previous`: the message printed just before; the same one again (a crash
// that ends every check, a dependency) is not repeated.
void print_check(std::FILE* out, const CheckResult& c, const PrintStyle& style, const std::string& previous) {
    const bool ok = c.outcome == Outcome::passed;
    const Tone tone = ok ? Tone::good : c.outcome == Outcome::blocked ? Tone::waiting : Tone::bad;
    std::string status = painted(tr(std::string("ui.outcome.") + std::string(outcome_name(c.outcome))), tone, style.colour);
    const bool repeated = !ok && !c.message.empty() && c.message == previous;
    if (repeated) status.append(" ").append(tr("ui.as_above"));
    std::fprintf(out, "  - %s: %s\n", c.title.c_str(), status.c_str());
    if (!c.message.empty() && !repeated && (!ok || style.verbose))
        std::fprintf(out, "%s\n", indented(c.message, "      ").c_str());
}

void print_details(std::FILE* out, const ExerciseResult& e, const PrintStyle& style) {
    const int shown_at_most = 3;  // a student fixes one thing at a time; --verbose shows all
    std::fprintf(out, "\n%s\n", tr("ui.exercise_heading", {{"number", std::to_string(e.exercise->number)},
                                                            {"function", std::string(e.exercise->function)},
                                                            {"file", std::string(e.exercise->file)}})
                                    .c_str());
    if (e.not_implemented && !style.verbose) {
        print_check(out, e.checks.front(), style, "");
        // The table counts the checks without the pictures: so does this line.
        const auto others = std::count_if(e.checks.begin(), e.checks.end(), [](const CheckResult& c) { return !c.image; }) - 1;
        if (others > 0)
            std::fprintf(out, "  %s\n", tr("ui.other_checks_hidden", {{"count", std::to_string(others)},
                                                                     {"number", std::to_string(e.exercise->number)}})
                                            .c_str());
        return;
    }
    int shown = 0, hidden = 0;
    std::string previous;
    for (const CheckResult& c : e.checks) {
        if (c.outcome == Outcome::passed && !style.verbose) continue;
        // Every picture is shown: it says where the images are.
        if (!c.image && shown >= shown_at_most && !style.verbose && c.outcome != Outcome::passed) {
            ++hidden;
            continue;
        }
        print_check(out, c, style, previous);
        previous = c.message;
        if (!c.image && c.outcome != Outcome::passed) ++shown;
    }
    if (hidden > 0)
        std::fprintf(out, "  %s\n", tr("ui.more_failures", {{"count", std::to_string(hidden)},
                                                             {"number", std::to_string(e.exercise->number)}})
                                        .c_str());
}

}  // namespace

void print_report(std::FILE* out, const GradingReport& report, const PrintStyle& style) {
    for (const std::string& error : report.errors)
        std::fprintf(out, "%s\n", painted(tr("ui.error", {{"text", error}}), Tone::bad, style.colour).c_str());
    for (const std::string& warning : report.warnings)
        std::fprintf(out, "%s\n", painted(tr("ui.warning", {{"text", warning}}), Tone::waiting, style.colour).c_str());
    for (const GradedFile& f : report.files)
        if (f.newer_than_worker)
            std::fprintf(out, "%s\n", painted(tr("ui.warning", {{"text", tr("ui.not_rebuilt", {{"file", f.name}})}}),
                                               Tone::waiting, style.colour).c_str());
    if (!report.warnings.empty() || !report.errors.empty()) std::fprintf(out, "\n");
    print_table(out, report, style);
    for (const ExerciseResult& e : report.exercises)
        if (!e.passed() || style.verbose) print_details(out, e, style);
    std::fprintf(out, "\n%s\n", tr("ui.pictures_folder", {{"path", report.output}}).c_str());
    std::fprintf(out, "%s\n", tr("ui.seed", {{"seed", std::to_string(report.seed)}}).c_str());
    const bool all = report.all_passed();
    const std::string summary = all                    ? tr("ui.summary.all_passed")
                                : report.judged_passed() ? tr("ui.summary.all_judged")
                                                         : tr("ui.summary.not_all");
    std::fprintf(out, "%s\n", painted(summary, all ? Tone::good : Tone::bad, style.colour).c_str());
}

}  // namespace rt::grader
