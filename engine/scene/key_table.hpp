#pragma once
// The keys a JSON input object may hold: what each one is, its kind of value, its range,
// and which keys are required or exclusive. JsonReader reads an object only through its
// table (a key the table does not declare cannot be read), so the JSON Schema generated
// from the same tables (engine/scene/json_schema.hpp) describes exactly what is parsed.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vesph {

// The magnitudes an input number may have, in the file's own units: every number at most
// kLargestMagnitude, every positive scale at least kSmallestScale (json_reader.cpp says why).
inline constexpr double kLargestMagnitude = 1e15, kSmallestScale = 1e-15;

enum class KeyKind {
  number,        // any finite number within the magnitude limit
  positive,      // > 0
  non_negative,  // >= 0
  count,         // a non-negative integer
  boolean,
  string,
  choice,        // one of `choices`
  vector3,       // [x, y, z]
  rows3,         // [[x, y, z], ...], at least one row
  object,        // a nested object read through `object_keys`
  path_lists,    // {"dotted.scene.path": [values, ...], ...}: sweeps and variations
  string_list,   // ["name", ...], at least one
  positive_list, // [x, ...], every x > 0, at least one
  scene_or_file, // a scene object, or the path of a scene file relative to this file
};

struct KeyTable;

struct Key {
  std::string name;
  KeyKind kind;
  std::string description;                // meaning, symbol, unit and default
  std::vector<std::string> choices = {};  // KeyKind::choice: the allowed values
  const KeyTable* object_keys = nullptr;  // KeyKind::object: the nested object's table
  std::optional<double> maximum = {};     // an upper bound, inclusive
  bool maximum_exclusive = false;         // the bound itself excluded
  std::string why_maximum = {};           // the bound's reason, for the error message
  std::size_t min_items = 1;              // list kinds: the fewest entries
};

struct KeyTable {
  std::string description;
  std::vector<Key> keys;
  std::vector<std::string> required = {};                     // must be present
  std::vector<std::vector<std::string>> exactly_one_of = {};  // each group: one and only one present
  std::vector<std::vector<std::string>> at_most_one_of = {};  // each group: not two present

  [[nodiscard]] const Key* find(std::string_view name) const {
    for (const Key& k : keys)
      if (k.name == name) return &k;
    return nullptr;
  }
};

}  // namespace vesph
