#pragma once
#include "engine/solids/wall_forces.hpp"
#include "engine/system/system.hpp"

namespace vesph {

// Momentum equation (2.1) for every fluid particle: pressure + polymer stress,
// the solvent viscous term, and, when the scene has a polymer, κ_i — all in one
// traversal of the entries the density pass pruned (pruned_entries.hpp). Needs that pass
// run at these positions (its densities and its copy); throws logic_error otherwise.
WallForces compute_forces(System& system);

}  // namespace vesph
