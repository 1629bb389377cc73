#pragma once
// Richardson extrapolation of a quantity f(h) = f₀ + C hᵖ + … to h → 0 from runs
// at several h (not necessarily in a constant ratio).
#include <optional>
#include <string>
#include <vector>

namespace vesph::studies {

struct Extrapolation {
  double limit = 0.0;            // f₀
  double order = 0.0;            // p, observed or given (NaN when no extrapolation was made)
  bool order_observed = false;   // estimated from the three finest levels
  double uncertainty = 0.0;      // |f₀ − f₁|, or the spread of the three finest when they oscillate
  std::string note;              // why an observed order was not used, when it was not
};

// `h` and `f` of equal length ≥ 2 (any order). With three or more levels and no
// fixed order, p solves (f₂ − f₁)/(f₃ − f₂) = (h₂ᵖ − h₁ᵖ)/(h₃ᵖ − h₂ᵖ) on the three
// finest (h₁ < h₂ < h₃), and the limit is f₁ − (f₂ − f₁) h₁ᵖ/(h₂ᵖ − h₁ᵖ). An
// observed order outside [0.5, 4] falls back to `fallback_order`; a sequence that
// is not monotone there has no order to extrapolate with, so the limit is the
// finest value f₁ and the uncertainty the spread of the three (the grid-convergence
// practice for oscillatory convergence); either way `note` says so.
// std::invalid_argument for fewer than two distinct levels, or two levels without an order.
Extrapolation richardson_extrapolate(const std::vector<double>& h, const std::vector<double>& f,
                                     std::optional<double> fixed_order, double fallback_order = 1.0);

}  // namespace vesph::studies
