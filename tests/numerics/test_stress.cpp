// The stress suite of grader/robustness/stress on few trials (seconds): the reference
// passes every case, and the tutorial's formulas fail where the issue says
// they fail (so the cases can fail at all). The bench runs 1e6 trials each.
#include <doctest/doctest.h>

#include <iostream>
#include <string>

#include "grader/robustness/stress/compared_kernels.h"
#include "grader/robustness/stress/stress.h"

namespace {

const rt::stress::CaseResult* find(const rt::stress::Report& report, const std::string& name) {
    for (const rt::stress::CaseResult& c : report.cases)
        if (c.name == name) return &c;
    return nullptr;
}

rt::stress::Options few() {
    rt::stress::Options options;
    options.trials = 3000;
    options.seed = 7;
    return options;
}

}  // namespace

TEST_SUITE("numerics: stress") {
    TEST_CASE("the oracle is wider than double here") {
        INFO("oracle type: " << std::string(rt::stress::oracle_type()));
        REQUIRE(rt::stress::oracle_available());
    }

    TEST_CASE("the reference's intersections pass every kernel case") {
        const rt::stress::Report report = rt::stress::run_kernel_cases(rt::stress::linked_kernels("reference"), few());
        REQUIRE(report.cases.size() >= 10);
        for (const rt::stress::CaseResult& c : report.cases) {
            INFO(rt::stress::explain({report.kernels, report.seed, {c}}));
            CHECK(c.passed);
            CHECK(c.nan_results == 0);
        }
    }

    TEST_CASE("the reference's shading passes every scene case") {
        const rt::stress::Report report = rt::stress::run_scene_cases("reference", few());
        REQUIRE(report.cases.size() >= 8);
        for (const rt::stress::CaseResult& c : report.cases) {
            INFO(rt::stress::explain({report.kernels, report.seed, {c}}));
            CHECK(c.nan_results == 0);
            CHECK(c.passed);
        }
    }

    TEST_CASE("the tutorial's formulas fail where the issue says, and the report says why") {
        const rt::stress::Report naive = rt::stress::run_kernel_cases(rt::stress::naive_kernels(53), few());
        for (const std::string name : {"sphere far 1e9", "sphere ground", "plane far", "nan and inf"}) {
            CAPTURE(name);
            const rt::stress::CaseResult* c = find(naive, name);
            REQUIRE(c != nullptr);
            CHECK_FALSE(c->passed);
            CHECK(!c->why.empty());
        }
        CHECK(find(naive, "sphere far 1e9")->misclassified * 10 > find(naive, "sphere far 1e9")->trials);
        // ... while in ordinary situations the tutorial's formula is fine.
        CHECK(find(naive, "box in face plane")->passed);
        const std::string text = rt::stress::explain(naive);
        CHECK(text.find("FAIL  sphere far 1e9") != std::string::npos);
        CHECK(text.find("Ray Tracing Gems") != std::string::npos);
    }

    TEST_CASE("float kernels: the robust formula classifies far spheres better than the naive one") {
        const rt::stress::Report naive = rt::stress::run_kernel_cases(rt::stress::naive_kernels(24), few());
        const rt::stress::Report robust = rt::stress::run_kernel_cases(rt::stress::robust_kernels(24), few());
        CHECK(find(robust, "sphere far 1e3")->misclassified == 0);
        CHECK(find(naive, "sphere far 1e3")->misclassified > 0);
    }
}
