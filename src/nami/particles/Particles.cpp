#include "nami/particles/Particles.hpp"

#include <algorithm>
#include <numeric>

namespace nami {

void Particles::resize(std::size_t n) {
    x.resize(n), z.resize(n), vx.resize(n), vz.resize(n), rho.resize(n), p.resize(n), m.resize(n),
        type.resize(n), id.resize(n);
}

void Particles::reserve(std::size_t n) {
    x.reserve(n), z.reserve(n), vx.reserve(n), vz.reserve(n), rho.reserve(n), p.reserve(n),
        m.reserve(n), type.reserve(n), id.reserve(n);
}

void Particles::add(double px, double pz, double mass, double density, ParticleType t) {
    x.push_back(px), z.push_back(pz), vx.push_back(0), vz.push_back(0), rho.push_back(density),
        p.push_back(0), m.push_back(mass), type.push_back(int(t)),
        id.push_back(std::int64_t(id.size()));
}

std::size_t Particles::count(ParticleType t) const {
    return std::size_t(std::count(type.begin(), type.end(), int(t)));
}


void Particles::permute(const std::vector<std::size_t>& order) {
    PermuteScratch scratch;
    permute(order, scratch);
}

namespace {
template <class Index>
void permuteArrays(Particles& pa, const std::vector<Index>& order, PermuteScratch& scratch,
                   const std::vector<std::vector<double>*>& alongside) {
    std::vector<std::vector<double>*> reals{&pa.x, &pa.z, &pa.vx, &pa.vz, &pa.rho, &pa.p, &pa.m};
    reals.insert(reals.end(), alongside.begin(), alongside.end());
    reorderArrays(order, scratch, reals, &pa.type, &pa.id);
}
} // namespace

void Particles::permute(const std::vector<std::size_t>& order, PermuteScratch& scratch,
                        const std::vector<std::vector<double>*>& alongside) {
    permuteArrays(*this, order, scratch, alongside);
}

void Particles::permute(const std::vector<int>& order, PermuteScratch& scratch,
                        const std::vector<std::vector<double>*>& alongside) {
    permuteArrays(*this, order, scratch, alongside);
}

std::vector<std::size_t> Particles::idOrder() const {
    std::vector<std::size_t> order(size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
    return order;
}

} // namespace nami
