#include "nami/solver/FunctionObject.hpp"

#include <cstdio>
#include <map>

namespace nami {

namespace {
std::map<std::string, FunctionObjectFactory>& registry() {
    static std::map<std::string, FunctionObjectFactory> r;
    return r;
}
} // namespace

bool registerFunctionObject(const std::string& type, FunctionObjectFactory factory) {
    registry()[type] = std::move(factory);
    return true;
}

std::vector<std::string> functionObjectTypes() {
    std::vector<std::string> t;
    for (const auto& kv : registry())
        t.push_back(kv.first);
    return t;
}

void FunctionObjectContext::requireInsideTank(const Dictionary& d, const std::string& keyword,
                                              double x, const std::string& what) const {
    if (x >= tankXMin && x <= tankXMax) return;
    char msg[256];
    std::snprintf(msg, sizeof msg, "puts %s at x = %g m, outside the tank (its walls span x = %g to %g m)",
                  what.c_str(), x, tankXMin, tankXMax);
    d.fail(keyword, msg);
}

const Dictionary* findFunctionObject(const Dictionary& controlDict, const std::string& type,
                                     const std::string& name, std::string* foundName) {
    const Dictionary* functions = controlDict.findDict("functions");
    if (!functions) return nullptr;
    for (const auto& e : functions->entries())
        if (e->isDict() && e->dict->getOrDefault<std::string>("type", "") == type &&
            (name.empty() || name == e->keyword)) {
            if (foundName) *foundName = e->keyword;
            return e->dict.get();
        }
    return nullptr;
}

std::vector<std::unique_ptr<FunctionObject>> makeFunctionObjects(const Dictionary* functions,
                                                                 const FunctionObjectContext& ctx) {
    std::vector<std::unique_ptr<FunctionObject>> out;
    if (!functions) return out;
    for (const auto& e : functions->entries()) {
        if (!e->isDict()) functions->fail(e->keyword, "expects a sub-dictionary { type ...; }");
        const Dictionary& d = *e->dict;
        const std::string type = d.getChoice("type", functionObjectTypes());
        out.push_back(registry().at(type)(e->keyword, d, ctx));
    }
    return out;
}

} // namespace nami
