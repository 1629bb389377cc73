#pragma once
// The dimension of every quantity vesph writes, in the scene's own units (whatever mass M,
// length L and time T the scene file was written in): the `units` attribute of each dataset
// of run.h5 and study.h5. One table, by name, longest matching prefix first.
#include <array>
#include <string>
#include <string_view>
#include <utility>

namespace vesph {

// (name or prefix ending in '*', units)
inline constexpr std::array<std::pair<std::string_view, std::string_view>, 44> kQuantityUnits{{
    {"time", "T"},
    {"strain", "1"},
    {"wall_force_*", "M L T^-2"},
    {"shear_stress", "M L^-1 T^-2"},
    {"polymer_shear_stress", "M L^-1 T^-2"},
    {"first_normal_stress_difference", "M L^-1 T^-2"},
    {"second_normal_stress_difference", "M L^-1 T^-2"},
    {"viscosity", "M L^-1 T^-1"},
    {"relative_viscosity*", "1"},
    {"dissipation_relative_viscosity", "1"},
    {"shifting_relative_viscosity", "1"},
    {"elastic_relative_viscosity", "1"},
    {"kinetic_energy", "M L^2 T^-2"},
    {"min_density", "M L^-3"},
    {"max_density", "M L^-3"},
    {"fluid_volume_fraction", "1"},
    {"mean_trace_c", "1"},
    {"mean_conformation_excess", "1"},
    {"mean_elastic_dissipation", "M L^-1 T^-3"},
    {"min_conformation_eigenvalue", "1"},
    {"mean_spin_over_shear_rate", "1"},
    {"sample_min_gap", "L"},
    {"energy_*", "M L^-1 T^-2 (energy per unit box volume)"},
    {"rate_*", "M L^-1 T^-3 (power per unit box volume)"},
    {"power_*", "M L^-1 T^-3 (power per unit box volume)"},
    {"dissipation_*", "M L^-1 T^-3 (power per unit box volume)"},
    {"sphere_hydrodynamic_force*", "M L T^-2"},
    {"sphere_hydrodynamic_torque*", "M L^2 T^-2"},
    {"position", "L"},
    {"velocity", "L T^-1"},
    {"spin", "T^-1"},
    {"hydrodynamic_force", "M L T^-2"},
    {"hydrodynamic_torque", "M L^2 T^-2"},
    {"number_density", "L^-3"},
    {"conformation", "1"},
    {"kind", "1 (0 fluid, 1 bottom wall, 2 top wall, 3 sphere boundary)"},
    {"viscous_dissipation", "M L^-1 T^-3"},
    {"elastic_dissipation", "M L^-1 T^-3"},
    {"elastic_dissipation_over_*", "1"},
    {"flow_type", "1"},
    {"extension_rate", "T^-1"},
    {"extension_rate_squared", "T^-2"},
    {"trace_c", "1"},
    {"*_edges", "L"},
}};

// The units of `name` (the last component of a dataset path); "see README" when unlisted.
[[nodiscard]] inline std::string units_of(std::string_view name) {
  std::string_view best;
  std::size_t best_length = 0;
  bool exact = false;
  for (const auto& [pattern, units] : kQuantityUnits) {
    if (pattern == name) return std::string(units);
    if (exact) continue;
    if (pattern.front() == '*') {
      const std::string_view tail = pattern.substr(1);
      if (name.size() >= tail.size() && name.substr(name.size() - tail.size()) == tail && tail.size() > best_length)
        best = units, best_length = tail.size();
    } else if (pattern.back() == '*') {
      const std::string_view head = pattern.substr(0, pattern.size() - 1);
      if (name.substr(0, head.size()) == head && head.size() > best_length) best = units, best_length = head.size();
    }
  }
  return best_length > 0 ? std::string(best) : std::string("see README (Output)");
}

}  // namespace vesph
