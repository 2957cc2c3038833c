// The stress suite's reports: text for people and CSV for the bench.
#include <ostream>
#include <sstream>

#include "grader/robustness/stress/stress.h"
#include "grader/robustness/stress/wide.h"

namespace rt::stress {

bool Report::all_passed() const {
    for (const CaseResult& c : cases)
        if (!c.passed) return false;
    return true;
}

const char* oracle_type() { return wide_name; }
bool oracle_available() { return oracle_is_wider; }

namespace {

// "3 of 20000 (0.015 %)"
std::string share(long long part, long long whole) {
    std::ostringstream s;
    s << part << " of " << whole;
    if (whole > 0 && part > 0) s << " (" << 100.0 * double(part) / double(whole) << " %)";
    return s.str();
}

}  // namespace

std::string explain(const Report& report) {
    std::ostringstream out;
    out.precision(3);
    if (report.cases.empty()) {
        out << "stress suite: no case ran (the oracle needs a type wider than double; here it is " << oracle_type() << ")\n";
        return out.str();
    }
    out << "Numerical stress cases for " << report.kernels << " (seed " << report.seed << ", oracle " << oracle_type() << ")\n";
    for (const CaseResult& c : report.cases) {
        out << (c.passed ? "  ok    " : "  FAIL  ") << c.name << ": " << c.what << "\n        ";
        if (c.misclassified >= 0) {
            out << "misclassified " << share(c.misclassified, c.trials);
            if (c.misclassified_outside != c.misclassified) out << ", beyond rounding " << c.misclassified_outside;
            out << "; ";
        }
        if (c.ulp_max >= 0)
            out << "t error in ulps: median " << c.ulp_median << ", 99 % " << c.ulp_p99 << ", largest " << c.ulp_max
                << " (at incidence >= 0.1: " << c.ulp_max_clear << "); ";
        if (c.wrong_normals >= 0)
            out << "wrong box faces " << c.wrong_normals << " (where p decides: " << c.wrong_normals_outside << "); ";
        if (c.lit >= 0) out << "false shadows " << share(c.false_shadows, c.lit) << "; ";
        if (c.shadowed >= 0) out << "false light " << share(c.false_lights, c.shadowed) << "; ";
        if (c.spawned >= 0) out << "re-intersections " << share(c.reintersections, c.spawned) << "; ";
        if (c.slowdown >= 0) out << "time x" << c.slowdown << " of ordinary rays; ";
        if (c.bad_frames >= 0) out << "camera frames not orthonormal " << share(c.bad_frames, c.trials) << "; ";
        out << "NaN " << c.nan_results << "\n        criterion: " << c.criterion << "\n";
        if (!c.passed) out << "        why: " << c.why << "\n";
    }
    return out.str();
}

void write_csv_header(std::ostream& out) {
    out << "machine,kernels,case,trials,skipped,oracle_hits,misclassified,misclassified_beyond_rounding,"
           "ulp_median,ulp_p99,ulp_max,ulp_max_incidence_ge_0.1,wrong_box_faces,wrong_box_faces_decidable,"
           "nan_results,lit,false_shadows,shadowed,false_lights,spawned,reintersections,bad_camera_frames,ns_per_test,"
           "nan_slowdown,passed\n";
}

void write_csv(std::ostream& out, const Report& report, const std::string& machine_tag) {
    for (const CaseResult& c : report.cases) {
        out << machine_tag << ',' << report.kernels << ",\"" << c.name << "\"," << c.trials << ',' << c.skipped << ','
            << c.hits << ',' << c.misclassified << ',' << c.misclassified_outside << ',' << c.ulp_median << ','
            << c.ulp_p99 << ',' << c.ulp_max << ',' << c.ulp_max_clear << ',' << c.wrong_normals << ','
            << c.wrong_normals_outside << ',' << c.nan_results << ',' << c.lit << ',' << c.false_shadows << ','
            << c.shadowed << ',' << c.false_lights << ',' << c.spawned << ',' << c.reintersections << ','
            << c.bad_frames << ',' << c.ns_per_test << ',' << c.slowdown << ',' << (c.passed ? "yes" : "no") << '\n';
    }
}

}  // namespace rt::stress
