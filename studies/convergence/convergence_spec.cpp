#include "studies/convergence/convergence_spec.hpp"

#include <algorithm>

#include "engine/scene/scene_error.hpp"

namespace vesph::studies {
namespace {

const std::vector<std::string> kExactQuantities = {
    "relative_viscosity", "viscosity", "first_normal_stress_difference", "second_normal_stress_difference",
    "mean_trace_c", "dissipation_relative_viscosity", "elastic_relative_viscosity"};
const std::vector<std::string> kStartupQuantities = {"shear_stress", "first_normal_stress_difference"};

bool contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

std::string joined(const std::vector<std::string>& list) {
  std::string s;
  for (const auto& x : list) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

nlohmann::json value_at_path(const nlohmann::json& scene, const std::string& path) {
  const nlohmann::json* node = &scene;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = path.find('.', begin);
    const std::string key = path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
    if (dot == std::string::npos) return *node;
    begin = dot + 1;
  }
}

ConvergenceSpec parse_convergence(const nlohmann::json& d, const nlohmann::json& base_scene) {
  static const std::vector<std::string> known = {"vary", "reference", "refine", "order", "quantities", "thresholds"};
  if (!d.is_object()) throw SceneError("convergence", "expected an object");
  for (auto it = d.begin(); it != d.end(); ++it)
    if (!contains(known, it.key())) throw SceneError("convergence." + it.key(), "unknown key");
  ConvergenceSpec c;

  if (!d.contains("vary") || !d["vary"].is_object() || d["vary"].empty())
    throw SceneError("convergence.vary",
                     "expected an object of dotted scene paths to lists of values, cheapest first");
  for (auto it = d["vary"].begin(); it != d["vary"].end(); ++it) {
    const std::string where = "convergence.vary." + it.key();
    if (!it.value().is_array() || it.value().size() < 2)
      throw SceneError(where, "expected a list of at least two values, cheapest first");
    Variation v{it.key(), {}};
    for (const auto& x : it.value()) v.values.push_back(x);
    const nlohmann::json base = value_at_path(base_scene, v.path);
    if (base.is_null())
      throw SceneError(where, "set " + v.path + " in the scene: its value there is the base that the other "
                                                "variations hold");
    if (std::find(v.values.begin(), v.values.end(), base) == v.values.end())
      throw SceneError(where, "the list must contain the base scene's value " + base.dump());
    c.vary.push_back(std::move(v));
  }

  if (!d.contains("reference") || !d["reference"].is_string())
    throw SceneError("convergence.reference", "expected \"exact\", \"startup_couette\" or \"richardson\"");
  const std::string ref = d["reference"].get<std::string>();
  if (ref == "exact") c.reference = ConvergenceReference::exact;
  else if (ref == "startup_couette") c.reference = ConvergenceReference::startup_couette;
  else if (ref == "richardson") c.reference = ConvergenceReference::richardson;
  else throw SceneError("convergence.reference", "expected \"exact\", \"startup_couette\" or \"richardson\", got \"" + ref + "\"");

  if (d.contains("refine")) {
    if (!d["refine"].is_string()) throw SceneError("convergence.refine", "expected a dotted scene path");
    c.refine = d["refine"].get<std::string>();
  }
  if (c.reference == ConvergenceReference::richardson) {
    if (c.refine.empty())
      throw SceneError("convergence.refine", "a Richardson reference needs the path extrapolated to zero, e.g. \"dx\"");
    const auto v = std::find_if(c.vary.begin(), c.vary.end(), [&](const Variation& x) { return x.path == c.refine; });
    if (v == c.vary.end()) throw SceneError("convergence.refine", "'" + c.refine + "' is not varied in convergence.vary");
    for (const auto& x : v->values)
      if (!x.is_number() || !(x.get<double>() > 0.0))
        throw SceneError("convergence.vary." + c.refine, "a refined parameter takes positive numbers");
  } else if (!c.refine.empty()) {
    throw SceneError("convergence.refine", "only a Richardson reference extrapolates");
  }
  if (d.contains("order")) {
    if (!d["order"].is_number() || !(d["order"].get<double>() > 0.0))
      throw SceneError("convergence.order", "expected a positive number");
    if (c.reference != ConvergenceReference::richardson)
      throw SceneError("convergence.order", "only a Richardson reference uses an order");
    c.order = d["order"].get<double>();
  }

  if (!d.contains("quantities") || !d["quantities"].is_array() || d["quantities"].empty())
    throw SceneError("convergence.quantities", "expected a non-empty list of summary quantities");
  for (const auto& q : d["quantities"]) {
    if (!q.is_string()) throw SceneError("convergence.quantities", "expected names, got " + q.dump());
    const std::string name = q.get<std::string>();
    if (c.reference == ConvergenceReference::exact && !contains(kExactQuantities, name))
      throw SceneError("convergence.quantities", "no exact value for '" + name + "'; exact ones: " + joined(kExactQuantities));
    if (c.reference == ConvergenceReference::startup_couette && !contains(kStartupQuantities, name))
      throw SceneError("convergence.quantities",
                       "the start-up reference gives '" + name + "' no history; it gives: " + joined(kStartupQuantities));
    c.quantities.push_back(name);
  }

  if (d.contains("thresholds")) {
    if (!d["thresholds"].is_array() || d["thresholds"].empty())
      throw SceneError("convergence.thresholds", "expected a list of relative errors, e.g. [0.01, 0.02, 0.05]");
    c.thresholds.clear();
    for (const auto& t : d["thresholds"]) {
      if (!t.is_number() || !(t.get<double>() > 0.0))
        throw SceneError("convergence.thresholds", "expected positive relative errors, got " + t.dump());
      c.thresholds.push_back(t.get<double>());
    }
  }

  // The references need the scene they apply to.
  const bool spheres = base_scene.contains("spheres");
  if (c.reference != ConvergenceReference::richardson && spheres)
    throw SceneError("convergence.reference", "no exact or 1-D reference exists with spheres: use \"richardson\"");
  if (c.reference == ConvergenceReference::startup_couette) {
    const nlohmann::json start = value_at_path(base_scene, "initial_velocity");
    if (start == "couette")
      throw SceneError("convergence.reference", "a start-up reference needs the fluid at rest at t = 0 "
                                                "(\"initial_velocity\": \"rest\")");
  }
  return c;
}

}  // namespace vesph::studies
