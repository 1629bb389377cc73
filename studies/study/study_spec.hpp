#pragma once
// A study file: a base scene plus sweeps (a product over dotted scene paths), a
// zipped group of paired lists, and an ensemble of random configurations.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "studies/convergence/convergence_spec.hpp"

namespace vesph::studies {

struct Sweep {
  std::string path;                    // dotted scene path, e.g. "fluid.polymer.deborah"
  std::vector<nlohmann::json> values;  // one per point along this axis
};

struct StudySpec {
  std::string name;
  nlohmann::json scene;                 // the base scene (inline, or read from the path given)
  std::vector<Sweep> sweeps;            // each its own axis of the product
  std::vector<Sweep> zip;               // one axis: the i-th values of every list go together
  std::size_t members = 1;              // ensemble members per point
  std::uint64_t seed = 1;               // member m gets spheres.seed = seed + m
  // "kind": "convergence": each point of the sweeps is run once per numerical
  // variation, and errors against a reference are reported.
  std::optional<ConvergenceSpec> convergence;
};

// True when the JSON object is a study (has "study" and "scene") rather than a scene.
bool is_study(const nlohmann::json& document);

// Strict parse: unknown keys, empty sweeps, unequal zip lengths, a bad ensemble are
// errors (SceneError naming the key). `directory` resolves a scene given as a path.
StudySpec parse_study(const nlohmann::json& document, const std::string& directory);

}  // namespace vesph::studies
