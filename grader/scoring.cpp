#include "grader/scoring.h"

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
    const int all = points_per_exercise * point_parts;
    const int units = counted(e, false), images = counted(e, true);
    // 6 and 4 points; what cannot be judged yet leaves its share to the rest.
    const int image_parts = units == 0 ? all : images == 0 ? 0 : 4 * point_parts;
    share(e, false, all - image_parts, scores);
    share(e, true, image_parts, scores);
    for (std::size_t k = 0; k < scores.size(); ++k)
        if (e.checks[k].outcome == Outcome::passed && !e.not_implemented) scores[k].earned = scores[k].max;
    return scores;
}

double points(int parts) { return double(parts) / point_parts; }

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
