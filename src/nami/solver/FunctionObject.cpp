#include "nami/solver/FunctionObject.hpp"

#include "nami/core/InputError.hpp"

#include <algorithm>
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

void FunctionObjectContext::setTankFrom(const Particles& pa) {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (!pa.isFluid(i)) lo = std::min(lo, pa.x[i]), hi = std::max(hi, pa.x[i]);
    if (hi >= lo) tankXMin = lo, tankXMax = hi;
}

namespace {
std::string outsideTheTank(const std::string& what, double x, double lo, double hi) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "puts %s at x = %g m, outside the tank (its walls span x = %g to %g m)",
                  what.c_str(), x, lo, hi);
    return msg;
}
} // namespace

void FunctionObjectContext::requireInsideTank(const Dictionary& d, const std::string& keyword,
                                              double x, const std::string& what) const {
    if (x >= tankXMin && x <= tankXMax) return;
    d.fail(keyword, outsideTheTank(what, x, tankXMin, tankXMax));
}

void FunctionObjectContext::requireInsideTank(const std::string& option, double x,
                                              const std::string& what) const {
    if (x >= tankXMin && x <= tankXMax) return;
    throw InputError(option + " " + outsideTheTank(what, x, tankXMin, tankXMax));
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
