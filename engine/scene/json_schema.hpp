#pragma once
// A JSON Schema (draft 2020-12) generated from key tables, so that editors validate and
// complete scene and study files with exactly the keys, kinds and ranges vesph parses.
// Rules that join several keys or need the physics (dx divides the box, a ≥ 2dx, …) are
// not expressible there: `vesph validate` checks them.
#include <nlohmann/json.hpp>

#include <string>

#include "engine/scene/key_table.hpp"

namespace vesph {

// The schema of one table's objects, nested tables inlined. Without `required_keys` the
// required and exactly-one-of rules are left out: a study's base scene, which its sweeps
// complete, is checked for its keys and values only.
nlohmann::json object_schema(const KeyTable& table, bool required_keys);

// A whole document: `table`'s object schema with $schema, $id and title; a key of kind
// scene_or_file refers to `scene` under $defs (the base-scene form).
nlohmann::json document_schema(const KeyTable& table, const std::string& id, const std::string& title,
                               const KeyTable* scene = nullptr);

}  // namespace vesph
