// The key tables are the one description of what scene and study files may hold: the
// parsers read only through them, and the JSON Schema is generated from them. These tests
// hold the parsers and the tables together: a key read but not declared (or with another
// kind) is a logic error; every declared key is read by the parser (a scene holding every
// key parses); and each table is complete enough to document (descriptions, choices).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <set>

#include "engine/scene/json_reader.hpp"
#include "engine/scene/json_schema.hpp"
#include "engine/scene/scene_error.hpp"
#include "engine/scene/scene_keys.hpp"
#include "engine/scene/scene_spec.hpp"
#include "studies/study/study_keys.hpp"
#include "studies/study/study_spec.hpp"

namespace vesph {
namespace {

using nlohmann::json;

const KeyTable& toy_table() {
  static const KeyTable t{"toy",
                          {{"length", KeyKind::positive, "a length"},
                           {"mode", KeyKind::choice, "a mode", {"fast", "slow"}},
                           {"a", KeyKind::number, "one of two"},
                           {"b", KeyKind::number, "the other"},
                           {"fraction", KeyKind::non_negative, "at most 1", {}, nullptr, 1.0}},
                          {"length"},
                          {},
                          {{"a", "b"}}};
  return t;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(KeyTable, TheReaderReadsOnlyDeclaredKeysWithTheirDeclaredKind) {
  const json j = {{"length", 2.0}, {"mode", "fast"}};
  JsonReader r(j, "toy", toy_table());
  EXPECT_THROW((void)r.has("width"), std::logic_error);             // not declared
  EXPECT_THROW((void)r.number("length"), std::logic_error);         // declared positive
  EXPECT_THROW((void)r.unsigned_integer("mode"), std::logic_error);  // declared a choice
  EXPECT_EQ(r.positive("length"), 2.0);
  EXPECT_EQ(r.choice("mode", "slow"), "fast");
  EXPECT_NO_THROW(r.finish());
}

TEST(KeyTable, RequiredExclusiveBoundedAndUnknownKeysAreErrorsNamingTheKey) {
  EXPECT_NE(error_of([] { JsonReader(json{{"mode", "fast"}}, "toy", toy_table()); }).find("'toy.length': required"),
            std::string::npos);
  EXPECT_NE(error_of([] { JsonReader(json{{"length", 1}, {"a", 1}, {"b", 2}}, "toy", toy_table()); }).find("'toy.b'"),
            std::string::npos);
  // The reader keeps a reference to its object: each one outlives its reader.
  const json too_large = {{"length", 1}, {"fraction", 1.5}}, medium = {{"length", 1}, {"mode", "medium"}},
             misspelt = {{"length", 1}, {"lenght", 2}};
  EXPECT_NE(error_of([&] {
              JsonReader r(too_large, "toy", toy_table());
              (void)r.non_negative("fraction");
            }).find("at most 1"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              JsonReader r(medium, "toy", toy_table());
              (void)r.choice("mode", "fast");
            }).find("\"fast\", \"slow\""),
            std::string::npos);
  const std::string unknown = error_of([&] {
    JsonReader r(misspelt, "toy", toy_table());
    (void)r.positive("length");
    r.finish();
  });
  EXPECT_NE(unknown.find("'toy.lenght': unknown key; known here: length, mode, a, b, fraction"), std::string::npos)
      << unknown;
}

// Every key of every table, as dotted paths.
void collect(const KeyTable& t, const std::string& prefix, std::set<std::string>& out) {
  for (const Key& k : t.keys) {
    const std::string path = prefix.empty() ? k.name : prefix + "." + k.name;
    out.insert(path);
    EXPECT_FALSE(k.description.empty()) << path << " has no description";
    if (k.kind == KeyKind::choice) EXPECT_FALSE(k.choices.empty()) << path << " offers no choices";
    EXPECT_EQ(k.kind == KeyKind::object, k.object_keys != nullptr) << path;
    if (k.object_keys) collect(*k.object_keys, path, out);
  }
  auto declared = [&](const std::string& name) { return t.find(name) != nullptr; };
  for (const auto& r : t.required) EXPECT_TRUE(declared(r)) << prefix << ": required " << r << " is not declared";
  for (const auto* groups : {&t.exactly_one_of, &t.at_most_one_of})
    for (const auto& g : *groups)
      for (const auto& name : g) EXPECT_TRUE(declared(name)) << prefix << ": " << name << " is not declared";
}

void paths_in(const json& j, const std::string& prefix, std::set<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    out.insert(path);
    if (it.value().is_object()) paths_in(it.value(), path, out);
  }
}

// Scenes that together hold every declared key; each one parses, so no declared key is
// left unread by the parser (finish() would name it).
std::vector<json> scenes_with_every_key() {
  const json base = json::parse(R"({
    "$schema": "scene.schema.json",
    "box": [2.0, 2.0, 2.0], "dx": 0.1, "cutoff": 0.4, "boundaries": "walls",
    "fluid": {"density": 1, "solvent_viscosity": 1, "sound_speed": 20, "reference_density": 0.9,
              "polymer": {"viscosity": 0.5, "relaxation_time": 1}},
    "shear_rate": 1, "initial_velocity": "couette", "initial_disorder": 0.2, "initial_disorder_seed": 2,
    "run": {"strain": 1, "average_from_strain": 0.5, "sample_every_strain": 0.1, "checkpoint_every_strain": 0.5,
            "snapshot_every_strain": 0.5},
    "numerics": {"integrator": "velocity-verlet", "conformation": "log", "time_step_safety": 0.9, "time_step": 1e-4,
                 "neighbour_skin": 0.1, "no_slip": "floored", "no_slip_floor": 0.25,
                 "boundary_pressure": "background", "particle_shifting": 0.5,
                 "background_pressure_form": "momentum", "viscous_calibration": "sliding_lattice"},
    "spheres": {"radius": 0.25, "placement": "random", "count": 2, "seed": 3, "placement_gap": 0.1,
                "wall_clearance": 0.1, "motion": "free", "body_pairs": true,
                "lubrication": {"enabled": true, "normal_cutoff": 0.4, "tangential_cutoff": 0.1, "min_gap": 1e-5,
                                "viscosity": "total", "sweep_tolerance": 0.01},
                "repulsion": {"enabled": true, "magnitude": 2.0, "range": 0.001}}})");
  json by_time = base;
  by_time["run"] = {{"time", 1}, {"average_from_time", 0.5}, {"sample_every_time", 0.1},
                    {"checkpoint_every_time", 0.5}, {"snapshot_every_time", 0.5}};
  by_time["fluid"]["polymer"] = {{"viscosity", 0.5}, {"deborah", 1}};
  by_time["fluid"].erase("sound_speed");  // left to the engine
  by_time["fluid"].erase("reference_density");
  by_time["fluid"]["background_pressure"] = 5.0;  // P0 held whatever the chosen c_s
  by_time["spheres"].erase("count");
  by_time["spheres"]["volume_fraction"] = 0.01;
  by_time["spheres"]["repulsion"] = {{"shear_rate_star", 1.27}};
  json spinning = base;
  spinning["spheres"] = {{"radius", 0.25}, {"placement", "explicit"}, {"positions", {{1, 1, 1}}},
                         {"motion", "spinning"}, {"spin", {0, 1, 0}}};
  json translating = base;
  translating["spheres"] = {{"radius", 0.25}, {"placement", "center"}, {"motion", "translating"},
                            {"velocities", {{0.1, 0, 0}}}};
  json giesekus = base, fene = base;
  giesekus["fluid"]["polymer"]["model"] = "giesekus";
  giesekus["fluid"]["polymer"]["mobility"] = 0.2;
  fene["fluid"]["polymer"]["model"] = "fene-p";
  fene["fluid"]["polymer"]["extensibility"] = 100;
  json shifted_at_a_rate = base;  // the transport form with its own shift rate: no P0 beside it
  shifted_at_a_rate["fluid"].erase("reference_density");
  shifted_at_a_rate["numerics"].erase("particle_shifting");
  shifted_at_a_rate["numerics"]["background_pressure_form"] = "transport";
  shifted_at_a_rate["numerics"]["shift_rate"] = 20;
  return {base, by_time, spinning, translating, giesekus, fene, shifted_at_a_rate};
}

TEST(KeyTable, EverySceneKeyIsDocumentedAndReadByTheParser) {
  std::set<std::string> declared, used;
  collect(scene_keys(), "", declared);
  for (const json& scene : scenes_with_every_key()) {
    EXPECT_NO_THROW((void)parse_scene_text(scene.dump())) << error_of([&] { (void)parse_scene_text(scene.dump()); });
    paths_in(scene, "", used);
  }
  for (const auto& path : declared) EXPECT_TRUE(used.count(path)) << path << " is declared but no test scene holds it";
}

TEST(KeyTable, EveryStudyKeyIsDocumentedAndReadByTheParser) {
  std::set<std::string> declared, used;
  collect(studies::study_keys(), "", declared);
  const json sweep = json::parse(R"({"$schema": "study.schema.json", "study": "keys", "description": "every key",
    "kind": "sweep", "scene": {"box": [1, 1, 1], "dx": 0.1, "fluid": {"density": 1, "solvent_viscosity": 1,
    "sound_speed": 20}, "shear_rate": 1, "run": {"strain": 1}}, "sweep": {"fluid.sound_speed": [20, 30]},
    "zip": {"shear_rate": [1, 2], "fluid.density": [1, 2]}, "ensemble": {"members": 2, "seed": 5}})");
  const json convergence = json::parse(R"({"study": "keys", "kind": "convergence", "scene": {"box": [1, 1, 1],
    "dx": 0.1, "fluid": {"density": 1, "solvent_viscosity": 1, "sound_speed": 20}, "shear_rate": 1,
    "run": {"strain": 1}}, "convergence": {"vary": {"dx": [0.1, 0.05, 0.025]}, "reference": "richardson",
    "refine": "dx", "order": 2, "quantities": ["relative_viscosity"], "thresholds": [0.01, 0.05]}})");
  for (const json& study : {sweep, convergence}) {
    EXPECT_NO_THROW((void)studies::parse_study(study, "."));
    paths_in(study, "", used);
  }
  for (const auto& path : declared)
    if (path.rfind("scene.", 0) != 0) EXPECT_TRUE(used.count(path)) << path << " is declared but no test study holds it";
}

// The schema carries what the tables say: no other keys, the required ones, the ranges,
// the choices, and a base scene in a study that need not be complete.
TEST(KeyTable, TheSchemaIsTheTables) {
  const json scene = document_schema(scene_keys(), "scene", "scene");
  EXPECT_EQ(scene["additionalProperties"], false);
  EXPECT_EQ(scene["required"], json({"box", "dx", "fluid", "run"}));
  EXPECT_EQ(scene["properties"]["dx"]["exclusiveMinimum"], 0.0);
  EXPECT_EQ(scene["properties"]["numerics"]["properties"]["time_step_safety"]["maximum"], 1.0);
  EXPECT_EQ(scene["properties"]["numerics"]["properties"]["no_slip"]["enum"], json({"capped", "floored"}));
  EXPECT_EQ(scene["properties"]["spheres"]["properties"]["volume_fraction"]["maximum"], kRandomClosePacking);
  EXPECT_EQ(scene["properties"]["run"]["allOf"][0]["oneOf"].size(), 2u);
  const json study = document_schema(studies::study_keys(), "study", "study", &scene_keys());
  EXPECT_EQ(study["required"], json({"study", "scene"}));
  EXPECT_FALSE(study["$defs"]["scene"].contains("required"));
  EXPECT_FALSE(study["$defs"]["scene"]["properties"]["fluid"].contains("required"));
  EXPECT_EQ(study["$defs"]["scene"]["additionalProperties"], false);
}

}  // namespace
}  // namespace vesph
