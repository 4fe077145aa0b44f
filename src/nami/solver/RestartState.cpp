#include "nami/solver/RestartState.hpp"

#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/dictionary/DictionaryWriter.hpp"
#include "nami/io/AtomicFile.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace nami {

std::string exactNumber(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

void writeRestartState(const std::string& timeDir, const RestartState& s) {
    std::ostringstream os;
    writeFoamHeader(os, "dictionary", "time",
                    std::filesystem::path(timeDir).filename().string() + "/uniform");
    os << "value           " << exactNumber(s.time) << ";\n"
       << "index           " << s.step << ";\n"
       << "maxAcceleration " << exactNumber(s.maxAcceleration) << ";\n"
       << "ledger\n{\n"
       << "    initial      " << s.initialFluid << ";\n"
       << "    overtopped   " << s.overtopped << ";\n"
       << "    removedOther " << s.removedOther << ";\n"
       << "    removedOverWalls " << s.removedOverWalls << ";\n"
       << "}\n"
       << "functionObjects\n{\n"
       << s.functionObjects << "}\n";
    if (!s.wavemaker.empty()) os << "wavemaker\n{\n" << s.wavemaker << "}\n";
    std::filesystem::create_directories(timeDir + "/uniform");
    writeTextAtomically(timeDir + "/uniform/time", os.str());
}

const Dictionary* RestartState::functionObjectState(const std::string& name) const {
    return file ? file->subDict("functionObjects").findDict(name) : nullptr;
}

const Dictionary* RestartState::wavemakerState() const {
    return file ? file->findDict("wavemaker") : nullptr;
}

bool readRestartState(const std::string& timeDir, RestartState& s) {
    const std::string path = timeDir + "/uniform/time";
    if (!std::filesystem::exists(path)) return false;
    auto d = readDictionary(path, path);
    d->checkKeywords({"value", "index", "maxAcceleration", "ledger", "functionObjects", "wavemaker"});
    s.time = d->get<double>("value");
    s.step = d->get<long>("index");
    s.maxAcceleration = d->getNonNegative("maxAcceleration");
    const Dictionary& l = d->subDict("ledger");
    l.checkKeywords({"initial", "overtopped", "removedOther", "removedOverWalls"});
    s.initialFluid = std::size_t(l.get<long>("initial"));
    s.overtopped = std::size_t(l.get<long>("overtopped"));
    s.removedOther = std::size_t(l.get<long>("removedOther"));
    s.removedOverWalls = std::size_t(l.getOrDefault<long>("removedOverWalls", 0));
    if (s.removedOverWalls > s.removedOther)
        l.fail("removedOverWalls", "must not exceed removedOther (of which it is a part)");
    if (!d->isDict("functionObjects")) d->failMissing("functionObjects", "a sub-dictionary");
    s.file = std::shared_ptr<const Dictionary>(std::move(d));
    return true;
}

} // namespace nami
