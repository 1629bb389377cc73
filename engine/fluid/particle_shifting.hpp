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

// The shift's size. By a background pressure p_b a particle moves Δt² p_b/m times the kernel
// sum S of engine/step/shifting_phase.hpp a step, at a velocity ∝ Δt p_b: the packing is
// relaxed at the rate λ = Δt p_b/(ρ0 dx²), which follows the step, so η_r followed it too
// (−0.6 % from the acoustic step to a quarter of it at a/dx 4.17, results/sound_speed/README.md
// §10) and, at the acoustic step Δt ∝ dx/c_s, rose with resolution at a fixed P0. With a
// relaxation rate λ_s of its own (numerics.shift_rate, a multiple of γ̇) the step is
// Δt λ_s/dx times S, i.e. p_b = ρ0 dx² λ_s/Δt: the same shift per unit time at every Δt.
struct ParticleShifting {
  double background_pressure = 0.0;        // p_b: P0 (transport form) or numerics.particle_shifting · ρ0 c_s²
  double relaxation_rate = 0.0;            // λ_s (1/time); when positive it sets the shift, not p_b
  double spacing = 0.0;                    // dx, with relaxation_rate
  double boundary_inverse_density2 = 0.0;  // 1/d_b²
  // The transport form: v and c are carried to the shifted position to first order,
  // v += κ δx and c += (δx·∇)c, so a shifted particle takes the flow of where it lands.
  bool advects = false;
  // Δt of the run (set by the simulation): the energy budget's rate of the shift's work
  // divides the shift, which is O(Δt²), by it.
  double time_step = 0.0;

  // The factor of S in a step's δx = factor · S (m the particle mass).
  [[nodiscard]] double displacement_factor(double dt, double particle_mass) const {
    return relaxation_rate > 0.0 ? -dt * relaxation_rate / spacing : -dt * dt * background_pressure / particle_mass;
  }
};

}  // namespace vesph
