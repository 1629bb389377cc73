#pragma once
#include <string>

#include "engine/scene/scene_spec.hpp"

namespace vesph {
// The resolved scene (every default filled in, λ from De resolved) as JSON
// text that parse_scene_text() accepts again.
std::string resolved_scene_json(const SceneSpec& spec);
}  // namespace vesph
