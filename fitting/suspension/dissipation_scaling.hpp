#pragma once
// Scaling of the mean viscoelastic dissipation with De (paper §3.6.5, figure 8):
// ⟨Tr c + Tr c⁻¹ − 6⟩ (or ⟨θ^elast⟩) = A·De^α. α = 2 is the Oldroyd-B matrix in
// simple shear; α > 2 goes with the suspension's elastic thickening.
#include <optional>
#include <string>
#include <vector>

#include "fitting/core/fit_result.hpp"

namespace vesph::fitting {

struct ScalingData {
  std::string source, quantity;
  double volume_fraction = 0.0;  // the group's φ (0 when not given)
  std::vector<double> deborah, value, stderr_;  // stderr_ empty or per point
};

struct LocalExponent {
  double de_low = 0.0, de_high = 0.0;  // the interval
  double exponent = 0.0;               // d ln⟨…⟩ / d ln De over it
  double stderr_ = 0.0;                // from the points' errors (0 when none were given)
};

struct ScalingResult {
  FitResult power_law;                    // A (prefactor), alpha (exponent) over the window
  double window_low = 0.0, window_high = 0.0;
  std::vector<LocalExponent> local;       // between consecutive De
  std::optional<LocalExponent> thickening;  // first interval with α − 2 > its error
  std::optional<FitResult> broken_power_law;  // prefactor, exponent_low, exponent_high, break_deborah
};

// window: De range of the power-law fit (all points when absent). The broken
// power law is fitted when there are at least 5 points. The thickening onset is
// the first interval whose local exponent exceeds 2 by more than `sigmas` of its
// standard error (1 by the paper's wording; 2 guards against noise over many intervals).
ScalingResult fit_dissipation_scaling(const ScalingData& data, std::optional<double> window_low,
                                      std::optional<double> window_high, double sigmas = 1.0);

}  // namespace vesph::fitting
