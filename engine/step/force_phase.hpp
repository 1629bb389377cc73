#pragma once
#include "engine/system/system.hpp"

namespace vesph {

// Forces the two walls exert on the fluid (sum of the fluid–wall pair terms).
struct WallForces {
  Vec3 bottom = Vec3::Zero();
  Vec3 top = Vec3::Zero();
  WallForces& operator+=(const WallForces& o) {
    bottom += o.bottom;
    top += o.top;
    return *this;
  }
};

// Momentum equation (2.1) for every fluid particle: pressure + polymer stress,
// the solvent viscous term, and, when the scene has a polymer, κ_i — all in one
// traversal of the neighbour list. Needs current number densities.
WallForces compute_forces(System& system);

}  // namespace vesph
