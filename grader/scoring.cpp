#include "grader/scoring.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace rt::grader {

namespace {

// Shares `parts` among the counted checks of one kind (unit or image):
// equal shares, the remainder one part each to the first checks.
void share(const ExerciseResult& e, bool images, int parts, std::vector<CheckScore>& scores) {
    int counted = 0;
    for (const CheckResult& c : e.checks)
        if (c.image == images && c.counted) ++counted;
    if (counted == 0) return;
    int index = 0, k = 0;
    for (const CheckResult& c : e.checks) {
        if (c.image == images && c.counted) {
            scores[std::size_t(index)].max = parts / counted + (k < parts % counted ? 1 : 0);
            ++k;
        }
        ++index;
    }
}

int counted(const ExerciseResult& e, bool images) {
    int n = 0;
    for (const CheckResult& c : e.checks)
        if (c.image == images && c.counted) ++n;
    return n;
}

}  // namespace

std::vector<CheckScore> score_checks(const ExerciseResult& e) {
    std::vector<CheckScore> scores(e.checks.size());
    const ExercisePoints chosen = points_policy().of(e.exercise->number);
    if (!chosen.counts) return scores;  // reported, worth 0 of 0
    const int all = int(std::lround(chosen.points * point_parts));
    const int units = counted(e, false), images = counted(e, true);
    // 6 and 4 points (or the teacher's split); what cannot be judged yet
    // leaves its share to the rest.
    const int image_parts = units == 0 ? all : images == 0 ? 0 : int(std::lround(chosen.pictures * point_parts));
    share(e, false, all - image_parts, scores);
    share(e, true, image_parts, scores);
    for (std::size_t k = 0; k < scores.size(); ++k)
        if (e.checks[k].outcome == Outcome::passed && !e.not_implemented) scores[k].earned = scores[k].max;
    return scores;
}

double points(int parts) { return double(parts) / point_parts; }

namespace {
PointsPolicy policy_in_force;
}

ExercisePoints PointsPolicy::of(int exercise) const {
    const auto found = exercises.find(exercise);
    if (found != exercises.end()) return found->second;
    ExercisePoints defaults;
    if (const Exercise* e = find_exercise(exercise)) defaults.counts = e->counts_by_default;
    return defaults;
}

const PointsPolicy& points_policy() { return policy_in_force; }
void set_points_policy(const PointsPolicy& policy) { policy_in_force = policy; }

PointsPolicy read_points(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read the points file " + path);
    auto bad = [&](const std::string& what) { return std::runtime_error(path + ": " + what); };
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw bad(std::string("not valid JSON (") + e.what() + ")");
    }
    if (!j.is_object()) throw bad("the file must hold one JSON object");
    for (const auto& [key, value] : j.items())
        if (key != "_comment" && key != "exercises" && key != "seed" && key != "visibility")
            throw bad("unknown entry \"" + key + "\" (known: exercises, seed, visibility)");
    PointsPolicy policy;
    // Points must be multiples of 1/64 (exact in binary): halves and quarters are.
    auto amount = [&](const nlohmann::json& v, const std::string& where) {
        if (!v.is_number() || v.get<double>() < 0.0 || v.get<double>() > 1000.0) throw bad(where + " must be a number from 0 to 1000");
        const double x = v.get<double>();
        if (std::fabs(x * point_parts - std::round(x * point_parts)) > 1e-9) throw bad(where + " must be a multiple of 1/64");
        return x;
    };
    if (j.contains("exercises")) {
        if (!j["exercises"].is_object()) throw bad("\"exercises\" must be an object: {\"2\": {\"points\": 10, \"pictures\": 4}, ...}");
        for (const auto& [key, value] : j["exercises"].items()) {
            int n = 0;
            try {
                n = std::stoi(key);
            } catch (const std::exception&) {
            }
            if (find_exercise(n) == nullptr)
                throw bad("\"" + key + "\" is not a code exercise (" + code_exercise_list() + ")");
            ExercisePoints e;
            if (value.contains("points")) e.points = amount(value["points"], "exercise " + key + ": points");
            if (value.contains("pictures")) e.pictures = amount(value["pictures"], "exercise " + key + ": pictures");
            if (e.pictures > e.points) throw bad("exercise " + key + ": pictures may not be more than points");
            if (value.contains("counts")) {
                if (!value["counts"].is_boolean()) throw bad("exercise " + key + ": counts must be true or false");
                e.counts = value["counts"].get<bool>();
            }
            policy.exercises[n] = e;
        }
    }
    if (j.contains("seed") && !j["seed"].is_null()) {
        if (!j["seed"].is_number_unsigned() || j["seed"].get<std::uint64_t>() > 4294967295ULL) throw bad("seed must be a whole number from 0 to 4294967295, or null");
        policy.seed = j["seed"].get<std::uint64_t>();
    }
    static const std::set<std::string> visibilities = {"visible", "hidden", "after_due_date", "after_published"};
    auto visibility = [&](const char* key, std::string& into) {
        if (!j.contains("visibility") || !j["visibility"].contains(key)) return;
        const auto& v = j["visibility"][key];
        if (!v.is_string() || !visibilities.count(v.get<std::string>()))
            throw bad(std::string("visibility.") + key + " must be visible, hidden, after_due_date or after_published");
        into = v.get<std::string>();
    };
    visibility("checks", policy.checks_visibility);
    visibility("pictures", policy.pictures_visibility);
    visibility("extra", policy.extra_visibility);
    return policy;
}

double exercise_points(const ExerciseResult& e) {
    int earned = 0;
    for (const CheckScore& s : score_checks(e)) earned += s.earned;
    return points(earned);
}

double total_points(const GradingReport& report) {
    int earned = 0;
    for (const ExerciseResult& e : report.exercises)
        for (const CheckScore& s : score_checks(e)) earned += s.earned;
    return points(earned);
}

double max_points(const GradingReport& report) {
    int max = 0;
    for (const ExerciseResult& e : report.exercises)
        for (const CheckScore& s : score_checks(e)) max += s.max;
    return points(max);
}

}  // namespace rt::grader
