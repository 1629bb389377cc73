#pragma once
// The Newtonian solvent of the matrix (docs/model.md §3): η_s, and the two prefactors it gives
// the SPH equations, so that the force pass, the observers and the body-pair law read one
// built value instead of re-deriving it from the scene.
#include "engine/core/box.hpp"  // kDimensions

namespace vesph {

struct Solvent {
  double viscosity = 0.0;  // η_s
  // η_op/η_s of the viscous operator that the calibration divides out
  // (engine/fluid/viscous_calibration.hpp); 1 uncalibrated.
  double operator_factor = 1.0;

  // 2(D+2)η_s: the viscous term's coefficient in the momentum equation (2.1), calibrated.
  [[nodiscard]] double pair_coefficient() const { return 2.0 * (kDimensions + 2.0) * viscosity / operator_factor; }
  // (D+2)η_s: the prefactor of the discrete viscous dissipation θ^visc (3.1), calibrated alike,
  // so that the dissipation stays the viscous term's.
  [[nodiscard]] double dissipation_coefficient() const { return (kDimensions + 2.0) * viscosity / operator_factor; }
};

}  // namespace vesph
