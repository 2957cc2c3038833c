// The table of exercises and scenes agrees with SPEC.md and with itself.
#include <doctest/doctest.h>

#include <algorithm>

#include "core/scene_registry.h"
#include "grader/exercises.h"

using namespace rt::grader;

TEST_SUITE("exercises") {
    TEST_CASE("exercise numbers in every spelling") {
        CHECK(parse_exercise("2") == 2);
        CHECK(parse_exercise("02") == 2);
        CHECK(parse_exercise("ex02") == 2);
        CHECK(parse_exercise("EX2") == 2);
        CHECK(parse_exercise("ex10") == 10);
        CHECK(parse_exercise("") == 0);
        CHECK(parse_exercise("ex") == 0);
        CHECK(parse_exercise("2a") == 0);
        CHECK(parse_exercise("-2") == 0);
        CHECK(find_exercise(3) == nullptr);
    }

    TEST_CASE("the scenes of SPEC.md's table") {
        CHECK(find_exercise(2)->scenes == std::vector<std::string_view>{"example1"});
        CHECK(find_exercise(4)->scenes == std::vector<std::string_view>{"example2"});
        CHECK(find_exercise(5)->scenes == std::vector<std::string_view>{"example2"});
        CHECK(find_exercise(7)->scenes == std::vector<std::string_view>{"example3"});
        CHECK(find_exercise(8)->scenes == std::vector<std::string_view>{"example4"});
        CHECK(find_exercise(9)->scenes == std::vector<std::string_view>{"example5", "main"});
        CHECK(find_exercise(10)->scenes == std::vector<std::string_view>{"example5", "main"});
    }

    TEST_CASE("every graded scene exists, needs what it shows, and runs what it needs") {
        for (const GradedScene& s : graded_scenes()) {
            CAPTURE(s.name);
            CHECK(rt::find_scene(std::string(s.name)) != nullptr);
            for (int n : s.needs) CHECK(std::find(s.runs.begin(), s.runs.end(), n) != s.runs.end());
            for (int n : s.runs) CHECK(find_exercise(n) != nullptr);
        }
        for (const Exercise& e : exercises())
            for (std::string_view scene : e.scenes) {
                const GradedScene* s = find_graded_scene(scene);
                REQUIRE(s != nullptr);
                CHECK(std::find(s->needs.begin(), s->needs.end(), e.number) != s->needs.end());
            }
    }
}
