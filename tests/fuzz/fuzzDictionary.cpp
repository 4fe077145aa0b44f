// libFuzzer target for the dictionary reader: any byte string is either parsed or
// rejected with an InputError; never a crash, a hang or a sanitizer report. What parses
// is also read through the typed getters and written back, and the written text must
// parse again (the writer and reader agree).
#include "nami/core/InputError.hpp"
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/dictionary/DictionaryWriter.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

namespace {

// Every entry through every getter: conversions must fail cleanly, not crash.
void readAll(const nami::Dictionary& d, int depth) {
    if (depth > 64) return;
    for (const auto& e : d.entries()) {
        if (e->isDict()) {
            readAll(*e->dict, depth + 1);
            continue;
        }
        auto attempt = [&](auto getter) {
            try {
                getter();
            } catch (const nami::InputError&) {
            }
        };
        attempt([&] { (void)d.get<double>(e->keyword); });
        attempt([&] { (void)d.get<long>(e->keyword); });
        attempt([&] { (void)d.get<bool>(e->keyword); });
        attempt([&] { (void)d.get<std::string>(e->keyword); });
        attempt([&] { (void)d.get<nami::Vec2>(e->keyword); });
        attempt([&] { (void)d.get<std::vector<double>>(e->keyword); });
        attempt([&] { (void)d.get<std::vector<nami::Vec2>>(e->keyword); });
        attempt([&] { (void)d.get<std::vector<std::string>>(e->keyword); });
        attempt([&] { (void)d.getPositive(e->keyword); });
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    // #include of a device or an endless file is a user's choice, not a reader bug.
    if (text.find("/dev") != std::string::npos || text.find("/proc") != std::string::npos ||
        text.find("/sys") != std::string::npos)
        return 0;
    std::unique_ptr<nami::Dictionary> d;
    try {
        d = nami::parseDictionary(text, "fuzz", FUZZ_INCLUDE_DIR);
    } catch (const nami::InputError&) {
        return 0;
    }
    readAll(*d, 0);
    std::ostringstream out;
    nami::writeEntries(out, *d);
    try {
        nami::parseDictionary(out.str(), "fuzz-written", FUZZ_INCLUDE_DIR);
    } catch (const nami::InputError& e) {
        // The writer produced text the reader rejects: a real inconsistency.
        std::fprintf(stderr, "written dictionary does not read back: %s\n%s\n", e.what(),
                     out.str().c_str());
        std::abort();
    }
    return 0;
}
