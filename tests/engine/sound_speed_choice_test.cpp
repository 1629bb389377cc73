// The sound speed the engine chooses where a scene leaves it out: each clause of
// engine/scene/sound_speed_choice.hpp checked on a scene where it binds, with the background
// pressure it leaves room for (engine/scene/background_pressure_choice.hpp) written out here,
// the warnings for a given c_s, and the choice replayed exactly by the resolved scene.
#include "engine/scene/sound_speed_choice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/fluid/steady_shear.hpp"
#include "engine/scene/scene_error.hpp"
#include "engine/scene/scene_json.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/scene/scene_warnings.hpp"

namespace vesph {
namespace {

// The paper's single-sphere box (the scene the choice was measured in), sound speed left out,
// in the momentum form, whose background pressure the choice makes room for.
nlohmann::json sphere_box() {
  return nlohmann::json::parse(R"({
    "box": [4.8, 3.6, 4.8], "dx": 0.4,
    "fluid": { "density": 1.0, "solvent_viscosity": 8.46 },
    "shear_rate": 1.692, "initial_velocity": "couette",
    "spheres": { "radius": 1.0, "placement": "center" },
    "numerics": { "background_pressure_form": "momentum" },
    "run": { "strain": 6, "average_from_strain": 3 } })");
}

// K = ρ0c_s²/(η_tγ̇), written out here rather than through the engine's own function.
double stiffness_of(const SceneSpec& s) {
  return s.fluid.density * s.fluid.sound_speed * s.fluid.sound_speed /
         ((s.fluid.solvent_viscosity + (s.fluid.polymer ? s.fluid.polymer->viscosity : 0.0)) * s.shear_rate);
}

// P0 = c_s²(ρ0 − ρ_ref), written out.
double background_of(const SceneSpec& s) {
  return s.fluid.sound_speed * s.fluid.sound_speed * (s.fluid.density - s.fluid.reference_density);
}

TEST(SoundSpeedChoice, TheBackgroundPressureBindsInTheSphereBox) {
  // Newtonian: the flow stress is η_tγ̇, P0 = 30 η_tγ̇, and ρ0c_s² = 2 P0, so K = 60.
  const SceneSpec s = parse_scene_text(sphere_box().dump());
  ASSERT_TRUE(s.fluid.sound_speed_choice);
  EXPECT_EQ(s.fluid.sound_speed_choice->limited_by, "background pressure");
  EXPECT_NEAR(stiffness_of(s), 60.0, 1e-9);
  EXPECT_NEAR(background_of(s), 30.0 * 8.46 * 1.692, 1e-9);
  // The Mach number there is well inside its clause: V_w = γ̇ L_z/2 = 4.06 against c_s 29.3.
  EXPECT_LT(s.wall_speed() / s.fluid.sound_speed, kMaxChosenMach);
}

TEST(SoundSpeedChoice, TheDefaultShiftRateKeepsTheSameChoiceWithoutABackgroundPressure) {
  // The default transport form shifts at 40 γ̇ and has no P0; c_s follows the same law,
  // ρ0c_s² = 60 max(η_tγ̇, N1), now named by the flow stress.
  auto j = sphere_box();
  j.erase("numerics");
  const SceneSpec s = parse_scene_text(j.dump());
  ASSERT_TRUE(s.fluid.sound_speed_choice);
  EXPECT_EQ(s.fluid.sound_speed_choice->limited_by, "flow stress");
  EXPECT_NEAR(stiffness_of(s), 60.0, 1e-9);
  EXPECT_EQ(s.numerics.background_pressure_form, BackgroundPressureForm::transport);
  ASSERT_TRUE(s.numerics.shift_rate);
  EXPECT_EQ(*s.numerics.shift_rate, kDefaultShiftRate);
  EXPECT_EQ(background_of(s), 0.0);
  EXPECT_TRUE(scene_warnings(s).empty());
  EXPECT_NE(sound_speed_account(s).find("shift_rate"), std::string::npos) << sound_speed_account(s);
  // A given stiff c_s is warned about with the rise the measured law gives against the engine's
  // K 60: 0.18 % per doubling, log2(5 120/60) = 6.4 doublings (measured +1.25 % from K 60 to 5 120).
  auto stiff = j;
  stiff["fluid"]["sound_speed"] = std::sqrt(5120.0 * 8.46 * 1.692);
  const auto warnings = scene_warnings(parse_scene_text(stiff.dump()));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("fluid.sound_speed", 0), 0u) << warnings[0];
  EXPECT_NE(warnings[0].find("+1.2 % here against the engine's 60"), std::string::npos) << warnings[0];
  // A given P0 keeps the shift by P0.
  j["fluid"]["background_pressure"] = 100.0;
  EXPECT_FALSE(parse_scene_text(j.dump()).numerics.shift_rate);
}

TEST(SoundSpeedChoice, AtHighWeissenbergTheNormalStressScalesBoth) {
  auto j = sphere_box();
  j["fluid"] = {{"density", 1.0}, {"solvent_viscosity", 5.75}, {"polymer", {{"viscosity", 2.71}, {"deborah", 4.0}}}};
  const SceneSpec s = parse_scene_text(j.dump());
  // N1 = 2η_pλγ̇² = 2 · 2.71 · 4 · 1.692 = 36.7 > η_tγ̇ = 14.3: P0 = 30 N1, ρ0c_s² = 60 N1.
  const double n1 = oldroyd_b_first_normal_stress(2.71, 4.0 / 1.692, 1.692);
  ASSERT_GT(n1, 8.46 * 1.692);
  ASSERT_TRUE(s.fluid.sound_speed_choice);
  EXPECT_EQ(s.fluid.sound_speed_choice->limited_by, "background pressure");
  EXPECT_NEAR(background_of(s), 30.0 * n1, 1e-9 * n1);
  EXPECT_NEAR(s.fluid.density * s.fluid.sound_speed * s.fluid.sound_speed, 60.0 * n1, 1e-9 * n1);
  EXPECT_TRUE(scene_warnings(s).empty());
}

TEST(SoundSpeedChoice, AGivenBackgroundPressureGetsItsRoom) {
  // 70 η_tγ̇ asked for with c_s left out: ρ0c_s² = 2 P0, K = 140, and P0 is the one given.
  auto j = sphere_box();
  j["fluid"]["background_pressure"] = 70.0 * 8.46 * 1.692;
  const SceneSpec s = parse_scene_text(j.dump());
  ASSERT_TRUE(s.fluid.sound_speed_choice);
  EXPECT_EQ(s.fluid.sound_speed_choice->limited_by, "given background pressure");
  EXPECT_NEAR(stiffness_of(s), 140.0, 1e-9);
  EXPECT_NEAR(background_of(s), 70.0 * 8.46 * 1.692, 1e-9);
}

TEST(SoundSpeedChoice, TheMachNumberBindsInAWideGapOfALightlyViscousFluid) {
  auto j = sphere_box();
  j["fluid"]["solvent_viscosity"] = 0.01;  // Re_L = ρ γ̇ L_z²/η ≈ 3 900: the wall speed, not the stress, sets c_s
  const SceneSpec s = parse_scene_text(j.dump());
  ASSERT_TRUE(s.fluid.sound_speed_choice);
  EXPECT_EQ(s.fluid.sound_speed_choice->limited_by, "Mach number");
  EXPECT_NEAR(s.wall_speed() / s.fluid.sound_speed, kMaxChosenMach, 1e-12);
  // The background pressure keeps its 30 η_tγ̇: the stiffer matrix has room for it.
  EXPECT_NEAR(background_of(s), 30.0 * 0.01 * 1.692, 1e-9);
  // K ≈ 17 000 here: warned about as too stiff, and the warning says why the engine chose it.
  EXPECT_GT(stiffness_of(s), kHighestAdvisedStiffness);
  const auto warnings = scene_warnings(s);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("high"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("Mach"), std::string::npos) << warnings[0];
}

TEST(SoundSpeedChoice, TheResolvedSceneReplaysTheChoiceExactly) {
  const SceneSpec chosen = parse_scene_text(sphere_box().dump());
  auto j = nlohmann::json::parse(resolved_scene_json(chosen));
  EXPECT_DOUBLE_EQ(j["fluid"]["sound_speed"].get<double>(), chosen.fluid.sound_speed);
  const SceneSpec replayed = parse_scene_text(j.dump());
  EXPECT_FALSE(replayed.fluid.sound_speed_choice);  // given now, the same number
  EXPECT_EQ(replayed.fluid.sound_speed, chosen.fluid.sound_speed);
  EXPECT_EQ(replayed.fluid.reference_density, chosen.fluid.reference_density);
  // The default background pressure is the one an explicit c_s of the same value gets.
  auto given = sphere_box();
  given["fluid"]["sound_speed"] = chosen.fluid.sound_speed;
  EXPECT_EQ(parse_scene_text(given.dump()).fluid.reference_density, chosen.fluid.reference_density);
}

TEST(SoundSpeedChoice, AGivenSoundSpeedTooSoftForTheBackgroundPressureIsWarnedAbout) {
  // K = 20: P0 is capped at 0.5 ρ0c_s² = 10 η_tγ̇, a third of the 30 it should have.
  auto j = sphere_box();
  j["fluid"]["sound_speed"] = std::sqrt(20.0 * 8.46 * 1.692);
  const SceneSpec s = parse_scene_text(j.dump());
  EXPECT_NEAR(background_of(s), 10.0 * 8.46 * 1.692, 1e-9);
  const auto warnings = scene_warnings(s);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("fluid.background_pressure", 0), 0u) << warnings[0];
  EXPECT_NE(warnings[0].find("sound_speed at least 29.3"), std::string::npos) << warnings[0];
  // K = 40: P0 gets 20 η_tγ̇, two thirds of it: not warned about.
  j["fluid"]["sound_speed"] = std::sqrt(40.0 * 8.46 * 1.692);
  EXPECT_TRUE(scene_warnings(parse_scene_text(j.dump())).empty());
  // At the engine's own choice: no warning.
  EXPECT_TRUE(scene_warnings(parse_scene_text(sphere_box().dump())).empty());
}

TEST(SoundSpeedChoice, AGivenSoundSpeedTooStiffIsWarnedAbout) {
  auto j = sphere_box();
  j["fluid"]["sound_speed"] = std::sqrt(1280.0 * 8.46 * 1.692);
  const auto warnings = scene_warnings(parse_scene_text(j.dump()));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("fluid.sound_speed", 0), 0u) << warnings[0];
  EXPECT_NE(warnings[0].find("high"), std::string::npos) << warnings[0];
}

TEST(SoundSpeedChoice, AGivenBackgroundPressureBelowHalfTheDefaultIsWarnedAbout) {
  auto j = sphere_box();
  j["fluid"]["background_pressure"] = 10.0 * 8.46 * 1.692;
  const auto warnings = scene_warnings(parse_scene_text(j.dump()));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("fluid.background_pressure", 0), 0u) << warnings[0];
  EXPECT_EQ(warnings[0].find("sound_speed at least"), std::string::npos) << warnings[0];  // c_s is the engine's
}

}  // namespace
}  // namespace vesph
