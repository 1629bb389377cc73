#pragma once
// Small scenes for the physics tests, written as JSON so that they go through
// the same parser and validation as a user's file.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "engine/scene/scene_spec.hpp"
#include "engine/system/system.hpp"

namespace vesph::test {

struct CouetteCase {
  double length = 1.0;  // L_z
  double dx = 0.05;
  double density = 1.0;
  double solvent_viscosity = 1.0;
  double polymer_viscosity = 0.0;  // 0 ⇒ Newtonian
  double relaxation_time = 0.0;
  double shear_rate = 1.0;
  double sound_speed = 10.0;
  double reference_density_ratio = 0.9;  // ρ_ref/ρ0; 0: left to the scene default
  std::string initial_velocity = "rest";
  std::string conformation = "direct";
  double duration = 1.0;
  double average_from = 0.5;
  double sample_every = 0.01;
  double time_step_safety = 1.0;
  std::string no_slip;  // numerics.no_slip; empty: the scene default
  std::string form;     // numerics.background_pressure_form; empty: the scene default
  std::string polymer_keys;  // more keys of fluid.polymer, e.g. "\"model\": \"giesekus\", \"mobility\": 0.3"

  [[nodiscard]] std::string json() const {
    const double cutoff = 4.0 * dx, side = 2.0 * cutoff;
    std::string polymer;
    if (polymer_viscosity > 0.0)
      polymer = ", \"polymer\": {\"viscosity\": " + num(polymer_viscosity) +
                ", \"relaxation_time\": " + num(relaxation_time) +
                (polymer_keys.empty() ? std::string() : ", " + polymer_keys) + "}";
    return "{\"box\": [" + num(side) + ", " + num(side) + ", " + num(length) + "], \"dx\": " + num(dx) +
           ", \"cutoff\": " + num(cutoff) + ", \"fluid\": {\"density\": " + num(density) +
           ", \"solvent_viscosity\": " + num(solvent_viscosity) + ", \"sound_speed\": " + num(sound_speed) +
           (reference_density_ratio > 0.0 ? ", \"reference_density\": " + num(reference_density_ratio * density) : std::string()) +
           polymer + "}, \"shear_rate\": " + num(shear_rate) + ", \"initial_velocity\": \"" + initial_velocity +
           "\", \"run\": {\"time\": " + num(duration) + ", \"average_from_time\": " + num(average_from) +
           ", \"sample_every_time\": " + num(sample_every) + "}, \"numerics\": {\"conformation\": \"" +
           conformation + "\", \"time_step_safety\": " + num(time_step_safety) +
           (no_slip.empty() ? std::string() : ", \"no_slip\": \"" + no_slip + "\"") +
           (form.empty() ? std::string() : ", \"background_pressure_form\": \"" + form + "\"") + "}}";
  }
  [[nodiscard]] SceneSpec spec() const { return parse_scene_text(json()); }
  [[nodiscard]] double wall_speed() const { return 0.5 * shear_rate * length; }

  static std::string num(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
  }
};

// The strongly elastic start-up the start-up tests share: L = 1, dx = L/20, β = 0.2, De = 1
// (λ 0.5, γ̇ 2, V = 1), c_s 20, walls started from rest.
inline CouetteCase elastic_startup_case() {
  CouetteCase c;
  c.solvent_viscosity = 0.2;
  c.polymer_viscosity = 0.8;
  c.relaxation_time = 0.5;
  c.shear_rate = 2.0;
  c.sound_speed = 20.0;
  return c;
}

// Average of f(i) over the fluid particles of each lattice layer (bins of dx in z).
inline std::vector<double> layer_average(const System& s, const std::function<double(std::size_t)>& f) {
  const int layers = static_cast<int>(std::lround(s.box().length.z() / s.spec.dx));
  std::vector<double> sum(layers, 0.0), count(layers, 0.0);
  for (std::size_t i = 0; i < s.particles.fluid_count; ++i) {
    const int k = std::clamp(static_cast<int>(std::floor(s.particles.position[i].z() / s.spec.dx)), 0, layers - 1);
    sum[k] += f(i);
    count[k] += 1.0;
  }
  for (int k = 0; k < layers; ++k) sum[k] /= std::max(count[k], 1.0);
  return sum;
}

inline double layer_height(const System& s, int k) { return (k + 0.5) * s.spec.dx; }

}  // namespace vesph::test
