#include "nami/dictionary/DictionaryWriter.hpp"

#include "nami/core/Version.hpp"

#include <iomanip>

namespace nami {

void writeFoamHeader(std::ostream& os, const std::string& foamClass, const std::string& object,
                     const std::string& location) {
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
       << "  NamiSPH " << version() << " : particle wave flume\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "FoamFile\n{\n"
       << "    version     2.0;\n"
       << "    format      ascii;\n"
       << "    class       " << foamClass << ";\n";
    if (!location.empty()) os << "    location    \"" << location << "\";\n";
    os << "    object      " << object << ";\n}\n"
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}

namespace {
std::string joinTokens(const std::vector<Token>& tokens) {
    std::string s;
    for (size_t i = 0; i < tokens.size(); ++i) {
        const Token& t = tokens[i];
        const bool glueLeft = t.isPunct(')') || t.isPunct(']');
        const bool prevOpen = i > 0 && (tokens[i - 1].isPunct('(') || tokens[i - 1].isPunct('['));
        if (i > 0 && !glueLeft && !prevOpen) s += ' ';
        s += t.spelling();
    }
    return s;
}
} // namespace

void writeEntries(std::ostream& os, const Dictionary& d, int indent) {
    const std::string pad(indent, ' ');
    for (const auto& e : d.entries()) {
        if (e->keyword == "FoamFile") continue;
        // A keyword starting with $ or # would read back as a macro or a directive.
        const bool plain = isPlainWord(e->keyword) && e->keyword[0] != '$' && e->keyword[0] != '#';
        const std::string key = plain ? e->keyword : quotedString(e->keyword);
        if (e->isDict()) {
            os << pad << key << "\n" << pad << "{\n";
            writeEntries(os, *e->dict, indent + 4);
            os << pad << "}\n";
        } else {
            os << pad << std::left << std::setw(15) << key << ' ' << joinTokens(e->tokens) << ";\n";
        }
    }
}

void writeDictionary(std::ostream& os, const Dictionary& d, const std::string& object) {
    writeFoamHeader(os, "dictionary", object);
    writeEntries(os, d);
    os << "\n// ************************************************************************* //\n";
}

} // namespace nami
