#pragma once
// SurfaceGauges: free-surface elevation at named x positions, by the method DualSPHysics
// users know. Along the vertical line at each gauge, sample points z = zMin, zMin+dz, ...
// carry the kernel-summed fluid volume fraction
//     phi(z) = sum_f (m_f / rho0) W(|r - r_f|),
// which is 1 inside the water and 0 in air (m/rho0 is a particle's area, dx^2). Going
// up from zMin, the surface is the first z above the first wet sample where phi falls
// below 'threshold', interpolated linearly between the two samples that bracket it
// (phi is low right at the bed too, where wall particles are not counted). A gauge with
// no wet sample reports zMin.
// threshold 0.5 (the default) puts a flat lattice surface within 0.01 dx of its true
// level; 0.4 (DualSPHysics' 2-D mass limit) reads 0.2-0.26 dx high (measured,
// tests/unit/testSurfaceGauges.cpp).
// Elevation eta = surface z - stillWaterLevel.
#include "nami/dictionary/Dictionary.hpp"
#include "nami/kernels/Kernels.hpp"
#include "nami/particles/Particles.hpp"

#include <string>
#include <utility>
#include <vector>

namespace nami {

struct Gauge {
    std::string name;
    double x;
    double zMin; // bottom of its sampling line: the settings' zMin, or its own
};

struct GaugeSettings {
    std::vector<Gauge> gauges;
    double zMin = 0, zMax = 1, dz = 0.0025;
    double stillWaterLevel = 0;
    double threshold = 0.5;
};

// Reads { gauges { G1 1.0; G2 2.5; G6 (10.75 0.46); } zMin 0; zMax 1; dz 0.0025;
// stillWaterLevel 0.5; threshold 0.5; } (interval and type are the caller's). A gauge given
// as (x zBottom) samples from its own bottom: on a slope, where the bed rises above zMin,
// a dry gauge then reads the bed level. dx sets the default dz = dx/4.
GaugeSettings readGaugeSettings(const Dictionary& dict, double dx,
                                const std::vector<std::string>& extraKeywords);

class SurfaceGauges {
public:
    SurfaceGauges(GaugeSettings settings, Kernel kernel, double rho0);
    const GaugeSettings& settings() const { return settings_; }
    // Elevation eta at every gauge, in the gauges' order.
    std::vector<double> measure(const Particles& particles) const;
    // Elevation on one vertical line at x sampled up from zMin (the active absorber's
    // gauge, which moves with the paddle).
    double elevation(const Particles& particles, double x, double zMin) const;

private:
    std::vector<double> elevations(const Particles& particles,
                                   const std::vector<std::pair<double, double>>& lines) const;
    GaugeSettings settings_;
    Kernel kernel_;
    double rho0_;
};

} // namespace nami
