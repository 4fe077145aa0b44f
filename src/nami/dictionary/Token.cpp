#include "nami/dictionary/Token.hpp"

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

std::string Token::spelling() const {
    if (kind != Kind::String) return text;
    // Quoted as the lexer reads it back: a backslash escapes the next character.
    std::string s = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') s += '\\';
        s += c;
    }
    return s + '"';
}

} // namespace nami
