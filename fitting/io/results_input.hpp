#pragma once
// Reads what the suspension fits need from a study directory (its study.json,
// the format the study workbench writes) or from a CSV file.
#include <string>
#include <vector>

#include "fitting/suspension/dissipation_scaling.hpp"
#include "fitting/suspension/viscosity_law.hpp"

namespace vesph::fitting {

// CSV columns: volume_fraction, relative_viscosity[, relative_viscosity_stderr].
// Study: points' "spheres.volume_fraction" and statistics.relative_viscosity; when the
// study also sweeps De, the lowest De of each φ is used (the note says so).
PhiData read_phi_data(const std::string& path);

// CSV columns: deborah, <quantity>[, <quantity>_stderr][, volume_fraction] — one group per φ.
// Study: "fluid.polymer.deborah" and statistics.<quantity>, grouped by "spheres.volume_fraction".
std::vector<ScalingData> read_scaling_data(const std::string& path, const std::string& quantity);

}  // namespace vesph::fitting
