#pragma once
// The run's own time-series columns, as a (name, value) table chosen from the scene: time,
// strain, the wall force and the shear stress and viscosities it gives, the volume
// averages, and for Oldroyd-B the polymer stress differences and conformation statistics.
#include <vector>

#include "engine/observe/observer.hpp"

namespace vesph {

// The shear stress σ_xz the walls exert, from the sample's mean wall forces: the top wall
// pushes the fluid along +x, the bottom one along −x, and their average with sign is
// F_x = σ_xz L_x L_y.
[[nodiscard]] inline double wall_shear_stress(const WallForces& mean, const Box& box) {
  return 0.5 * (mean.top.x() - mean.bottom.x()) / (box.length.x() * box.length.y());
}

std::vector<Column> run_columns(const System& system);

}  // namespace vesph
