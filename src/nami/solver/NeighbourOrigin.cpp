#include "nami/solver/NeighbourOrigin.hpp"

#include "nami/core/InputError.hpp"
#include "nami/io/AtomicFile.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace nami {

namespace {
const char* const magic = "NamiSPH neighbourOrigin 2";
}

void writeNeighbourOrigin(const std::string& timeDir, const NeighbourOrigin& o) {
    std::filesystem::create_directories(timeDir + "/uniform");
    writeAtomically(timeDir + "/uniform/neighbourOrigin", [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << magic << ' ' << o.size() << '\n';
        for (std::size_t i = 0; i < o.size(); ++i) {
            out.write(reinterpret_cast<const char*>(&o.x[i]), sizeof(double));
            out.write(reinterpret_cast<const char*>(&o.z[i]), sizeof(double));
        }
        if (!out) throw std::runtime_error(tmp + ": cannot write");
    });
}

bool readNeighbourOrigin(const std::string& timeDir, NeighbourOrigin& o) {
    const std::string path = timeDir + "/uniform/neighbourOrigin";
    if (!std::filesystem::exists(path)) return false;
    std::ifstream in(path, std::ios::binary);
    std::string header;
    std::getline(in, header);
    std::istringstream h(header);
    std::string w1, w2, w3;
    long long count = -1;
    h >> w1 >> w2 >> w3 >> count;
    if (!in || w1 + " " + w2 + " " + w3 != magic || count < 0)
        throw InputError(path + ":1: not a neighbour-origin file (expected '" + magic +
                         " <count>'); remove it to restart without it");
    const auto records = std::size_t(count);
    const auto expected = header.size() + 1 + records * 2 * sizeof(double);
    if (std::filesystem::file_size(path) != expected)
        throw InputError(path + ": size " + std::to_string(std::filesystem::file_size(path)) +
                         " bytes, the header's " + std::to_string(records) + " particles need " +
                         std::to_string(expected) + ": the file is damaged; remove it to restart "
                         "without it");
    o.x.resize(records), o.z.resize(records);
    for (std::size_t i = 0; i < records; ++i) {
        in.read(reinterpret_cast<char*>(&o.x[i]), sizeof(double));
        in.read(reinterpret_cast<char*>(&o.z[i]), sizeof(double));
    }
    if (!in) throw InputError(path + ": cannot be read");
    return true;
}

} // namespace nami
