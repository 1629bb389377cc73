#pragma once
#include "engine/scene/json_reader.hpp"
#include "engine/scene/scene_spec.hpp"

namespace vesph {

// Reads the "spheres" block against the already-parsed box, lattice and walls, and
// resolves the placement into explicit centres (so the resolved scene replays exactly).
SphereSpec parse_spheres(JsonReader& spheres, const SceneSpec& scene);

}  // namespace vesph
