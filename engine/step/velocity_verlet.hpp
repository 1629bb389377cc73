#pragma once
#include "engine/step/force_phase.hpp"
#include "engine/system/system.hpp"

namespace vesph {

// Velocity Verlet over (r, v, c) (MODEL.md §6): half kick of v and c, drift of the
// fluid and the walls, neighbour list refresh, density, forces and κ, half kick.
class VelocityVerlet {
 public:
  // Builds the neighbour list and evaluates densities, forces and κ at the
  // current state; must precede the first step (and follow any state change).
  WallForces prepare(System& system) const;
  // Advances by dt; returns the wall forces at the new time.
  WallForces step(System& system, double dt) const;

 private:
  static void half_kick(System& system, double h);
  static void refresh_neighbours(System& system);
};

}  // namespace vesph
