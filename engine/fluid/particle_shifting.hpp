#pragma once
// Particle shifting (engine/step/shifting_phase.hpp): the background pressure p_b that moves
// the fluid particles' positions, the boundary particles' 1/d² in it (that of the density
// their pressure is taken at in engine/boundary/boundary_pressure.hpp: the resting lattice's,
// or in the transport form the fluid's mean, engine/system/system.cpp), and whether the
// particles carry their velocity and conformation along the shift (the transport form) or
// keep them (the experimental numerics.particle_shifting).
//
// Without the advection (numerics.particle_shifting): in the single-sphere box it made η_r
// independent of the sound speed within 0.2 % over ρ0c_s²/(η_tγ̇) = 80–1 280, but where the
// particles cannot reach a uniform arrangement (around a sphere) it stirred them: a
// particle shifted across the shear keeps the velocity of where it came from, and the
// viscous dissipation exceeded the walls' input by 7 % at ρ0c_s²/(η_tγ̇) = 320 and 82 % at
// 1 280 with P0 in the momentum equation as well (results/sound_speed/README.md §4).
namespace vesph {

struct ParticleShifting {
  double background_pressure = 0.0;        // p_b: P0 (transport form) or numerics.particle_shifting · ρ0 c_s²
  double boundary_inverse_density2 = 0.0;  // 1/d_b²
  // The transport form: v and c are carried to the shifted position to first order,
  // v += κ δx and c += (δx·∇)c, so a shifted particle takes the flow of where it lands.
  bool advects = false;
  // Δt of the run (set by the simulation): the energy budget's rate of the shift's work
  // divides the shift, which is O(Δt²), by it.
  double time_step = 0.0;
};

}  // namespace vesph
