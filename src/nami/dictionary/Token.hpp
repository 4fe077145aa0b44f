#pragma once
// Token: one lexical item of an OpenFOAM-format dictionary, with where it came from.
#include <memory>
#include <string>

namespace nami {

struct Token {
    enum class Kind { Word, String, Punct };
    Kind kind = Kind::Word;
    std::string text; // for String: the content without the quotes
    std::shared_ptr<const std::string> file;
    int line = 0;

    bool isPunct(char c) const { return kind == Kind::Punct && text.size() == 1 && text[0] == c; }
    bool isNumber() const;
    const std::string& fileName() const;
    // How the token reads in the file, for messages ("ten", "\"a b\"", ";").
    std::string spelling() const;
};

// True if 'text' reads back as this one word: no blank, bracket, brace, ';', quote or
// comment start in it.
bool isPlainWord(const std::string& text);
// "text" with '"' and '\\' escaped, as the lexer reads a string back.
std::string quotedString(const std::string& text);

} // namespace nami
