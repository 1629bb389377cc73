#pragma once
// Valid scenes that the measurements say will run badly: said before they run,
// never silently changed.
#include <string>
#include <vector>

#include "engine/scene/scene_spec.hpp"

namespace vesph {

// Each warning names the keys to change. Today one: the weakly compressible
// matrix against the polymer stress, ρ0c_s² below 10 N1 (N1 = 2η_pλγ̇², the
// matrix's steady value; near spheres it is larger). Single-sphere runs at
// De = 2 with ρ0c_s²/N1 = 3.9 left ρ0(1 ± 0.3) and stopped (results/README.md,
// convergence studies); at 16 they ran.
std::vector<std::string> scene_warnings(const SceneSpec& spec);

}  // namespace vesph
