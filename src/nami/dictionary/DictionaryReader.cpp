#include "nami/dictionary/DictionaryReader.hpp"

#include "nami/dictionary/Lexer.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace nami {

namespace {

class Reader {
public:
    void parseText(const std::string& text, const std::string& display, const fs::path& dir,
                   Dictionary& into) {
        const std::vector<Token> tokens = tokenize(text, display);
        size_t i = 0;
        parseEntries(tokens, i, into, nullptr, dir);
    }

    void parseFile(const fs::path& path, const std::string& display, Dictionary& into,
                   const Token* includedFrom) {
        std::error_code ec;
        const fs::path canon = fs::weakly_canonical(path, ec);
        for (const auto& open : stack_)
            if (open == canon)
                throw InputError(located(includedFrom ? includedFrom->fileName() : display,
                                         includedFrom ? includedFrom->line : 0,
                                         "#include loop: '" + display + "' includes itself"));
        std::ifstream in(path);
        if (fs::is_directory(path, ec)) { // (an ifstream opens a folder and reads it as empty)
            if (includedFrom)
                throw InputError(located(includedFrom->fileName(), includedFrom->line,
                                         "included '" + display + "' is a folder, not a file"));
            throw InputError(display + ": is a folder, not a dictionary file");
        }
        if (!in) {
            if (includedFrom)
                throw InputError(located(includedFrom->fileName(), includedFrom->line,
                                         "cannot open included file '" + display + "'"));
            throw InputError(display + ": cannot open file");
        }
        std::stringstream ss;
        ss << in.rdbuf();
        stack_.push_back(canon);
        parseText(ss.str(), display, path.parent_path(), into);
        stack_.pop_back();
    }

private:
    std::vector<fs::path> stack_;

    // Parses entries until '}' (when 'open' is a brace) or the end of the tokens.
    void parseEntries(const std::vector<Token>& t, size_t& i, Dictionary& d, const Token* open,
                      const fs::path& dir) {
        while (i < t.size()) {
            const Token& tok = t[i];
            if (tok.isPunct('}')) {
                if (!open)
                    throw InputError(
                        located(tok.fileName(), tok.line, "'}' without a matching '{'"));
                ++i;
                return;
            }
            if (tok.isPunct(';')) { // a stray semicolon is harmless
                ++i;
                continue;
            }
            if (tok.kind == Token::Kind::Punct)
                throw InputError(located(tok.fileName(), tok.line,
                                         "expected a keyword, got '" + tok.text + "'"));
            if (tok.kind == Token::Kind::Word && tok.text[0] == '#') {
                parseDirective(t, i, d, dir);
                continue;
            }
            if (tok.kind == Token::Kind::Word && tok.text[0] == '$') {
                mergeMacro(tok, d);
                ++i;
                if (i < t.size() && t[i].isPunct(';')) ++i;
                continue;
            }
            parseEntry(t, i, d, dir);
        }
        if (open)
            throw InputError(located(open->fileName(), open->line,
                                     "'{' opened here is never closed (missing '}')"));
    }

    // The line a token ends on: a quoted string may span lines, and what follows it on its
    // last line continues the entry (the writer puts it there).
    static int lastLineOf(const Token& t) {
        return t.line + (t.kind == Token::Kind::String
                             ? int(std::count(t.text.begin(), t.text.end(), '\n'))
                             : 0);
    }

    void parseEntry(const std::vector<Token>& t, size_t& i, Dictionary& d, const fs::path& dir) {
        const Token& key = t[i++];
        auto entry = std::make_unique<Entry>();
        entry->keyword = key.text;
        entry->file = key.file;
        entry->line = key.line;
        if (i < t.size() && t[i].isPunct('{')) {
            const Token& brace = t[i++];
            entry->dict =
                std::make_unique<Dictionary>(d.childName(key.text), key.file, key.line, &d);
            parseEntries(t, i, *entry->dict, &brace, dir);
            d.add(std::move(entry));
            return;
        }
        int depth = 0;
        int lastLine = lastLineOf(key);
        while (true) {
            if (i >= t.size())
                throw InputError(located(key.fileName(), lastLine,
                                         "keyword '" + key.text + "': missing ';' at end of file"));
            const Token& v = t[i];
            if (depth == 0 && v.isPunct(';')) {
                ++i;
                break;
            }
            if (depth == 0 && (v.isPunct('}') || v.isPunct('{')))
                throw InputError(located(key.fileName(), lastLine,
                                         "keyword '" + key.text + "': missing ';' before '" +
                                             v.text + "' (line " + std::to_string(v.line) + ")"));
            // A word starting a new line at depth 0 means the previous line lost its ';'
            // (OpenFOAM would silently read "a 1 <newline> b 2;" as a = "1 b 2").
            if (depth == 0 && !entry->tokens.empty() && v.line > lastLine &&
                v.kind == Token::Kind::Word && !v.isNumber() && v.text[0] != '$')
                throw InputError(located(key.fileName(), lastLine,
                                         "keyword '" + key.text + "': missing ';' at end of line " +
                                             std::to_string(lastLine) + " (next line starts '" +
                                             v.text + "')"));
            if (v.isPunct('(') || v.isPunct('[')) ++depth;
            if (v.isPunct(')') || v.isPunct(']')) {
                if (depth == 0)
                    throw InputError(located(v.fileName(), v.line,
                                             "keyword '" + key.text + "': '" + v.text +
                                                 "' without a matching opening bracket"));
                --depth;
            }
            entry->tokens.push_back(v);
            lastLine = lastLineOf(v);
            ++i;
        }
        expandMacros(*entry, d);
        parseValues(entry->tokens); // structure errors (counted lists) are found now, not later
        // `key $dict;` copies a whole dictionary.
        if (entry->tokens.size() == 1 && entry->tokens[0].kind == Token::Kind::Word &&
            entry->tokens[0].text[0] == '$') {
            const Entry* src = lookup(entry->tokens[0], d);
            if (src->isDict()) {
                entry->dict = src->dict->clone(d.childName(key.text), &d);
                entry->tokens.clear();
            }
        }
        d.add(std::move(entry));
    }

    void parseDirective(const std::vector<Token>& t, size_t& i, Dictionary& d,
                        const fs::path& dir) {
        const Token& directive = t[i++];
        const std::string& name = directive.text;
        if (name == "#include" || name == "#includeIfPresent") {
            if (i >= t.size() || t[i].kind == Token::Kind::Punct)
                throw InputError(located(directive.fileName(), directive.line,
                                         name + " expects a file name in quotes"));
            const Token& fileTok = t[i++];
            const fs::path path =
                fs::path(fileTok.text).is_absolute() ? fs::path(fileTok.text) : dir / fileTok.text;
            const std::string display =
                fs::path(fileTok.text).is_absolute()
                    ? fileTok.text
                    : (fs::path(directive.fileName()).parent_path() / fileTok.text)
                          .lexically_normal()
                          .string();
            if (name == "#includeIfPresent" && !fs::exists(path)) return;
            parseFile(path, display, d, &directive);
            return;
        }
        if (name == "#inputMode") { // OpenFOAM legacy; its argument is ignored
            if (i < t.size()) ++i;
            return;
        }
        throw InputError(located(directive.fileName(), directive.line,
                                 "unknown directive '" + name +
                                     "'; valid: #include #includeIfPresent #inputMode"));
    }

    // Resolves $a, $a.b, $:a.b (from the top) and $..a (from the parent).
    const Entry* lookup(const Token& macro, const Dictionary& scope) {
        std::string path = macro.text.substr(1);
        const Dictionary* d = &scope;
        bool searchUp = true;
        if (!path.empty() && path[0] == ':') {
            d = &scope.root();
            path = path.substr(1);
            searchUp = false;
        } else if (!path.empty() && path[0] == '.') {
            size_t dots = 0;
            while (dots < path.size() && path[dots] == '.')
                ++dots;
            for (size_t k = 1; k < dots && d->parent(); ++k)
                d = d->parent();
            path = path.substr(dots);
            searchUp = false;
        }
        std::vector<std::string> parts;
        std::stringstream ss(path);
        for (std::string part; std::getline(ss, part, '.');)
            parts.push_back(part);
        if (parts.empty() || parts[0].empty())
            throw InputError(
                located(macro.fileName(), macro.line, "empty macro name '" + macro.text + "'"));
        const Entry* e = nullptr;
        for (const Dictionary* s = d; s; s = searchUp ? s->parent() : nullptr)
            if ((e = s->findEntry(parts[0]))) break;
        for (size_t k = 1; e && k < parts.size(); ++k)
            e = e->isDict() ? e->dict->findEntry(parts[k]) : nullptr;
        if (!e)
            throw InputError(located(macro.fileName(), macro.line,
                                     "macro '" + macro.text + "' names no keyword defined above"));
        return e;
    }

    void expandMacros(Entry& entry, const Dictionary& scope) {
        std::vector<Token> out;
        for (const Token& tok : entry.tokens) {
            if (tok.kind != Token::Kind::Word || tok.text.size() < 2 || tok.text[0] != '$') {
                out.push_back(tok);
                continue;
            }
            const Entry* src = lookup(tok, scope);
            if (src->isDict()) {
                if (entry.tokens.size() == 1) { // handled by the caller: whole-dict copy
                    out.push_back(tok);
                    continue;
                }
                throw InputError(
                    located(tok.fileName(), tok.line,
                            "macro '" + tok.text + "' names a dictionary, not a value"));
            }
            for (Token t : src->tokens) {
                t.line = tok.line; // report errors where the macro is used
                t.file = tok.file;
                out.push_back(std::move(t));
            }
        }
        entry.tokens = std::move(out);
    }

    void mergeMacro(const Token& macro, Dictionary& d) {
        const Entry* src = lookup(macro, d);
        if (!src->isDict())
            throw InputError(
                located(macro.fileName(), macro.line,
                        "macro '" + macro.text + "' at keyword position must name a dictionary"));
        for (const auto& e : src->dict->entries()) {
            auto c = std::make_unique<Entry>();
            c->keyword = e->keyword;
            c->file = e->file;
            c->line = e->line;
            c->tokens = e->tokens;
            if (e->dict) c->dict = e->dict->clone(d.childName(e->keyword), &d);
            c->fromMacro = true;
            d.add(std::move(c));
        }
    }
};

std::string baseName(const std::string& path) {
    return fs::path(path).filename().string();
}

} // namespace

std::unique_ptr<Dictionary> readDictionary(const std::string& path, const std::string& displayName,
                                           const std::string& name) {
    const std::string display = displayName.empty() ? path : displayName;
    auto file = std::make_shared<const std::string>(display);
    auto d = std::make_unique<Dictionary>(name.empty() ? baseName(path) : name, file, 0);
    Reader().parseFile(path, display, *d, nullptr);
    return d;
}

std::unique_ptr<Dictionary> parseDictionary(const std::string& text, const std::string& displayName,
                                            const std::string& baseDir) {
    auto file = std::make_shared<const std::string>(displayName);
    auto d = std::make_unique<Dictionary>(baseName(displayName), file, 0);
    Reader().parseText(text, displayName, baseDir, *d);
    return d;
}

} // namespace nami
