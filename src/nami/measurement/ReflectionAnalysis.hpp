#pragma once
// ReflectionAnalysis: incident and reflected waves from two gauges a distance 'spacing'
// apart in a flume (Goda & Suzuki 1976, "Estimation of incident and reflected waves in
// random wave experiments", Proc. 15th ICCE). Per frequency component, with gauge 1 at x1
// and gauge 2 at x1 + spacing (x toward the reflector),
//     eta^_1 = I + R,   eta^_2 = I e^{-ik spacing} + R e^{+ik spacing},
// which solve for the incident I and reflected R amplitudes wherever sin(k spacing) is far
// from zero: components with 0.05 < spacing / L < 0.45 (Goda and Suzuki's range) are used.
// Heights are 4 sqrt(m0) of each part's spectrum within that range; the reflection
// coefficient is sqrt(E_R / E_I).
#include <vector>

namespace nami {

struct ReflectionResult {
    double incidentHeight = 0, reflectedHeight = 0; // 4 sqrt(m0) [m]
    double coefficient = 0;                         // sqrt(E_R / E_I)
    double fLow = 0, fHigh = 0;                     // the band used [Hz]
    int components = 0;
};

// t, eta1, eta2: the two gauge records (same sample times); only from <= t <= to is used.
// fLow <= f <= fHigh narrows the components used to the waves of interest (for regular
// waves: a band around their frequency, with a window of whole periods).
ReflectionResult separateIncidentReflected(const std::vector<double>& t,
                                           const std::vector<double>& eta1,
                                           const std::vector<double>& eta2, double spacing,
                                           double depth, double from, double to,
                                           double fLow = 0, double fHigh = 1e300,
                                           double g = 9.81);

} // namespace nami
