#include "nami/dictionary/Dictionary.hpp"

#include "nami/core/Suggest.hpp"
#include "nami/dictionary/Lexer.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace nami {

Dictionary::Dictionary(std::string name, std::shared_ptr<const std::string> file, int line,
                       const Dictionary* parent)
    : name_(std::move(name)), file_(file ? file : std::make_shared<const std::string>()),
      line_(line), parent_(parent) {}

const Dictionary& Dictionary::root() const {
    return parent_ ? parent_->root() : *this;
}

const Entry* Dictionary::findEntry(const std::string& keyword) const {
    for (const auto& e : entries_)
        if (e->keyword == keyword) return e.get();
    return nullptr;
}

bool Dictionary::isDict(const std::string& keyword) const {
    const Entry* e = findEntry(keyword);
    return e && e->isDict();
}

const Dictionary* Dictionary::findDict(const std::string& keyword) const {
    const Entry* e = findEntry(keyword);
    return e && e->isDict() ? e->dict.get() : nullptr;
}

const Dictionary& Dictionary::subDict(const std::string& keyword) const {
    const Entry* e = findEntry(keyword);
    if (!e) failMissing(keyword, "a sub-dictionary { ... }");
    if (!e->isDict()) fail(keyword, "expects a sub-dictionary { ... }, got a value");
    return *e->dict;
}

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> k;
    for (const auto& e : entries_)
        k.push_back(e->keyword);
    return k;
}

void Dictionary::fail(const std::string& keyword, const std::string& message) const {
    const Entry* e = findEntry(keyword);
    const std::string& f = e ? *e->file : file();
    const int l = e ? e->line : line_;
    throw InputError(located(f, l, "keyword '" + keyword + "' " + message));
}

void Dictionary::warn(const std::string& keyword, const std::string& message) const {
    const Entry* e = findEntry(keyword);
    const std::string where =
        located(e ? *e->file : file(), e ? e->line : line_, "keyword '" + keyword + "' " + message);
    std::fprintf(stderr, "Warning: %s\n", where.c_str());
}

void Dictionary::failMissing(const std::string& keyword, const std::string& expects) const {
    std::string scope =
        parent_ ? "sub-dictionary '" + name_ + "' (opened at line " + std::to_string(line_) + ")"
                : "dictionary '" + name_ + "'";
    std::string hint = expects.rfind("a sub-dictionary", 0) == 0 ? keyword + " { ... }"
                                                                 : keyword + " <" + expects + ">;";
    throw InputError(located(
        file(), 0, "missing keyword '" + keyword + "' in " + scope + "; add '" + hint + "'"));
}

double Dictionary::getPositive(const std::string& keyword) const {
    const double x = get<double>(keyword);
    if (!(x > 0)) {
        std::ostringstream s;
        s << "must be > 0, got " << x;
        fail(keyword, s.str());
    }
    return x;
}

double Dictionary::getPositiveOrDefault(const std::string& keyword, double fallback) const {
    return found(keyword) ? getPositive(keyword) : fallback;
}

double Dictionary::getNonNegative(const std::string& keyword) const {
    const double x = get<double>(keyword);
    if (x < 0) {
        std::ostringstream s;
        s << "must be >= 0, got " << x;
        fail(keyword, s.str());
    }
    return x;
}

double Dictionary::getNonNegativeOrDefault(const std::string& keyword, double fallback) const {
    return found(keyword) ? getNonNegative(keyword) : fallback;
}

std::string Dictionary::getChoice(const std::string& keyword,
                                  const std::vector<std::string>& valid) const {
    const std::string w = get<std::string>(keyword);
    if (std::find(valid.begin(), valid.end(), w) == valid.end()) {
        const std::string near = nearestName(w, valid);
        fail(keyword, "has unknown value '" + w + "'" +
                          (near.empty() ? "" : "; did you mean '" + near + "'?") +
                          " valid: " + joinNames(valid));
    }
    return w;
}

std::string Dictionary::getChoiceOrDefault(const std::string& keyword,
                                           const std::vector<std::string>& valid,
                                           const std::string& fallback) const {
    return found(keyword) ? getChoice(keyword, valid) : fallback;
}

void Dictionary::checkKeywords(const std::vector<std::string>& allowed) const {
    for (const auto& e : entries_) {
        if (e->keyword == "FoamFile") continue;
        if (std::find(allowed.begin(), allowed.end(), e->keyword) != allowed.end()) continue;
        const std::string near = nearestName(e->keyword, allowed);
        std::string msg = "unknown keyword '" + e->keyword + "' in " +
                          (parent_ ? "sub-dictionary '" : "dictionary '") + name_ + "'";
        if (!near.empty()) msg += "; did you mean '" + near + "'?";
        msg += " valid: " + joinNames(allowed);
        throw InputError(located(*e->file, e->line, msg));
    }
}

Entry& Dictionary::add(std::unique_ptr<Entry> entry) {
    for (auto& e : entries_) {
        if (e->keyword != entry->keyword) continue;
        if (e->fromMacro) { // explicit entries override what a $macro copied in
            e = std::move(entry);
            return *e;
        }
        throw InputError(located(*entry->file, entry->line,
                                 "keyword '" + entry->keyword + "' given twice in " +
                                     (parent_ ? "sub-dictionary '" : "dictionary '") + name_ +
                                     "' (first at line " + std::to_string(e->line) + ")"));
    }
    entries_.push_back(std::move(entry));
    return *entries_.back();
}

Entry& Dictionary::addPrimitive(const std::string& keyword, const std::string& valueText) {
    auto e = std::make_unique<Entry>();
    e->keyword = keyword;
    e->file = file_;
    e->tokens = tokenize(valueText, *file_);
    return add(std::move(e));
}

Dictionary& Dictionary::addDict(const std::string& keyword) {
    auto e = std::make_unique<Entry>();
    e->keyword = keyword;
    e->file = file_;
    e->dict = std::make_unique<Dictionary>(childName(keyword), file_, 0, this);
    return *add(std::move(e)).dict;
}

std::unique_ptr<Dictionary> Dictionary::clone(const std::string& name,
                                              const Dictionary* parent) const {
    auto d = std::make_unique<Dictionary>(name, file_, line_, parent);
    for (const auto& e : entries_) {
        auto c = std::make_unique<Entry>();
        c->keyword = e->keyword;
        c->file = e->file;
        c->line = e->line;
        c->tokens = e->tokens;
        if (e->dict) c->dict = e->dict->clone(d->childName(e->keyword), d.get());
        d->entries_.push_back(std::move(c));
    }
    return d;
}

} // namespace nami
