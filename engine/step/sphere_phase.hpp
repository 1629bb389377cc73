#pragma once
// The sphere-only parts of a step: contact forces at the current positions and
// the semi-implicit lubrication after each kick. Called only for scenes with spheres.
#include "engine/step/force_phase.hpp"

namespace vesph {

// Finds close sphere pairs, records the smallest gaps, and adds the repulsion to
// the sphere forces; returns the walls' repulsion on the spheres.
WallForces compute_sphere_contacts(System& system);

// V += h F/M, Ω += h T/I, then lubrication over h by pairwise splitting.
void kick_spheres_with_lubrication(System& system, double h);

}  // namespace vesph
