#pragma once
#include "engine/system/system.hpp"

namespace vesph {

// Density may deviate from ρ0 by this fraction before the weakly compressible model
// is no longer trusted (it is meant to stay within ~1 %).
inline constexpr double kDensityTolerance = 0.3;

// Throws InstabilityError for the lowest-index fluid particle whose velocity or
// position is not finite, whose density left ρ0(1 ± kDensityTolerance), or whose
// conformation tensor is no longer positive definite.
void check_stability(const System& system);

}  // namespace vesph
