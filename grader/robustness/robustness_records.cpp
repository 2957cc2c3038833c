#include "grader/robustness/robustness_records.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace rt::grader {

namespace {

std::string figure(double x) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}

}  // namespace

Record encode_case(const stress::CaseResult& c) {
    Record r = {"case", c.name, "passed=" + std::string(c.passed ? "1" : "0")};
    auto add = [&](const char* key, double value) { r.push_back(std::string(key) + "=" + figure(value)); };
    add("trials", double(c.trials)), add("skipped", double(c.skipped)), add("hits", double(c.hits));
    add("misclassified", double(c.misclassified)), add("misclassified_outside", double(c.misclassified_outside));
    add("ulp_max", c.ulp_max), add("ulp_median", c.ulp_median), add("ulp_p99", c.ulp_p99);
    add("ulp_max_clear", c.ulp_max_clear);
    add("wrong_normals", double(c.wrong_normals)), add("wrong_normals_outside", double(c.wrong_normals_outside));
    add("nan_results", double(c.nan_results));
    add("lit", double(c.lit)), add("false_shadows", double(c.false_shadows));
    add("shadowed", double(c.shadowed)), add("false_lights", double(c.false_lights));
    add("spawned", double(c.spawned)), add("reintersections", double(c.reintersections));
    add("bad_frames", double(c.bad_frames)), add("slowdown", c.slowdown);
    return r;
}

stress::CaseResult decode_case(const Record& r) {
    stress::CaseResult c;
    c.name = r.size() > 1 ? r[1] : "";
    std::map<std::string, double> values;
    for (std::size_t k = 2; k < r.size(); ++k) {
        const std::size_t eq = r[k].find('=');
        if (eq != std::string::npos) values[r[k].substr(0, eq)] = std::strtod(r[k].c_str() + eq + 1, nullptr);
    }
    auto count = [&](const char* key) { return values.count(key) ? (long long)values[key] : -1LL; };
    auto real = [&](const char* key) { return values.count(key) ? values[key] : -1.0; };
    c.passed = count("passed") == 1;
    c.trials = count("trials"), c.skipped = count("skipped"), c.hits = count("hits");
    c.misclassified = count("misclassified"), c.misclassified_outside = count("misclassified_outside");
    c.ulp_max = real("ulp_max"), c.ulp_median = real("ulp_median"), c.ulp_p99 = real("ulp_p99");
    c.ulp_max_clear = real("ulp_max_clear");
    c.wrong_normals = count("wrong_normals"), c.wrong_normals_outside = count("wrong_normals_outside");
    c.nan_results = std::max(0LL, count("nan_results"));
    c.lit = count("lit"), c.false_shadows = count("false_shadows");
    c.shadowed = count("shadowed"), c.false_lights = count("false_lights");
    c.spawned = count("spawned"), c.reintersections = count("reintersections");
    c.bad_frames = count("bad_frames"), c.slowdown = real("slowdown");
    return c;
}

}  // namespace rt::grader
