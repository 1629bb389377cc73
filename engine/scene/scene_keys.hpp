#pragma once
// The scene file's keys (engine/scene/key_table.hpp): the tables scene_parse.cpp and
// sphere_parse.cpp read through, and the JSON Schema is generated from.
#include "engine/scene/key_table.hpp"

namespace vesph {

const KeyTable& scene_keys();

}  // namespace vesph
