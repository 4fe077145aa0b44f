#pragma once
// Particle files: VTK XML unstructured grid (.vtu) of vertex cells, binary and
// zlib-compressed, positions in double, point data id, type, velocity, pressure, density,
// mass; field data TimeValue (ParaView's time) and step. Written with the VTK library.
#include "nami/particles/Particles.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace nami {

struct ParticleFileInfo {
    double time = 0;
    long step = 0;
};

// Writes atomically (temporary name, then rename). With 'order', the file's k-th particle
// is particles' order[k] (the particles are gathered straight into VTK's arrays: no copy
// of the whole set is made for a reordered file).
void writeParticlesVtu(const std::string& path, const Particles& particles,
                       const ParticleFileInfo& info,
                       const std::vector<std::size_t>* order = nullptr);

// Reads a file written by writeParticlesVtu. Throws InputError naming the file and the
// missing array on a file that is not one of ours.
Particles readParticlesVtu(const std::string& path, ParticleFileInfo* info = nullptr);

} // namespace nami
