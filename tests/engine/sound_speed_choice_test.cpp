// The sound speed the engine chooses where a scene leaves it out: each clause of
// engine/scene/sound_speed_choice.hpp checked on a scene where it binds, the law's constants
// against the committed fit, and the choice replayed exactly by the resolved scene.
#include "engine/scene/sound_speed_choice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/fluid/steady_shear.hpp"
#include "engine/scene/scene_error.hpp"
#include "engine/scene/scene_json.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/scene/scene_warnings.hpp"

#ifndef VESPH_SOURCE_DIR
#error "VESPH_SOURCE_DIR names the source tree (tests/CMakeLists.txt)"
#endif

namespace vesph {
namespace {

// The paper's single-sphere box (the scene the law was measured in), sound speed left out.
nlohmann::json sphere_box() {
  return nlohmann::json::parse(R"({
    "box": [4.8, 3.6, 4.8], "dx": 0.4,
    "fluid": { "density": 1.0, "solvent_viscosity": 8.46 },
    "shear_rate": 1.692, "initial_velocity": "couette",
    "spheres": { "radius": 1.0, "placement": "center" },
    "run": { "strain": 6, "average_from_strain": 3 } })");
}

// K = ρ0c_s²/(η_tγ̇), written out here rather than through the engine's own function.
double stiffness_of(const SceneSpec& s) {
  return s.fluid.density * s.fluid.sound_speed * s.fluid.sound_speed /
         ((s.fluid.solvent_viscosity + (s.fluid.polymer ? s.fluid.polymer->viscosity : 0.0)) * s.shear_rate);
}

TEST(SoundSpeedChoice, TheLawsConstantsAreTheCommittedFit) {
  std::ifstream in(std::string(VESPH_SOURCE_DIR) + "/results/sound_speed/compressibility_law.json");
  ASSERT_TRUE(in) << "results/sound_speed/compressibility_law.json (scripts/sound_speed.sh writes it)";
  const auto law = nlohmann::json::parse(in)["law"];
  EXPECT_NEAR(kMeasuredCompressibility.coefficient, law["b"].get<double>(), 5e-5);
  EXPECT_NEAR(kMeasuredCompressibility.exponent, law["p"].get<double>(), 5e-4);
  // The tolerances a scene may ask for keep K inside the range the law was measured over.
  EXPECT_LE(kMeasuredCompressibility.stiffness_for(kMinSoundSpeedTolerance), kLawHighestStiffness);
  EXPECT_GE(kMeasuredCompressibility.stiffness_for(kMaxSoundSpeedTolerance), kSoftestStableStiffness);
  EXPECT_GT(kMeasuredCompressibility.stiffness_for(kMinSoundSpeedTolerance), 0.95 * kLawHighestStiffness);
}

TEST(SoundSpeedChoice, CompressibilityBindsInTheSphereBoxAtTheLawsStiffness) {
  const SceneSpec s = parse_scene_text(sphere_box().dump());
  ASSERT_TRUE(s.fluid.sound_speed_choice);
  EXPECT_EQ(s.fluid.sound_speed_choice->limited_by, "compressibility");
  EXPECT_DOUBLE_EQ(s.fluid.sound_speed_choice->tolerance, kDefaultSoundSpeedTolerance);
  const double k = stiffness_of(s);
  EXPECT_NEAR(kMeasuredCompressibility.bias(k), -kDefaultSoundSpeedTolerance, 1e-12);
  // The smallest such c_s: any softer matrix is biased beyond the tolerance.
  EXPECT_LT(kMeasuredCompressibility.bias(0.99 * k), -kDefaultSoundSpeedTolerance);

  // A tighter tolerance: K grows by (t0/t)^(1/p).
  auto j = sphere_box();
  j["fluid"]["sound_speed_tolerance"] = kMinSoundSpeedTolerance;
  const SceneSpec tight = parse_scene_text(j.dump());
  EXPECT_NEAR(stiffness_of(tight) / k,
              std::pow(kDefaultSoundSpeedTolerance / kMinSoundSpeedTolerance, 1.0 / kMeasuredCompressibility.exponent),
              1e-9);
}

TEST(SoundSpeedChoice, TheToleranceRangeIsInclusiveAndRefusedOutside) {
  for (const double t : {kMinSoundSpeedTolerance, kMaxSoundSpeedTolerance}) {
    auto j = sphere_box();
    j["fluid"]["sound_speed_tolerance"] = t;
    EXPECT_NO_THROW((void)parse_scene_text(j.dump())) << t;
  }
  for (const double t : {0.004, 0.03}) {
    auto j = sphere_box();
    j["fluid"]["sound_speed_tolerance"] = t;
    try {
      (void)parse_scene_text(j.dump());
      ADD_FAILURE() << "accepted " << t;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.key(), "fluid.sound_speed_tolerance");
    }
  }
}

TEST(SoundSpeedChoice, TheNormalStressBindsAtHighWeissenberg) {
  auto j = sphere_box();
  j["fluid"] = {{"density", 1.0}, {"solvent_viscosity", 5.75}, {"polymer", {{"viscosity", 2.71}, {"deborah", 1.0}}}};
  // 10 N1/(η_tγ̇) = 20 (η_p/η_t) De: De chosen so that it is twice the law's K.
  const double law_k = kMeasuredCompressibility.stiffness_for(kDefaultSoundSpeedTolerance);
  const double de = 2.0 * law_k / (20.0 * 2.71 / 8.46);
  j["fluid"]["polymer"]["deborah"] = de;
  const SceneSpec s = parse_scene_text(j.dump());
  ASSERT_TRUE(s.fluid.sound_speed_choice);
  EXPECT_EQ(s.fluid.sound_speed_choice->limited_by, "normal stress");
  const double n1 = oldroyd_b_first_normal_stress(2.71, de / 1.692, 1.692);
  EXPECT_NEAR(s.fluid.density * s.fluid.sound_speed * s.fluid.sound_speed, kStiffnessOverNormalStress * n1, 1e-9 * n1);
  EXPECT_NEAR(stiffness_of(s) / law_k, 2.0, 1e-9);
}

TEST(SoundSpeedChoice, TheMachNumberBindsInAWideGapOfALightlyViscousFluid) {
  auto j = sphere_box();
  j["fluid"]["solvent_viscosity"] = 0.01;  // Re_L = ρ γ̇ L_z²/η ≈ 3 900: the wall speed, not the stress, sets c_s
  const SceneSpec s = parse_scene_text(j.dump());
  ASSERT_TRUE(s.fluid.sound_speed_choice);
  EXPECT_EQ(s.fluid.sound_speed_choice->limited_by, "Mach number");
  EXPECT_NEAR(s.wall_speed() / s.fluid.sound_speed, kMaxChosenMach, 1e-12);
  EXPECT_GT(stiffness_of(s), kMeasuredCompressibility.stiffness_for(kDefaultSoundSpeedTolerance));
  // K ≈ 17 000 here: beyond the law's range, so said, and warned about as too stiff.
  EXPECT_FALSE(law_measured_at(stiffness_of(s)));
  const auto warnings = scene_warnings(s);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("high"), std::string::npos) << warnings[0];
}

TEST(SoundSpeedChoice, TheResolvedSceneReplaysTheChoiceExactly) {
  const SceneSpec chosen = parse_scene_text(sphere_box().dump());
  auto j = nlohmann::json::parse(resolved_scene_json(chosen));
  EXPECT_DOUBLE_EQ(j["fluid"]["sound_speed"].get<double>(), chosen.fluid.sound_speed);
  const SceneSpec replayed = parse_scene_text(j.dump());
  EXPECT_FALSE(replayed.fluid.sound_speed_choice);  // given now, the same number
  EXPECT_EQ(replayed.fluid.sound_speed, chosen.fluid.sound_speed);
  EXPECT_EQ(replayed.fluid.reference_density, chosen.fluid.reference_density);  // P0 follows the chosen c_s
  // The default background pressure is the one an explicit c_s of the same value gets.
  auto given = sphere_box();
  given["fluid"]["sound_speed"] = chosen.fluid.sound_speed;
  EXPECT_EQ(parse_scene_text(given.dump()).fluid.reference_density, chosen.fluid.reference_density);
}

TEST(SoundSpeedChoice, AGivenSoundSpeedBiasedBeyondOnePercentIsWarnedAbout) {
  const double soft_k = 0.5 * kMeasuredCompressibility.stiffness_for(0.01);
  auto j = sphere_box();
  j["fluid"]["sound_speed"] = std::sqrt(soft_k * 8.46 * 1.692);
  const auto warnings = scene_warnings(parse_scene_text(j.dump()));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("fluid.sound_speed", 0), 0u) << warnings[0];
  EXPECT_NE(warnings[0].find("compresses"), std::string::npos) << warnings[0];
  // At the engine's own choice: no sound-speed warning.
  EXPECT_TRUE(scene_warnings(parse_scene_text(sphere_box().dump())).empty());
}

}  // namespace
}  // namespace vesph
