#pragma once
// η_r(φ) laws fitted to simulated or measured relative viscosities:
//   quadratic          η_r = 1 + 2.5φ + kφ²       (Batchelor k = 7.6, Pasquino et al. k = 20.9)
//   krieger-dougherty  η_r = (1 − φ/φ_m)^(−[η]φ_m)
//   maron-pierce       η_r = (1 − φ/φ_m)^(−2)
#include <string>
#include <vector>

#include "fitting/core/fit_result.hpp"

namespace vesph::fitting {

struct PhiData {
  std::string source;
  std::vector<double> volume_fraction, relative_viscosity, stderr_;  // stderr_ empty or per point
  std::string note;  // how the points were chosen (e.g. the De used from a study)
  // From a study: the φ each point asked for (spheres.volume_fraction), beside the placed φ
  // the fit uses (volume_fraction, from the runs' summaries); empty for a CSV.
  std::vector<double> requested_volume_fraction;
};

enum class ViscosityLaw { quadratic, krieger_dougherty, maron_pierce };

ViscosityLaw viscosity_law_from_name(const std::string& name);
std::string viscosity_law_name(ViscosityLaw law);

// Parameters: quadratic_coefficient (k); max_packing_fraction (φ_m) and intrinsic_viscosity ([η]).
// Weighted by the standard errors when every point has one (absolute residuals).
FitResult fit_viscosity_law(const PhiData& data, ViscosityLaw law);
double viscosity_law_value(const FitResult& fit, double volume_fraction);

}  // namespace vesph::fitting
