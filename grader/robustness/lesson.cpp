// The lesson of grader --robustness: per case the measured figures, and for
// a fragile one why the formula fails there and what the robust formula
// does. Every sentence comes from the catalogue (robust.*); the stress
// library's own English explanations are not used, so that German comes out
// German and the student is not sent to the teacher's solution.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "grader/exercises.h"
#include "grader/messages/messages.h"
#include "grader/robustness/robustness.h"

namespace rt::grader {

namespace {

// How the figures of a case are told.
enum class Figures { kernel, box_normal, nan_input, shadow, mirror, paths, pixels };

struct CaseInfo {
    std::string_view name;    // the stress library's name of the case
    std::string_view title;   // robust.case.<title>
    std::string_view from, to;  // the range in the title, if it has one
    std::string_view family;  // robust.why.<family>, robust.fix.<family>
    Figures figures;
    bool strict;  // every wrong hit/miss counts (else only those beyond the rounding band)
    bool ulps;    // the error of t is judged
};

const std::vector<CaseInfo>& case_infos() {
    static const std::vector<CaseInfo> list = {
        {"sphere far 1e3", "sphere_far", "10^2", "10^3", "sphere_far", Figures::kernel, true, true},
        {"sphere far 1e6", "sphere_far", "10^5", "10^6", "sphere_far", Figures::kernel, true, true},
        {"sphere far 1e7", "sphere_far", "10^6", "10^7", "sphere_far", Figures::kernel, true, true},
        {"sphere far 1e8", "sphere_far", "10^7", "10^8", "sphere_far", Figures::kernel, true, true},
        {"sphere far 1e9", "sphere_far", "10^8", "10^9", "sphere_far", Figures::kernel, true, true},
        {"sphere ground", "sphere_ground", "", "", "sphere_ground", Figures::kernel, false, true},
        {"sphere grazing", "sphere_grazing", "", "", "sphere_far", Figures::kernel, false, false},
        {"plane grazing", "plane_grazing", "", "", "plane", Figures::kernel, true, false},
        {"plane far", "plane_far", "", "", "plane", Figures::kernel, true, true},
        {"box in face plane", "box_in_face", "", "", "box_normal", Figures::box_normal, true, false},
        {"box edges", "box_edges", "", "", "box_normal", Figures::box_normal, false, false},
        {"nan and inf", "nan", "", "", "nan", Figures::nan_input, true, false},
        {"shadow far light", "shadow_far_light", "", "", "shadow", Figures::shadow, true, false},
        {"shadow ground", "shadow_ground", "", "", "shadow", Figures::shadow, true, false},
        {"shadow terminator", "shadow_terminator", "", "", "shadow", Figures::shadow, true, false},
        {"coincident surfaces", "coincident", "", "", "shadow", Figures::shadow, true, false},
        {"mirror re-intersection", "mirror", "", "", "mirror", Figures::mirror, true, false},
        {"mirror two spheres", "two_mirrors", "", "", "mirror", Figures::paths, true, false},
        {"lights in geometry", "lights", "", "", "lights", Figures::pixels, true, false},
    };
    return list;
}

const CaseInfo* find_info(std::string_view name) {
    for (const CaseInfo& info : case_infos())
        if (info.name == name) return &info;
    return nullptr;
}

// ---- numbers for people -------------------------------------------------------------------

std::string count(long long n) { return group_digits(n); }

// " (0.12 %)", or "" for none (the space before % does not break a line).
std::string share(long long part, long long whole) {
    if (part <= 0 || whole <= 0) return "";
    const double p = 100.0 * double(part) / double(whole);
    char text[48];
    std::snprintf(text, sizeof text, p >= 10.0 ? " (%.0f\u00a0%%)" : " (%.2g\u00a0%%)", p);
    return text;
}

// 0.6, 16, 164, 1.5e8: a few digits are enough to see how far off t is.
std::string ulps(double x) {
    char text[32];
    if (x < 10.0) std::snprintf(text, sizeof text, "%.1f", x);
    else if (x < 10000.0) std::snprintf(text, sizeof text, "%.0f", x);
    else {
        const int exponent = int(std::floor(std::log10(x)));
        std::snprintf(text, sizeof text, "%.1fe%d", x / std::pow(10.0, exponent), exponent);
    }
    return text;
}

// ---- the figures of one case --------------------------------------------------------------

std::string hit_or_miss(const CaseInfo& info, const stress::CaseResult& c) {
    const std::string trials = count(c.trials);
    if (c.misclassified <= 0) return tr("robust.fig.hits_all", {{"trials", trials}});
    if (info.strict || c.misclassified_outside == c.misclassified)
        return tr("robust.fig.hits_wrong", {{"count", count(c.misclassified)}, {"trials", trials},
                                            {"share", share(c.misclassified, c.trials)}});
    if (c.misclassified_outside <= 0) return tr("robust.fig.hits_blurred", {{"count", count(c.misclassified)}, {"trials", trials}});
    return tr("robust.fig.hits_wrong_clear", {{"count", count(c.misclassified)}, {"trials", trials},
                                              {"share", share(c.misclassified, c.trials)},
                                              {"clear", count(c.misclassified_outside)}});
}

std::string t_error(const stress::CaseResult& c) {
    if (c.ulp_median < 0) return "";
    const double largest = c.ulp_max_clear >= 0 ? c.ulp_max_clear : c.ulp_max;
    return tr("robust.fig.t_error", {{"median", ulps(c.ulp_median)}, {"largest", ulps(largest)}});
}

std::vector<std::string> figure_parts(const CaseInfo& info, const stress::CaseResult& c) {
    std::vector<std::string> parts;
    switch (info.figures) {
        case Figures::kernel:
            parts.push_back(hit_or_miss(info, c));
            if (info.ulps) parts.push_back(t_error(c));
            break;
        case Figures::box_normal:
            parts.push_back(tr("robust.fig.faces", {{"count", count(std::max(0LL, c.wrong_normals_outside))},
                                                    {"hits", count(std::max(0LL, c.hits))}}));
            break;
        case Figures::nan_input:
            parts.push_back(c.misclassified <= 0
                                ? tr("robust.fig.no_hit_all", {{"trials", count(c.trials)}})
                                : tr("robust.fig.no_hit_wrong", {{"count", count(c.misclassified)}, {"trials", count(c.trials)},
                                                                 {"share", share(c.misclassified, c.trials)}}));
            break;
        case Figures::shadow:
            parts.push_back(tr("robust.fig.false_shadows", {{"count", count(c.false_shadows)}, {"lit", count(c.lit)},
                                                            {"share", share(c.false_shadows, c.lit)}}));
            if (c.shadowed > 0)
                parts.push_back(tr("robust.fig.false_lights", {{"count", count(c.false_lights)}, {"shadowed", count(c.shadowed)}}));
            break;
        case Figures::mirror:
            parts.push_back(tr("robust.fig.reintersections", {{"count", count(c.reintersections)}, {"spawned", count(c.spawned)},
                                                              {"share", share(c.reintersections, c.spawned)}}));
            break;
        case Figures::paths:
            parts.push_back(tr("robust.fig.paths", {{"count", count(c.reintersections)}, {"spawned", count(c.spawned)}}));
            break;
        case Figures::pixels:
            parts.push_back(tr("robust.fig.pixels", {{"count", count(c.nan_results)}, {"trials", count(c.trials)}}));
            break;
    }
    if (c.nan_results > 0 && info.figures != Figures::pixels)
        parts.push_back(tr("robust.fig.nan", {{"count", count(c.nan_results)}}));
    std::erase(parts, std::string());
    return parts;
}

std::string figures_text(const stress::CaseResult& c) {
    const CaseInfo* info = find_info(c.name);
    if (info == nullptr) return "";
    std::string text;
    for (const std::string& part : figure_parts(*info, c)) text += (text.empty() ? "" : "; ") + part;
    return text;
}

std::string explanation(std::string_view family) {
    return tr("robust.why." + std::string(family)) + "\n" + tr("robust.fix." + std::string(family));
}

// ---- layout ---------------------------------------------------------------------------------

std::size_t width_of(std::string_view text) {
    return std::size_t(std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

bool is_operator(const std::string& word) {
    return !word.empty() && word.size() <= 2 && word.find_first_not_of("-+=/*<>") == std::string::npos;
}

// The words of one line of text; a formula stays in one piece: an operator
// standing alone ("b² - 4ac") is joined to the words on both sides.
std::vector<std::string> units_of(const std::string& line) {
    std::vector<std::string> units;
    bool glue = false;
    for (std::size_t k = 0; k <= line.size();) {
        std::size_t end = line.find(' ', k);
        if (end == std::string::npos) end = line.size();
        const std::string word = line.substr(k, end - k);
        k = end + 1;
        if (word.empty()) continue;
        if ((is_operator(word) || glue) && !units.empty()) {
            units.back() += " " + word;
            glue = is_operator(word);
        } else {
            units.push_back(word);
        }
    }
    return units;
}

// Breaks every line of the text into lines of at most `width` characters,
// each starting with `indent`.
std::string wrapped(const std::string& text, const std::string& indent, std::size_t width = 92) {
    const std::size_t room = width > indent.size() + 20 ? width - indent.size() : 20;
    std::string out;
    for (std::size_t begin = 0; begin <= text.size();) {
        std::size_t stop = text.find('\n', begin);
        if (stop == std::string::npos) stop = text.size();
        std::string line;
        for (const std::string& unit : units_of(text.substr(begin, stop - begin))) {
            if (!line.empty() && width_of(line) + 1 + width_of(unit) > room) out += indent + line + "\n", line.clear();
            line += (line.empty() ? "" : " ") + unit;
        }
        out += indent + line + "\n";
        begin = stop + 1;
    }
    return out;
}

std::string painted(const std::string& text, bool good, bool colour) {
    if (!colour) return text;
    return (good ? "\033[32m" : "\033[33m") + text + "\033[0m";
}

std::string group_heading(const LessonGroup& g) {
    if (g.id == "scenes") return tr("robust.scenes_heading");
    const Exercise* e = find_exercise(g.exercises.front());
    return tr("ui.exercise_heading", {{"number", std::to_string(e->number)}, {"function", std::string(e->function)},
                                      {"file", std::string(e->file)}});
}

void print_group(std::FILE* out, const LessonGroup& g, bool colour) {
    std::fprintf(out, "\n%s\n", group_heading(g).c_str());
    if (g.state != LessonGroup::State::measured) {
        std::fprintf(out, "%s", wrapped(group_status(g), "  ").c_str());
        return;
    }
    if (has_message("robust.note." + g.id)) std::fprintf(out, "%s", wrapped(tr("robust.note." + g.id), "  ").c_str());
    const std::string ok = tr("robust.state.ok"), fragile = tr("robust.state.fragile");
    const std::size_t column = std::max(width_of(ok), width_of(fragile)) + 2;
    std::vector<std::string_view> families;  // of the fragile cases, each explained once
    for (const stress::CaseResult& c : g.cases) {
        const std::string& word = c.passed ? ok : fragile;
        const std::string pad(column - width_of(word), ' ');
        const std::string indent(2 + column, ' ');
        const std::string title = wrapped(case_title(c), indent);  // the word goes into its first indent
        std::fprintf(out, "  %s%s%s", painted(word, c.passed, colour).c_str(), pad.c_str(), title.c_str() + indent.size());
        std::fprintf(out, "%s", wrapped(figures_text(c), indent).c_str());
        const CaseInfo* info = find_info(c.name);
        if (!c.passed && info != nullptr && std::find(families.begin(), families.end(), info->family) == families.end())
            families.push_back(info->family);
    }
    for (std::string_view family : families) std::fprintf(out, "\n%s", wrapped(explanation(family), "  ").c_str());
}

std::string seconds_figure(double seconds) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", seconds);
    return text;
}

}  // namespace

bool has_lesson(std::string_view case_name) { return find_info(case_name) != nullptr; }

// The camera frame is the core's (core/camera.cpp): no student code is in it.
bool core_only_case(std::string_view case_name) { return case_name == "degenerate cameras"; }

std::string group_name(const LessonGroup& group) {
    if (group.id == "scenes") return tr("robust.group.scenes");
    return tr("robust.group.exercise", {{"number", std::to_string(group.exercises.front())}});
}

std::string case_title(const stress::CaseResult& c) {
    const CaseInfo* info = find_info(c.name);
    if (info == nullptr) return c.name;  // the self-tests make sure that this does not happen
    return tr("robust.case." + std::string(info->title), {{"from", std::string(info->from)}, {"to", std::string(info->to)}});
}

std::string case_lesson(const stress::CaseResult& c) {
    const CaseInfo* info = find_info(c.name);
    std::string text = tr(c.passed ? "robust.state.ok" : "robust.state.fragile") + ": " + figures_text(c);
    if (!c.passed && info != nullptr) text.append("\n").append(explanation(info->family));
    return text;
}

std::string group_status(const LessonGroup& g) {
    switch (g.state) {
        case LessonGroup::State::measured: return "";
        case LessonGroup::State::crashed:
        case LessonGroup::State::timed_out: return g.message;
        case LessonGroup::State::no_oracle: return tr("robust.no_oracle", {{"oracle", stress::oracle_type()}});
        case LessonGroup::State::not_ready: break;
    }
    auto says = [](int number, Readiness r, bool item) {
        const char* key = r == Readiness::not_implemented ? (item ? "robust.item.not_implemented" : "robust.not_implemented")
                          : r == Readiness::crashed       ? (item ? "robust.item.crashed" : "robust.unit_crash")
                                                          : (item ? "robust.item.failing" : "robust.not_passing");
        return tr(key, {{"number", std::to_string(number)}, {"function", std::string(find_exercise(number)->function)}});
    };
    if (g.id != "scenes") return says(g.not_ready.front().first, g.not_ready.front().second, false);
    std::string text = tr("robust.scenes_need");
    for (const auto& [number, r] : g.not_ready) text.append("\n").append(says(number, r, true));
    return text;
}

void print_lesson(std::FILE* out, const RobustnessReport& report, bool colour) {
    std::fprintf(out, "%s\n", tr("robust.heading").c_str());
    std::fprintf(out, "%s", wrapped(tr("robust.intro", {{"oracle", report.oracle}, {"trials", count(report.trials)},
                                                         {"seed", std::to_string(report.seed)},
                                                         {"seconds", seconds_figure(report.seconds)}}),
                                    "")
                                .c_str());
    int total = 0, fragile = 0;
    bool oracle_told = false;  // without the oracle no group runs: said once
    for (const LessonGroup& g : report.groups) {
        if (g.state == LessonGroup::State::no_oracle) {
            if (!std::exchange(oracle_told, true)) std::fprintf(out, "\n%s", wrapped(group_status(g), "").c_str());
            continue;
        }
        print_group(out, g, colour);
        total += int(g.cases.size()), fragile += g.fragile();
    }
    std::string summary;
    if (report.crashed()) summary = tr("robust.summary.crashed");
    else if (total == 0 && oracle_told) return;  // nothing could run here: said above
    else if (total == 0) summary = tr("robust.summary.none");
    else if (fragile == 0) summary = tr("robust.summary.robust", {{"total", std::to_string(total)}});
    else summary = tr("robust.summary.fragile", {{"fragile", std::to_string(fragile)}, {"total", std::to_string(total)}});
    std::fprintf(out, "\n%s", wrapped(summary, "").c_str());
}

}  // namespace rt::grader
