#pragma once
// Valid scenes that the measurements say will run badly: said before they run,
// never silently changed.
#include <string>
#include <vector>

#include "engine/scene/scene_spec.hpp"

namespace vesph {

// Each warning names the keys to change: the weakly compressible matrix against
// the polymer stress, ρ0c_s² below 10 N1 (N1 = 2η_pλγ̇², the matrix's steady
// value; near spheres it is larger: single-sphere runs at De = 2 with
// ρ0c_s²/N1 = 3.9 left ρ0(1 ± 0.3) and stopped, at 16 they ran); a Mach number
// V_w/c_s above 0.3; a given c_s whose measured bias on a sphere's η_r exceeds
// 1 % (sound_speed_choice.hpp); experimental numerics.
std::vector<std::string> scene_warnings(const SceneSpec& spec);

}  // namespace vesph
