// Every sentence the grader prints comes from one catalogue (catalogue.cpp),
// in English and in (Swiss) German, keyed by exercise and check:
//
//   "ex02.head_on"         the title of a check
//   "ex02.hint.far_root"   a hint aimed at one likely mistake
//   "ui.verdict.passed"    the words of the report
//
// A text may contain placeholders like {got}; tr() fills them in.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace rt::grader {

enum class Language { en, de };

// German if LC_ALL, LC_MESSAGES or LANG (the first that is set) starts with "de".
Language language_from_environment();
// "en", "de" (also "de_CH.UTF-8" and the like); throws std::invalid_argument otherwise.
Language parse_language(std::string_view text);
std::string_view language_code(Language language);

void set_language(Language language);
Language current_language();

struct Placeholder {
    std::string_view name;
    std::string value;
};

// The message `key` in the current language with its placeholders filled
// in. An unknown key gives "[missing message: key]" (the self-tests make
// sure that no check uses one).
std::string tr(std::string_view key, std::initializer_list<Placeholder> values = {});
bool has_message(std::string_view key);

struct CatalogueEntry {
    std::string_view key;
    std::string_view en;
    std::string_view de;
};
const std::vector<CatalogueEntry>& catalogue();

// More entries, from a file of checks that the catalogue does not know (a
// package's extra checks, grader/checks/extra/): a static object there
// registers its words before main. The entries' texts must outlive the program
// (string literals).
struct MessageRegistration {
    explicit MessageRegistration(std::initializer_list<CatalogueEntry> entries);
};

// "1204" -> "1 204": long numbers in messages are easier to read in groups.
std::string group_digits(long long number);

}  // namespace rt::grader
