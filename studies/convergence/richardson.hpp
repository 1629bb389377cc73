#pragma once
// Richardson extrapolation of a quantity f(h) = f₀ + C hᵖ + … to h → 0 from runs
// at several h (not necessarily in a constant ratio).
#include <optional>
#include <string>
#include <vector>

namespace vesph::studies {

struct Extrapolation {
  double limit = 0.0;            // f₀
  double order = 0.0;            // p, observed or given
  bool order_observed = false;   // estimated from the three finest levels
  std::string note;              // why an observed order was not used, when it was not
};

// `h` and `f` of equal length ≥ 2 (any order). With three or more levels and no
// fixed order, p solves (f₂ − f₁)/(f₃ − f₂) = (h₂ᵖ − h₁ᵖ)/(h₃ᵖ − h₂ᵖ) on the three
// finest (h₁ < h₂ < h₃); convergence that is not monotone there, or an order
// outside [0.5, 4], falls back to `fallback_order` with the reason in `note`.
// The limit is then f₁ − (f₂ − f₁) h₁ᵖ/(h₂ᵖ − h₁ᵖ). std::invalid_argument for
// fewer than two distinct levels, or two levels without an order.
Extrapolation richardson_extrapolate(const std::vector<double>& h, const std::vector<double>& f,
                                     std::optional<double> fixed_order, double fallback_order = 1.0);

}  // namespace vesph::studies
