#include "nami/physics/SchemeSettings.hpp"

#include "nami/kernels/Kernels.hpp"

#include <sstream>

namespace nami {

std::string SchemeSettings::momentumName() const {
    return momentum == MomentumForm::EnergyConserving ? "energyConserving" : "monaghan";
}

std::string SchemeSettings::integratorName() const {
    switch (integrator) {
    case IntegratorKind::SymplecticEuler:
        return "symplecticEuler";
    case IntegratorKind::PredictorCorrector:
        return "predictorCorrector";
    case IntegratorKind::Verlet:
        return "verlet";
    }
    return "";
}

std::string SchemeSettings::describe() const {
    std::ostringstream s;
    s << "scheme " << preset << ": kernel " << kernel << ", h " << h << " m, momentum "
      << momentumName() << ", integrator " << integratorName() << ", artificialViscosity alpha "
      << alpha << " beta " << beta << ", densityDiffusion delta " << delta;
    if (delta > 0)
        s << " model "
          << (diffusionModel == DiffusionModel::DeltaSPH ? "deltaSPH" : "molteniColagrossi");
    s << ", wallContact ";
    if (contactRadius > 0)
        s << "radius " << contactRadius << " dx";
    else
        s << "off";
    s << ", precision " << (singlePrecision ? "single" : "double");
    return s.str();
}

SchemeSettings readSchemeSettings(const Dictionary& d, double dx) {
    d.checkKeywords({"scheme", "kernel", "h", "hdx", "kernelRadius", "momentum", "integrator",
                     "artificialViscosity", "densityDiffusion", "wallContact", "precision"});
    SchemeSettings s;
    s.preset = d.getChoiceOrDefault("scheme", {"paper", "standard"}, "paper");
    if (s.preset == "standard") {
        s.momentum = MomentumForm::Monaghan;
        s.integrator = IntegratorKind::PredictorCorrector;
        s.alpha = 0.01;
    }
    s.kernel = d.getChoiceOrDefault("kernel", kernelNames(), "wendlandC2");

    const int given = int(d.found("h")) + int(d.found("hdx")) + int(d.found("kernelRadius"));
    if (given > 1)
        d.fail(d.found("kernelRadius") ? "kernelRadius" : "hdx",
               "conflicts with another smoothing-length keyword: give one of h, hdx, kernelRadius");
    if (d.found("h"))
        s.h = d.getPositive("h");
    else if (d.found("kernelRadius"))
        s.h = d.getPositive("kernelRadius") / kernelSupportFactor(s.kernel);
    else
        s.h = d.getPositiveOrDefault("hdx", 2.0) * dx;

    if (d.found("momentum")) {
        s.momentum = d.getChoice("momentum", {"energyConserving", "monaghan"}) == "monaghan"
                         ? MomentumForm::Monaghan
                         : MomentumForm::EnergyConserving;
    }
    if (d.found("integrator")) {
        const std::string w =
            d.getChoice("integrator", {"symplecticEuler", "predictorCorrector", "verlet"});
        s.integrator = w == "symplecticEuler"      ? IntegratorKind::SymplecticEuler
                       : w == "predictorCorrector" ? IntegratorKind::PredictorCorrector
                                                   : IntegratorKind::Verlet;
    }
    if (const Dictionary* av = d.findDict("artificialViscosity")) {
        av->checkKeywords({"alpha", "beta"});
        s.alpha = av->getNonNegativeOrDefault("alpha", s.alpha);
        s.beta = av->getNonNegativeOrDefault("beta", s.beta);
    } else if (d.found("artificialViscosity")) {
        d.fail("artificialViscosity", "expects a sub-dictionary { alpha ...; beta ...; }");
    }
    if (const Dictionary* dd = d.findDict("densityDiffusion")) {
        dd->checkKeywords({"delta", "model"});
        s.delta = dd->getNonNegativeOrDefault("delta", 0.1);
        if (dd->getChoiceOrDefault("model", {"molteniColagrossi", "deltaSPH"},
                                   "molteniColagrossi") == "deltaSPH")
            s.diffusionModel = DiffusionModel::DeltaSPH;
    } else if (d.found("densityDiffusion")) {
        d.fail("densityDiffusion", "expects a sub-dictionary { delta ...; model ...; }");
    }
    if (const Dictionary* wc = d.findDict("wallContact")) {
        wc->checkKeywords({"radius"});
        s.contactRadius = wc->getPositiveOrDefault("radius", s.contactRadius);
        if (s.contactRadius > 1)
            wc->fail("radius", "must not exceed 1 (dx): the settled nearest spacing to a wall "
                               "particle is dx, and the contact must not act there");
    } else if (d.found("wallContact") && !d.get<bool>("wallContact")) {
        s.contactRadius = 0;
    }
    s.singlePrecision =
        d.getChoiceOrDefault("precision", {"double", "single"}, "double") == "single";
    return s;
}

} // namespace nami
