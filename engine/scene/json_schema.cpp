#include "engine/scene/json_schema.hpp"

namespace vesph {
namespace {

using nlohmann::json;

json number_schema(double minimum, bool exclusive_minimum, const Key& k) {
  json s = {{"type", "number"}};
  s[exclusive_minimum ? "exclusiveMinimum" : "minimum"] = minimum;
  if (k.maximum) s[k.maximum_exclusive ? "exclusiveMaximum" : "maximum"] = *k.maximum;
  else s["maximum"] = kLargestMagnitude;
  return s;
}

json value_schema(const Key& k, bool required_keys) {
  const json any_number = {{"type", "number"}, {"minimum", -kLargestMagnitude}, {"maximum", kLargestMagnitude}};
  json s;
  switch (k.kind) {
    case KeyKind::number: s = number_schema(-kLargestMagnitude, false, k); break;
    case KeyKind::positive: s = number_schema(0.0, true, k); break;
    case KeyKind::non_negative: s = number_schema(0.0, false, k); break;
    case KeyKind::count: s = {{"type", "integer"}, {"minimum", 0}}; break;
    case KeyKind::boolean: s = {{"type", "boolean"}}; break;
    case KeyKind::string: s = {{"type", "string"}}; break;
    case KeyKind::choice: s = {{"enum", k.choices}}; break;
    case KeyKind::vector3: s = {{"type", "array"}, {"items", any_number}, {"minItems", 3}, {"maxItems", 3}}; break;
    case KeyKind::rows3:
      s = {{"type", "array"},
           {"minItems", 1},
           {"items", {{"type", "array"}, {"items", any_number}, {"minItems", 3}, {"maxItems", 3}}}};
      break;
    case KeyKind::object: s = object_schema(*k.object_keys, required_keys); break;
    case KeyKind::path_lists:
      s = {{"type", "object"},
           {"minProperties", 1},
           {"propertyNames", {{"pattern", "^[^.]+(\\.[^.]+)*$"}}},
           {"additionalProperties", {{"type", "array"}, {"minItems", k.min_items}}}};
      break;
    case KeyKind::string_list:
      s = {{"type", "array"}, {"items", {{"type", "string"}}}, {"minItems", k.min_items}};
      break;
    case KeyKind::positive_list: {
      json item = number_schema(0.0, true, k);
      s = {{"type", "array"}, {"items", item}, {"minItems", k.min_items}};
      break;
    }
    case KeyKind::scene_or_file: s = {{"oneOf", json::array({{{"$ref", "#/$defs/scene"}}, {{"type", "string"}}})}}; break;
  }
  s["description"] = k.description;
  return s;
}

}  // namespace

json object_schema(const KeyTable& table, bool required_keys) {
  json properties = json::object();
  for (const Key& k : table.keys) properties[k.name] = value_schema(k, required_keys);
  json s = {{"type", "object"}, {"description", table.description}, {"properties", properties},
            {"additionalProperties", false}};
  auto not_two_of = [](const std::vector<std::string>& group) {
    json pairs = json::array();
    for (std::size_t a = 0; a < group.size(); ++a)
      for (std::size_t b = a + 1; b < group.size(); ++b) pairs.push_back({{"required", {group[a], group[b]}}});
    return json{{"not", {{"anyOf", pairs}}}};
  };
  json all_of = json::array();
  if (required_keys && !table.required.empty()) s["required"] = table.required;
  for (const auto& group : table.exactly_one_of) {
    if (!required_keys) {  // a base scene may leave the key to a sweep, but not give two
      all_of.push_back(not_two_of(group));
      continue;
    }
    json one_of = json::array();
    for (const auto& key : group) one_of.push_back({{"required", {key}}});
    all_of.push_back({{"oneOf", one_of}});
  }
  for (const auto& group : table.at_most_one_of) all_of.push_back(not_two_of(group));
  if (!all_of.empty()) s["allOf"] = all_of;
  return s;
}

json document_schema(const KeyTable& table, const std::string& id, const std::string& title, const KeyTable* scene) {
  json s = object_schema(table, true);
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  s["$id"] = id;
  s["title"] = title;
  if (scene) s["$defs"] = {{"scene", object_schema(*scene, false)}};
  return s;
}

}  // namespace vesph
