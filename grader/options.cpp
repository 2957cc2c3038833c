#include "grader/options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "grader/exercises.h"

namespace rt::grader {

namespace {

[[noreturn]] void bad(std::string_view key, std::initializer_list<Placeholder> values) {
    throw std::invalid_argument(tr(key, values));
}

double parse_seconds(const std::string& option, const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value) || value <= 0.0 || value > 3600.0)
        bad("ui.error.bad_seconds", {{"option", option}, {"value", text}});
    return value;
}

long long parse_count(const std::string& option, const std::string& text, long long high) {
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || value < 0 || value > high)
        bad("ui.error.bad_count", {{"option", option}, {"value", text}, {"high", std::to_string(high)}});
    return value;
}

std::vector<std::string> split_commas(const std::string& text) {
    std::vector<std::string> parts(1);
    for (char c : text) {
        if (c == ',') parts.emplace_back();
        else parts.back() += c;
    }
    return parts;
}

void add_exercise(Options& o, const std::string& text) {
    const int number = parse_exercise(text);
    if (find_exercise(number) != nullptr) {
        for (int n : o.exercises)
            if (n == number) return;
        o.exercises.push_back(number);
        return;
    }
    for (int theory : theory_exercises())
        if (theory == number) bad("ui.error.theory", {{"number", std::to_string(number)}, {"list", code_exercise_list()}});
    bad("ui.error.unknown_exercise", {{"text", text}, {"list", code_exercise_list()}});
}

}  // namespace

std::optional<Language> language_option(int argc, char** argv) {
    for (int k = 1; k + 1 < argc; ++k)
        if (std::string(argv[k]) == "--lang") {
            try {
                return parse_language(argv[k + 1]);
            } catch (const std::invalid_argument&) {
                return std::nullopt;  // parse_options reports it
            }
        }
    return std::nullopt;
}

Options parse_options(int argc, char** argv, bool teacher) {
    Options o;
    const std::vector<std::string> args(argv + 1, argv + argc);
    for (std::size_t k = 0; k < args.size(); ++k) {
        const std::string& a = args[k];
        auto value = [&]() -> const std::string& {
            if (k + 1 >= args.size()) bad("ui.error.needs_value", {{"option", a}});
            return args[++k];
        };
        if (a == "-h" || a == "--help") o.help = true;
        else if (a == "--version") o.version = true;
        else if (a == "--open") o.open = true;
        else if (a == "--list") o.list = true;
        else if (a == "-v" || a == "--verbose") o.verbose = true;
        else if (a == "--robustness") o.robustness = true;
        else if (a == "--json") o.json = value();
        else if (a == "--junit") o.junit = value();
        else if (a == "-o" || a == "--output") o.output = value();
        else if (a == "--references") o.references = value();
        else if (a == "--worker") o.worker = value();
        else if (a == "--points") o.points = value();
        else if (a == "--timeout") o.timeout_seconds = parse_seconds(a, value());
        else if (a == "--memory") o.memory_mb = parse_count(a, value(), 1 << 20);
        else if (a == "--seed") o.seed = std::uint64_t(parse_count(a, value(), 4294967295LL));
        else if (a == "--lang") {
            const std::string& text = value();
            try {
                o.language = parse_language(text);
            } catch (const std::invalid_argument&) {
                bad("ui.error.bad_language", {{"value", text}});
            }
        } else if (a == "--regenerate" && teacher) o.regenerate = true;
        else if (a == "--internal-child" && k + 2 < args.size()) {
            o.child_kind = args[++k];
            o.child_target = args[++k];
        } else if (a == "--result") o.result = value();
        else if (a == "--only") o.only = split_commas(value());
        else if (!a.empty() && a[0] == '-') bad("ui.error.unknown_option", {{"option", a}});
        else add_exercise(o, a);
    }
    if (o.output.empty()) bad("ui.error.needs_value", {{"option", "--output"}});
    return o;
}

}  // namespace rt::grader
