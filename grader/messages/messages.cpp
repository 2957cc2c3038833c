#include "grader/messages/messages.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <unordered_map>

namespace rt::grader {

namespace {

Language language_in_force = Language::en;

bool starts_with_de(std::string_view text) {
    return text.size() >= 2 && (text[0] == 'd' || text[0] == 'D') && (text[1] == 'e' || text[1] == 'E') &&
           (text.size() == 2 || text[2] == '_' || text[2] == '-' || text[2] == '.');
}

std::vector<CatalogueEntry>& registered() {
    static std::vector<CatalogueEntry> entries;
    return entries;
}

const std::unordered_map<std::string_view, const CatalogueEntry*>& index() {
    static const auto map = [] {
        std::unordered_map<std::string_view, const CatalogueEntry*> m;
        for (const CatalogueEntry& entry : catalogue()) m.emplace(entry.key, &entry);
        for (const CatalogueEntry& entry : registered()) m.emplace(entry.key, &entry);
        return m;
    }();
    return map;
}

}  // namespace

MessageRegistration::MessageRegistration(std::initializer_list<CatalogueEntry> entries) {
    registered().insert(registered().end(), entries.begin(), entries.end());
}

Language language_from_environment() {
    for (const char* name : {"LC_ALL", "LC_MESSAGES", "LANG"}) {
        const char* value = std::getenv(name);
        if (value != nullptr && value[0] != '\0') return starts_with_de(value) ? Language::de : Language::en;
    }
    return Language::en;
}

Language parse_language(std::string_view text) {
    if (starts_with_de(text)) return Language::de;
    if (text.size() >= 2 && (text[0] == 'e' || text[0] == 'E') && (text[1] == 'n' || text[1] == 'N') &&
        (text.size() == 2 || text[2] == '_' || text[2] == '-' || text[2] == '.'))
        return Language::en;
    throw std::invalid_argument("--lang expects 'en' or 'de', got '" + std::string(text) + "'");
}

std::string_view language_code(Language language) { return language == Language::de ? "de" : "en"; }

void set_language(Language language) { language_in_force = language; }
Language current_language() { return language_in_force; }

bool has_message(std::string_view key) { return index().count(key) != 0; }

std::string tr(std::string_view key, std::initializer_list<Placeholder> values) {
    const auto found = index().find(key);
    if (found == index().end()) return "[missing message: " + std::string(key) + "]";
    const std::string_view text = language_in_force == Language::de ? found->second->de : found->second->en;
    std::string result;
    for (std::size_t k = 0; k < text.size(); ++k) {
        if (text[k] == '{') {
            const std::size_t close = text.find('}', k);
            if (close != std::string_view::npos) {
                const std::string_view name = text.substr(k + 1, close - k - 1);
                const auto value = std::find_if(values.begin(), values.end(),
                                                [&](const Placeholder& p) { return p.name == name; });
                if (value != values.end()) {
                    result += value->value;
                    k = close;
                    continue;
                }
            }
        }
        result += text[k];
    }
    return result;
}

std::string group_digits(long long number) {
    const std::string digits = std::to_string(number < 0 ? -number : number);
    std::string grouped = number < 0 ? "-" : "";
    for (std::size_t k = 0; k < digits.size(); ++k) {
        if (k > 0 && (digits.size() - k) % 3 == 0) grouped += ' ';
        grouped += digits[k];
    }
    return grouped;
}

}  // namespace rt::grader
