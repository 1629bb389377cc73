#pragma once
#include "engine/solids/wall_forces.hpp"
#include "engine/system/system.hpp"

namespace vesph {

// Momentum equation (2.1) for every fluid particle: pressure + polymer stress,
// the solvent viscous term, and, when the scene has a polymer, κ_i — all in one
// traversal of the neighbour list. Needs current number densities.
WallForces compute_forces(System& system);

}  // namespace vesph
