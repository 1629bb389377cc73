#pragma once
// The keys of a study file (engine/scene/key_table.hpp); its scene is a scene file's
// object (engine/scene/scene_keys.hpp) that the sweeps complete.
#include "engine/scene/key_table.hpp"

namespace vesph::studies {

const KeyTable& study_keys();

}  // namespace vesph::studies
