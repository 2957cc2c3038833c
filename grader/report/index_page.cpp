#include "grader/report/index_page.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "grader/messages/messages.h"
#include "grader/report/utf8.h"
#include "grader/scoring.h"

#ifndef RT_VERSION
#define RT_VERSION "?"
#endif

namespace fs = std::filesystem;

namespace rt::grader {

namespace {

std::string html(const std::string& text) {
    std::string out;
    for (char c : valid_utf8(text)) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

const char* style = R"(
body { font-family: system-ui, sans-serif; margin: 1.5em; color: #222; max-width: 1100px; }
h2 { margin-top: 1.6em; border-bottom: 2px solid #ccc; }
.passed { color: #17702a; } .failed { color: #b3261e; } .waiting { color: #8a5a00; }
.check { margin: 0.6em 0 0.6em 1em; } .message { white-space: pre-wrap; font-family: ui-monospace, monospace;
  font-size: 0.85em; background: #f4f4f4; padding: 0.5em; }
.strip { margin: 0.8em 0; } .labels { display: flex; gap: 4px; } .labels span { width: 320px; text-align: center;
  font-size: 0.85em; color: #555; } .strip img { image-rendering: pixelated; border: 1px solid #999; }
.scale { display: flex; align-items: center; gap: 0.5em; font-size: 0.8em; color: #555; margin-top: 0.3em; }
.scale .bar { width: 320px; height: 12px; border: 1px solid #999;
  background: linear-gradient(to right, rgb(40,40,160), rgb(160,40,200), rgb(230,30,30), rgb(255,220,0), rgb(255,255,255)); }
table { border-collapse: collapse; } td, th { border: 1px solid #bbb; padding: 0.2em 0.6em; }
)";

std::string verdict_class(const ExerciseResult& e) {
    if (e.passed()) return "passed";
    for (const CheckResult& c : e.checks)
        if (c.outcome != Outcome::passed && c.outcome != Outcome::blocked) return "failed";
    return "waiting";
}

void picture(std::ostream& out, const CheckResult& c, const std::string& folder) {
    if (c.pictures.size() < 3) return;
    const std::string strip = fs::path(c.pictures[2]).filename().string();
    if (!fs::exists(fs::path(folder) / strip)) return;
    out << "<div class=\"strip\"><div class=\"labels\"><span>" << html(tr("ui.page.yours")) << "</span><span>"
        << html(tr("ui.page.reference")) << "</span><span>" << html(tr("ui.page.difference")) << "</span></div>"
        << "<img src=\"" << html(strip) << "\" alt=\"" << html(c.title) << "\">"
        << "<div class=\"scale\"><span>" << html(tr("ui.page.scale")) << "</span><span>1</span><span class=\"bar\"></span>"
        << "<span>255</span></div></div>\n";
}

}  // namespace

std::string write_index_page(const std::string& folder, const GradingReport& report) {
    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html lang=\"" << language_code(current_language()) << "\"><head><meta charset=\"utf-8\">"
        << "<title>" << html(tr("ui.page.title")) << "</title><style>" << style << "</style></head><body>\n"
        << "<h1>" << html(tr("ui.page.title")) << "</h1>\n<p>"
        << html(report.all_passed() ? tr("ui.summary.all_passed") : tr("ui.summary.not_all")) << " "
        << html(tr("ui.seed", {{"seed", std::to_string(report.seed)}})) << "</p>\n<p>"
        << html(tr("ui.page.size")) << " (grader " << RT_VERSION << ")</p>\n<table><tr><th>" << html(tr("ui.column.exercise")) << "</th><th>"
        << html(tr("ui.page.points")) << "</th></tr>\n";
    for (const ExerciseResult& e : report.exercises)
        out << "<tr><td><a href=\"#ex" << e.exercise->number << "\">" << e.exercise->number << " "
            << html(std::string(e.exercise->function)) << "</a></td><td class=\"" << verdict_class(e) << "\">"
            << exercise_points(e) << "</td></tr>\n";
    out << "</table>\n";
    for (const ExerciseResult& e : report.exercises) {
        out << "<h2 id=\"ex" << e.exercise->number << "\" class=\"" << verdict_class(e) << "\">"
            << html(tr("ui.exercise_heading", {{"number", std::to_string(e.exercise->number)},
                                                {"function", std::string(e.exercise->function)},
                                                {"file", std::string(e.exercise->file)}}))
            << "</h2>\n";
        for (const CheckResult& c : e.checks) {
            const std::string state = c.outcome == Outcome::passed ? "passed" : c.outcome == Outcome::blocked ? "waiting" : "failed";
            out << "<div class=\"check\"><b class=\"" << state << "\">" << html(c.title) << ": "
                << html(tr("ui.page." + state)) << "</b>";
            if (c.outcome != Outcome::passed && !c.message.empty())
                out << "<div class=\"message\">" << html(c.message + c.printed) << "</div>";
            if (c.image) picture(out, c, folder);
            out << "</div>\n";
        }
    }
    out << "</body></html>\n";
    const fs::path path = fs::path(folder) / "index.html";
    const fs::path temporary = fs::path(folder) / "index.html.tmp";
    {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        file << out.str();
        if (!file) throw std::runtime_error("cannot write " + path.string());
    }
    fs::rename(temporary, path);
    return path.string();
}

}  // namespace rt::grader
