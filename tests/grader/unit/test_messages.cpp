// The message catalogue: complete in both languages, the same placeholders
// in both, Swiss spelling, and every key the grader's code names exists.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "grader/children/child.h"
#include "grader/exercises.h"
#include "grader/messages/messages.h"

using namespace rt::grader;

namespace {

std::set<std::string> placeholders(std::string_view text) {
    std::set<std::string> names;
    const std::string s(text);
    const std::regex pattern(R"(\{([a-z_]+)\})");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), pattern); it != std::sregex_iterator(); ++it)
        names.insert((*it)[1]);
    return names;
}

}  // namespace

TEST_SUITE("messages") {
    TEST_CASE("every entry has both languages and the same placeholders") {
        std::set<std::string_view> keys;
        for (const CatalogueEntry& e : catalogue()) {
            CAPTURE(e.key);
            CHECK(keys.insert(e.key).second);  // no key twice
            if (e.key == "common.hint.none") continue;
            CHECK(!e.en.empty());
            CHECK(!e.de.empty());
            CHECK(placeholders(e.en) == placeholders(e.de));
        }
    }

    TEST_CASE("Swiss German: ss, never the sharp s") {
        for (const CatalogueEntry& e : catalogue()) {
            CAPTURE(e.key);
            CHECK(std::string(e.de).find("\xc3\x9f") == std::string::npos);
        }
    }

    TEST_CASE("every key named in the grader's code exists") {
        const std::regex key(R"re("((ex[0-9][0-9]|common|ui|ref|teacher|robust)\.[A-Za-z0-9_.]*[A-Za-z0-9_])")re");
        int seen = 0;
        for (const auto& entry : std::filesystem::recursive_directory_iterator(RT_GRADER_SOURCE_DIR)) {
            if (entry.path().extension() != ".cpp" || entry.path().filename() == "catalogue.cpp") continue;
            std::ifstream in(entry.path());
            std::stringstream text;
            text << in.rdbuf();
            const std::string s = text.str();
            for (auto it = std::sregex_iterator(s.begin(), s.end(), key); it != std::sregex_iterator(); ++it) {
                const std::string name = (*it)[1];
                if (name == "ex02.image.") continue;
                CAPTURE(entry.path().string());
                CAPTURE(name);
                CHECK(has_message(name));
                ++seen;
            }
        }
        CHECK(seen > 100);
    }

    TEST_CASE("every check and every exercise has a title") {
        for (const Exercise& e : exercises()) {
            CHECK(has_message(std::string(e.id) + ".title"));
            const auto checks = list_checks(std::string(e.id));
            CHECK(checks.size() >= 4);
            CHECK(checks.front() == std::string(e.id) + ".implemented");
            for (const std::string& name : checks) {
                CAPTURE(name);
                CHECK(has_message(name));
            }
        }
    }

    TEST_CASE("placeholders are filled in, the language switches") {
        set_language(Language::de);
        CHECK(tr("ui.needs_one", {{"list", "9"}}) == "braucht zuerst Aufgabe 9");
        set_language(Language::en);
        CHECK(tr("ui.needs_one", {{"list", "9"}}) == "needs exercise 9 first");
        CHECK(tr("no.such.key") == "[missing message: no.such.key]");
    }

    TEST_CASE("languages from the command line and the environment") {
        CHECK(parse_language("de") == Language::de);
        CHECK(parse_language("de_CH.UTF-8") == Language::de);
        CHECK(parse_language("en") == Language::en);
        CHECK_THROWS_AS(parse_language("fr"), std::invalid_argument);
        CHECK_THROWS_AS(parse_language("denglish"), std::invalid_argument);
    }

    TEST_CASE("long numbers are grouped") {
        CHECK(group_digits(0) == "0");
        CHECK(group_digits(999) == "999");
        CHECK(group_digits(1204) == "1 204");
        CHECK(group_digits(1234567) == "1 234 567");
        CHECK(group_digits(-3318) == "-3 318");
    }
}
