#pragma once
// Dictionary: an OpenFOAM-format dictionary in memory, with typed look-up whose errors
// name file, line and keyword. Read one with readDictionary() (DictionaryReader.hpp).
#include "nami/core/InputError.hpp"
#include "nami/dictionary/Token.hpp"
#include "nami/dictionary/Value.hpp"

#include <memory>
#include <string>
#include <vector>

namespace nami {

class Dictionary;

struct Entry {
    std::string keyword;
    std::shared_ptr<const std::string> file;
    int line = 0;
    std::vector<Token> tokens;        // primitive entry: the value's tokens
    std::unique_ptr<Dictionary> dict; // dictionary entry
    bool fromMacro = false;           // copied in by `$name`: a later entry may override it
    bool isDict() const { return dict != nullptr; }
};

class Dictionary {
public:
    Dictionary(std::string name, std::shared_ptr<const std::string> file, int line,
               const Dictionary* parent = nullptr);
    Dictionary(const Dictionary&) = delete;
    Dictionary& operator=(const Dictionary&) = delete;

    // Scoped name for messages: "controlDict", "functions.gauges".
    const std::string& name() const { return name_; }
    const std::string& file() const { return *file_; }
    int line() const { return line_; }
    const Dictionary* parent() const { return parent_; }
    const Dictionary& root() const;
    // Scoped name of a sub-dictionary: "functions", then "functions.gauges".
    std::string childName(const std::string& keyword) const {
        return parent_ ? name_ + "." + keyword : keyword;
    }

    bool found(const std::string& keyword) const { return findEntry(keyword) != nullptr; }
    bool isDict(const std::string& keyword) const;
    const Entry* findEntry(const std::string& keyword) const;
    const Dictionary* findDict(const std::string& keyword) const;
    const Dictionary& subDict(const std::string& keyword) const;
    std::vector<std::string> keys() const;
    const std::vector<std::unique_ptr<Entry>>& entries() const { return entries_; }

    template <class T> T get(const std::string& keyword) const;
    template <class T> T getOrDefault(const std::string& keyword, const T& fallback) const;

    // Numbers with a range check: "keyword 'dx' must be > 0, got -0.01".
    double getPositive(const std::string& keyword) const;
    double getPositiveOrDefault(const std::string& keyword, double fallback) const;
    double getNonNegative(const std::string& keyword) const;
    double getNonNegativeOrDefault(const std::string& keyword, double fallback) const;

    // A word from a fixed set; otherwise "Unknown <what> 'x'; valid: a b c".
    std::string getChoice(const std::string& keyword, const std::vector<std::string>& valid) const;
    std::string getChoiceOrDefault(const std::string& keyword,
                                   const std::vector<std::string>& valid,
                                   const std::string& fallback) const;

    // Every keyword present must be one of 'allowed' (FoamFile is always allowed);
    // otherwise an error at its line, with the nearest valid name.
    void checkKeywords(const std::vector<std::string>& allowed) const;

    // Errors for the code that interprets entries: "file:line: keyword 'k': message".
    [[noreturn]] void fail(const std::string& keyword, const std::string& message) const;
    [[noreturn]] void failMissing(const std::string& keyword, const std::string& expects) const;
    // The same words as a warning on stderr, for what the run can go on with:
    // "Warning: file:line: keyword 'k' message".
    void warn(const std::string& keyword, const std::string& message) const;

    // Building (the reader, and code that writes dictionaries).
    Entry& add(std::unique_ptr<Entry> entry); // throws on a duplicate keyword
    Entry& addPrimitive(const std::string& keyword, const std::string& valueText);
    Dictionary& addDict(const std::string& keyword);
    std::unique_ptr<Dictionary> clone(const std::string& name, const Dictionary* parent) const;

private:
    std::string name_;
    std::shared_ptr<const std::string> file_;
    int line_;
    const Dictionary* parent_;
    std::vector<std::unique_ptr<Entry>> entries_;
};

template <class T> T Dictionary::get(const std::string& keyword) const {
    const Entry* e = findEntry(keyword);
    if (!e) failMissing(keyword, ValueConverter<T>::expects());
    if (e->isDict())
        fail(keyword,
             std::string("expects ") + ValueConverter<T>::expects() + ", got a sub-dictionary");
    try {
        return ValueConverter<T>::convert(parseValues(e->tokens), e->line);
    } catch (const ConversionError& c) {
        throw InputError(
            located(*e->file, c.line ? c.line : e->line,
                    "keyword '" + keyword + "' expects " + c.expects + ", got '" + c.got + "'"));
    }
}

template <class T> T Dictionary::getOrDefault(const std::string& keyword, const T& fallback) const {
    return found(keyword) ? get<T>(keyword) : fallback;
}

} // namespace nami
