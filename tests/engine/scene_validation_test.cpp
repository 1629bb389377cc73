// Every rejected scene names the offending key.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/run/simulation.hpp"
#include "engine/scene/scene_error.hpp"
#include "engine/scene/scene_json.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/scene/scene_warnings.hpp"

namespace vesph {
namespace {

nlohmann::json valid_scene() {
  return nlohmann::json::parse(R"({
    "box": [0.8, 0.8, 2.0], "dx": 0.1, "cutoff": 0.4,
    "fluid": { "density": 1.0, "solvent_viscosity": 5.75, "sound_speed": 42.3, "reference_density": 0.9,
               "polymer": { "viscosity": 2.71, "relaxation_time": 9.8 } },
    "shear_rate": 0.051, "initial_velocity": "couette",
    "run": { "strain": 10, "average_from_strain": 5, "sample_every_strain": 0.05 },
    "numerics": { "integrator": "velocity-verlet", "conformation": "direct" } })");
}

std::string error_key(const nlohmann::json& scene) {
  try {
    parse_scene_text(scene.dump());
  } catch (const SceneError& e) {
    return e.key();
  }
  return "<accepted>";
}

TEST(SceneValidation, AcceptsTheDocumentedExample) {
  const SceneSpec s = parse_scene_text(valid_scene().dump());
  EXPECT_DOUBLE_EQ(s.fluid.polymer->relaxation_time, 9.8);
  EXPECT_NEAR(s.run.duration, 10 / 0.051, 1e-9);
  EXPECT_NEAR(s.wall_speed(), 0.051, 1e-12);
}

TEST(SceneValidation, WarnsWhenThePolymerStressRivalsTheMatrixStiffness) {
  EXPECT_TRUE(scene_warnings(parse_scene_text(valid_scene().dump())).empty());  // ρ0c_s²/N1 ≈ 1.3e4
  // The single-sphere convergence study's De = 2 scene at c_s = 8.46 (ρ0c_s²/N1 = 3.9),
  // which stopped at the density bound, and at its base c_s = 16.92 (15.6), which ran.
  auto j = valid_scene();
  j["shear_rate"] = 1.692;
  j["fluid"]["polymer"].erase("relaxation_time");
  j["fluid"]["polymer"]["deborah"] = 2.0;
  j["fluid"]["sound_speed"] = 8.46;
  const auto warnings = scene_warnings(parse_scene_text(j.dump()));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("fluid.sound_speed", 0), 0u);
  EXPECT_NE(warnings[0].find("3.9 times"), std::string::npos) << warnings[0];
  j["fluid"]["sound_speed"] = 16.92;
  EXPECT_TRUE(scene_warnings(parse_scene_text(j.dump())).empty());
  j["fluid"].erase("polymer");
  j["fluid"]["sound_speed"] = 6.0;  // Ma = V_w/c_s = 0.28
  EXPECT_TRUE(scene_warnings(parse_scene_text(j.dump())).empty());  // Newtonian: no polymer stress
  // Far too compressible (Ma = 1.7) is named, even for a Newtonian matrix.
  j["fluid"]["sound_speed"] = 1.0;
  const auto mach = scene_warnings(parse_scene_text(j.dump()));
  ASSERT_EQ(mach.size(), 1u);
  EXPECT_NE(mach[0].find("Ma = V_w/c_s = 1.69"), std::string::npos) << mach[0];
}

TEST(SceneValidation, DeborahReplacesTheRelaxationTime) {
  auto j = valid_scene();
  j["fluid"]["polymer"].erase("relaxation_time");
  j["fluid"]["polymer"]["deborah"] = 0.5;
  EXPECT_NEAR(parse_scene_text(j.dump()).fluid.polymer->relaxation_time, 0.5 / 0.051, 1e-9);
}

// A duplicate key is an error naming it (the JSON library would keep the last one), and
// absurd nesting is refused before anything recursive sees it (it crashed building the
// error message before).
TEST(SceneValidation, DuplicateKeysAndDeepNestingAreRefusedNamingWhat) {
  const std::string base = valid_scene().dump();
  auto message = [](const std::string& text) -> std::string {
    try {
      (void)parse_scene_text(text);
    } catch (const SceneError& e) {
      return e.what();
    }
    return "accepted";
  };
  std::string twice = base;
  twice.insert(1, R"("dx": 0.2, )");
  EXPECT_NE(message(twice).find("'dx'"), std::string::npos) << message(twice);
  std::string nested = base;
  nested.insert(nested.find("\"solvent_viscosity\""), R"("density": 2.0, )");
  EXPECT_NE(message(nested).find("fluid.density"), std::string::npos) << message(nested);
  std::string deep = base;
  const std::size_t at = deep.find("[0.8");
  deep.insert(at, std::string(100000, '['));
  deep.insert(deep.find(']', at + 100000), std::string(100000, ']'));
  EXPECT_NE(message(deep).find("nests deeper than 64"), std::string::npos) << message(deep).substr(0, 200);
}

// A sample interval far below the time step forced Δt down to it and the run never
// ended; it is refused naming the key.
TEST(SceneValidation, SamplingFasterThanTheTimeStepIsRefused) {
  auto j = valid_scene();
  j["run"]["sample_every_strain"] = 1e-12;
  try {
    Simulation sim(parse_scene_text(j.dump()));
    ADD_FAILURE() << "accepted a sample interval of 1e-12";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("run.sample_every_strain"), std::string::npos) << e.what();
  }
}

// s_c^n defaults to one lattice spacing (results/lubrication/); a given value is kept.
TEST(SceneValidation, LubricationNormalCutoffDefaultsToOneLatticeSpacing) {
  auto j = valid_scene();
  j["spheres"] = {{"radius", 0.25}, {"count", 1}, {"placement", "center"}};
  const SceneSpec s = parse_scene_text(j.dump());
  EXPECT_DOUBLE_EQ(s.spheres->lubrication.normal_cutoff, s.dx / s.spheres->radius);
  j["spheres"]["lubrication"] = {{"normal_cutoff", 0.4}};
  EXPECT_EQ(parse_scene_text(j.dump()).spheres->lubrication.normal_cutoff, 0.4);
  j["spheres"]["lubrication"] = {{"enabled", true}};
  EXPECT_DOUBLE_EQ(parse_scene_text(j.dump()).spheres->lubrication.normal_cutoff, s.dx / s.spheres->radius);
}

TEST(SceneValidation, NewtonianSceneHasNoPolymer) {
  auto j = valid_scene();
  j["fluid"].erase("polymer");
  EXPECT_FALSE(parse_scene_text(j.dump()).fluid.polymer.has_value());
}

TEST(SceneValidation, ResolvedSceneParsesBackToTheSameScene) {
  const SceneSpec a = parse_scene_text(valid_scene().dump());
  const SceneSpec b = parse_scene_text(resolved_scene_json(a));
  EXPECT_EQ(b.box.length, a.box.length);
  EXPECT_DOUBLE_EQ(b.run.duration, a.run.duration);
  EXPECT_DOUBLE_EQ(b.fluid.polymer->relaxation_time, a.fluid.polymer->relaxation_time);
}

// With a shift rate the transport form has no P0: the echo leaves ρ_ref out, and parses back.
TEST(SceneValidation, AShiftRateSceneParsesBackWithoutABackgroundPressure) {
  auto j = valid_scene();
  j["fluid"].erase("reference_density");
  j["numerics"]["background_pressure_form"] = "transport";
  j["numerics"]["shift_rate"] = 10;
  const SceneSpec a = parse_scene_text(j.dump());
  EXPECT_DOUBLE_EQ(a.fluid.background_pressure(), 0.0);
  const std::string echo = resolved_scene_json(a);
  EXPECT_EQ(nlohmann::json::parse(echo)["fluid"].count("reference_density"), 0u);
  const SceneSpec b = parse_scene_text(echo);
  ASSERT_TRUE(b.numerics.shift_rate.has_value());
  EXPECT_DOUBLE_EQ(*b.numerics.shift_rate, 10.0);
  EXPECT_EQ(resolved_scene_json(b), echo);
}

TEST(SceneValidation, RejectsBadInputNamingTheKey) {
  struct Case {
    const char* what;
    std::function<void(nlohmann::json&)> change;
    const char* key;
  };
  const std::vector<Case> cases = {
      {"unknown top-level key", [](auto& j) { j["shear_rat"] = 1; }, "shear_rat"},
      {"unknown nested key", [](auto& j) { j["fluid"]["polymer"]["viscosty"] = 1; }, "fluid.polymer.viscosty"},
      {"missing key", [](auto& j) { j["fluid"].erase("density"); }, "fluid.density"},
      {"no sound speed and no shear to choose it from",
       [](auto& j) {
         j["fluid"].erase("sound_speed");
         j.erase("shear_rate");
         j["initial_velocity"] = "rest";
         j["run"] = {{"time", 1.0}};
       },
       "fluid.sound_speed"},
      {"the sound-speed tolerance of old (c_s now follows the background pressure)",
       [](auto& j) { j["fluid"]["sound_speed_tolerance"] = 0.01; }, "fluid.sound_speed_tolerance"},
      {"missing run", [](auto& j) { j.erase("run"); }, "run"},
      {"wrong type", [](auto& j) { j["dx"] = "0.1"; }, "dx"},
      {"box not 3 numbers", [](auto& j) { j["box"] = {1, 2}; }, "box"},
      {"zero solvent viscosity", [](auto& j) { j["fluid"]["solvent_viscosity"] = 0; }, "fluid.solvent_viscosity"},
      {"negative polymer viscosity", [](auto& j) { j["fluid"]["polymer"]["viscosity"] = -1; },
       "fluid.polymer.viscosity"},
      {"negative De",
       [](auto& j) {
         j["fluid"]["polymer"].erase("relaxation_time");
         j["fluid"]["polymer"]["deborah"] = -0.1;
       },
       "fluid.polymer.deborah"},
      {"both lambda and De", [](auto& j) { j["fluid"]["polymer"]["deborah"] = 1; }, "fluid.polymer.deborah"},
      {"box thinner than two cutoffs", [](auto& j) { j["box"] = {0.7, 0.8, 2.0}; }, "box"},
      {"dx does not divide the box", [](auto& j) { j["dx"] = 0.15; }, "dx"},
      {"cutoff below 2 dx", [](auto& j) { j["cutoff"] = 0.15; }, "cutoff"},
      {"unknown integrator", [](auto& j) { j["numerics"]["integrator"] = "euler"; }, "numerics.integrator"},
      {"unknown conformation scheme", [](auto& j) { j["numerics"]["conformation"] = "cholesky"; },
       "numerics.conformation"},
      {"negative shear rate", [](auto& j) { j["shear_rate"] = -1; }, "shear_rate"},
      {"averaging after the end", [](auto& j) { j["run"]["average_from_strain"] = 20; }, "run.average_from_strain"},
      {"strain and time together", [](auto& j) { j["run"]["time"] = 3; }, "run.time"},
      {"reference density above density", [](auto& j) { j["fluid"]["reference_density"] = 1.2; },
       "fluid.reference_density"},
      {"background pressure beside a reference density", [](auto& j) { j["fluid"]["background_pressure"] = 100; },
       "fluid.background_pressure"},
      {"background pressure at rho0 c_s^2",
       [](auto& j) {
         j["fluid"].erase("reference_density");
         j["fluid"]["background_pressure"] = 42.3 * 42.3;
       },
       "fluid.background_pressure"},
      {"safety factor above one", [](auto& j) { j["numerics"]["time_step_safety"] = 2; }, "numerics.time_step_safety"},
      {"skin above one cutoff", [](auto& j) { j["numerics"]["neighbour_skin"] = 1.5; }, "numerics.neighbour_skin"},
      {"unknown initial velocity", [](auto& j) { j["initial_velocity"] = "poiseuille"; }, "initial_velocity"},
      {"a shift rate in the momentum form",
       [](auto& j) {
         j["fluid"].erase("reference_density");
         j["numerics"]["background_pressure_form"] = "momentum";
         j["numerics"]["shift_rate"] = 10;
       },
       "numerics.shift_rate"},
      {"a shift rate beside a reference density",
       [](auto& j) {
         j["numerics"]["background_pressure_form"] = "transport";
         j["numerics"]["shift_rate"] = 10;
       },
       "fluid.reference_density"},
      {"a shift rate without a shear rate",
       [](auto& j) {
         j["fluid"].erase("reference_density");
         j.erase("shear_rate");
         j["initial_velocity"] = "rest";
         j["run"] = {{"time", 1.0}};
         j["numerics"]["background_pressure_form"] = "transport";
         j["numerics"]["shift_rate"] = 10;
       },
       "numerics.shift_rate"},
      {"a zero shift rate",
       [](auto& j) {
         j["fluid"].erase("reference_density");
         j["numerics"]["background_pressure_form"] = "transport";
         j["numerics"]["shift_rate"] = 0;
       },
       "numerics.shift_rate"},
  };
  for (const auto& c : cases) {
    auto j = valid_scene();
    c.change(j);
    EXPECT_EQ(error_key(j), c.key) << c.what;
  }
}

TEST(SceneValidation, MissingFileAndBrokenJsonAreClearErrors) {
  EXPECT_THROW(parse_scene_file("no/such/scene.json"), SceneError);
  EXPECT_THROW(parse_scene_text("{\"box\": [1, 2, 3],"), SceneError);
}

}  // namespace
}  // namespace vesph

namespace vesph {
namespace {

// The paper's contact physics through γ̇* = 6η_t a γ̇/F_rep: at the paper's γ̇ = 0.0529,
// η_t = 8.46, a = 1, γ̇* = 1.27 is its F_rep = 2.115, and another γ̇, η_t or a keeps
// F_rep/(η_t a γ̇), the repulsion against the viscous force, fixed.
double repulsion_of(double shear_rate, double solvent_viscosity, double radius, const std::string& repulsion) {
  auto j = nlohmann::json::parse(R"({"box": [6.0, 4.0, 6.0], "dx": 0.5,
    "fluid": {"density": 1.0, "solvent_viscosity": 5.75, "sound_speed": 40.0, "polymer": {"viscosity": 2.71, "deborah": 1.0}},
    "initial_velocity": "couette", "spheres": {"placement": "center"},
    "run": {"strain": 1, "average_from_strain": 0.5, "sample_every_strain": 0.1}})");
  j["shear_rate"] = shear_rate;
  if (shear_rate == 0.0) {  // at rest: no De to resolve λ from, times instead of strains
    j["fluid"]["polymer"] = {{"viscosity", 2.71}, {"relaxation_time", 1.0}};
    j["run"] = {{"time", 1.0}, {"average_from_time", 0.5}, {"sample_every_time", 0.1}};
  }
  j["fluid"]["solvent_viscosity"] = solvent_viscosity;
  j["spheres"]["radius"] = radius;
  j["spheres"]["repulsion"] = nlohmann::json::parse(repulsion);
  return parse_scene_text(j.dump()).spheres->repulsion.magnitude;
}

TEST(SceneValidation, RepulsionFromTheDimensionlessShearRateKeepsTheContactPhysics) {
  EXPECT_NEAR(repulsion_of(0.0529, 5.75, 1.0, R"({"shear_rate_star": 1.27})"), 2.115, 0.002);
  const double base = repulsion_of(0.0529, 5.75, 1.0, R"({"shear_rate_star": 1.27})") / (8.46 * 1.0 * 0.0529);
  EXPECT_NEAR(repulsion_of(0.423, 5.75, 1.0, R"({"shear_rate_star": 1.27})") / (8.46 * 1.0 * 0.423), base, 1e-12);
  EXPECT_NEAR(repulsion_of(0.423, 11.5, 1.5, R"({"shear_rate_star": 1.27})") / (14.21 * 1.5 * 0.423), base, 1e-12);
  // The magnitude itself stays fixed whatever γ̇ when given directly.
  EXPECT_EQ(repulsion_of(0.423, 5.75, 1.0, R"({"magnitude": 2.115})"), 2.115);
}

TEST(SceneValidation, RepulsionGivenTwiceOrWithoutShearIsNamed) {
  auto key_of = [](const std::string& repulsion, double shear_rate) {
    try {
      (void)repulsion_of(shear_rate, 5.75, 1.0, repulsion);
    } catch (const SceneError& e) {
      return e.key();
    }
    return std::string("<accepted>");
  };
  EXPECT_EQ(key_of(R"({"magnitude": 2.0, "shear_rate_star": 1.27})", 0.4), "spheres.repulsion.shear_rate_star");
  EXPECT_EQ(key_of(R"({"shear_rate_star": 1.27})", 0.0), "spheres.repulsion.shear_rate_star");
  EXPECT_EQ(key_of(R"({"shear_rate_star": -1})", 0.4), "spheres.repulsion.shear_rate_star");
}

}  // namespace
}  // namespace vesph

#include "engine/scene/resource_estimate.hpp"
#include "engine/system/system.hpp"

namespace vesph {
namespace {

// The estimate that validate and study planning use instead of building the system: close
// to the built system's counts, and a scene beyond the machine is refused naming the flag.
TEST(ResourceEstimate, CountsMatchTheBuiltSystemAndHugeScenesAreRefused) {
  auto j = nlohmann::json::parse(R"({"box": [8.8, 8.8, 16.0], "dx": 0.4,
    "fluid": {"density": 1.0, "solvent_viscosity": 5.75, "sound_speed": 33.84, "polymer": {"viscosity": 2.71, "deborah": 0.5}},
    "shear_rate": 0.423, "initial_velocity": "couette",
    "spheres": {"radius": 1.0, "volume_fraction": 0.05, "placement": "random"},
    "run": {"strain": 1, "average_from_strain": 0.5, "sample_every_strain": 0.1}})");
  const SceneSpec spec = parse_scene_text(j.dump());
  const ResourceEstimate e = estimate_resources(spec);
  const System s = make_system(spec);
  const Particles& p = s.particles;
  EXPECT_NEAR(e.fluid_particles, static_cast<double>(p.fluid_count), 0.02 * p.fluid_count);
  EXPECT_NEAR(e.wall_particles, static_cast<double>(p.first_sphere_boundary() - p.fluid_count), 0.02 * p.fluid_count);
  EXPECT_NEAR(e.sphere_particles, static_cast<double>(p.sphere_boundary_count), 0.25 * p.sphere_boundary_count);
  EXPECT_NO_THROW(check_resources(e, false, "--allow-large"));

  j["box"] = {48.0, 48.0, 48.0};
  j["dx"] = 0.1;
  j.erase("spheres");
  const ResourceEstimate huge = estimate_resources(parse_scene_text(j.dump()));
  EXPECT_GT(huge.memory_bytes, 1e11);
  try {
    check_resources(huge, false, "--allow-large");
    if (physical_memory_bytes() > 0.0 && physical_memory_bytes() < 1e11) ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "dx");
    EXPECT_NE(std::string(e.what()).find("--allow-large"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(check_resources(huge, true, "--allow-large"));
}

}  // namespace
}  // namespace vesph

namespace vesph {
namespace {

// A magnitude the double-precision arithmetic cannot carry through (1e308 for a viscosity
// used to validate as "about inf steps" and stop as "unstable: velocity -nan" at step 1) is
// refused naming its key, for every quantity the issue listed.
TEST(SceneValidation, AbsurdMagnitudesNameTheirKey) {
  const std::vector<std::pair<std::vector<std::string>, double>> cases = {
      {{"fluid", "solvent_viscosity"}, 1e308}, {{"fluid", "density"}, 1e308}, {{"fluid", "sound_speed"}, 1e308},
      {{"shear_rate"}, 1e308},                 {{"fluid", "polymer", "relaxation_time"}, 1e308},
      {{"run", "strain"}, 1e308},              {{"fluid", "solvent_viscosity"}, 1e-300},
      {{"dx"}, 1e-300}};
  for (const auto& [path, value] : cases) {
    auto j = valid_scene();
    nlohmann::json* node = &j;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) node = &(*node)[path[k]];
    (*node)[path.back()] = value;
    std::string key;
    for (const auto& p : path) key += (key.empty() ? "" : ".") + p;
    EXPECT_EQ(error_key(j), key) << key << " = " << value;
  }
}

}  // namespace
}  // namespace vesph

namespace vesph {
namespace {

// fluid.polymer.model and each law's parameter: accepted where they belong, echoed into the
// resolved scene (which parses back to the same law), refused naming the key elsewhere.
TEST(SceneValidation, PolymerModelsTakeTheirOwnParametersOnly) {
  auto with = [](const nlohmann::json& polymer_keys) {
    auto j = valid_scene();
    for (const auto& [k, v] : polymer_keys.items()) j["fluid"]["polymer"][k] = v;
    return j;
  };
  const SceneSpec giesekus = parse_scene_text(with({{"model", "giesekus"}, {"mobility", 0.3}}).dump());
  EXPECT_EQ(giesekus.fluid.polymer->model, PolymerModel::giesekus);
  EXPECT_DOUBLE_EQ(giesekus.fluid.polymer->mobility, 0.3);
  const SceneSpec fene = parse_scene_text(resolved_scene_json(parse_scene_text(
      with({{"model", "fene-cr"}, {"extensibility", 100}}).dump())));
  EXPECT_EQ(fene.fluid.polymer->model, PolymerModel::fene_cr);
  EXPECT_DOUBLE_EQ(*fene.fluid.polymer->extensibility, 100.0);
  // Oldroyd-B's resolved scene is as it was: no model key.
  EXPECT_EQ(nlohmann::json::parse(resolved_scene_json(parse_scene_text(valid_scene().dump())))["fluid"]["polymer"].count("model"), 0u);

  EXPECT_EQ(error_key(with({{"model", "maxwell"}})), "fluid.polymer.model");
  EXPECT_EQ(error_key(with({{"model", "fene-p"}})), "fluid.polymer.extensibility");  // needs L²
  EXPECT_EQ(error_key(with({{"model", "fene-p"}, {"extensibility", 3}})), "fluid.polymer.extensibility");
  EXPECT_EQ(error_key(with({{"model", "giesekus"}, {"extensibility", 10}})), "fluid.polymer.extensibility");
  EXPECT_EQ(error_key(with({{"model", "fene-cr"}, {"extensibility", 10}, {"mobility", 0.1}})), "fluid.polymer.mobility");
  EXPECT_EQ(error_key(with({{"mobility", 0.1}})), "fluid.polymer.mobility");  // Oldroyd-B by default
  EXPECT_EQ(error_key(with({{"model", "giesekus"}, {"mobility", 0.6}})), "fluid.polymer.mobility");
}

}  // namespace
}  // namespace vesph
