#include "nami/dictionary/Token.hpp"

#include <cctype>
#include <cstdlib>

namespace nami {

bool Token::isNumber() const {
    if (kind != Kind::Word || text.empty()) return false;
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size();
}

const std::string& Token::fileName() const {
    static const std::string none;
    return file ? *file : none;
}

bool isPlainWord(const std::string& text) {
    if (text.empty() || text.rfind("${", 0) == 0) return false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == '{' ||
            c == '}' || c == '[' || c == ']' || c == ';' || c == '"')
            return false;
        if (c == '/' && i + 1 < text.size() && (text[i + 1] == '/' || text[i + 1] == '*'))
            return false;
    }
    return true;
}

std::string quotedString(const std::string& text) {
    std::string s = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') s += '\\';
        s += c;
    }
    return s + '"';
}

std::string Token::spelling() const {
    if (kind == Kind::Punct) return text;
    if (kind == Kind::Word && isPlainWord(text)) return text;
    // A macro that kept blanks from ${...}, or a string: written so it reads back.
    if (kind == Kind::Word && text.size() > 1 && text[0] == '$' &&
        text.find_first_of("}\n") == std::string::npos)
        return "${" + text.substr(1) + "}";
    return quotedString(text);
}

} // namespace nami
