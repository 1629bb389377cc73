#pragma once
// The keys of a study's "convergence" section (engine/scene/key_table.hpp).
#include "engine/scene/key_table.hpp"

namespace vesph::studies {

const KeyTable& convergence_keys();

}  // namespace vesph::studies
