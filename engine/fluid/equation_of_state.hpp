#pragma once
// P = c_s²(ρ − ρ_ref), ρ = m d (MODEL.md §3). ρ_ref < ρ0 gives the background
// pressure that suppresses the tensile instability.
namespace vesph {

struct EquationOfState {
  double sound_speed2 = 0.0;      // c_s²
  double reference_density = 0.0; // ρ_ref
  double particle_mass = 0.0;     // m

  [[nodiscard]] double pressure(double number_density) const {
    return sound_speed2 * (particle_mass * number_density - reference_density);
  }
};

}  // namespace vesph
