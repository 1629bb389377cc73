// The default background pressure (engine/scene/background_pressure_choice.hpp): in a sheared
// scene 30 times the flow stress max(η_tγ̇, N1), at most 0.5 ρ0c_s²; 0.1 ρ0c_s² without a
// flow. Held at a value whatever c_s, the Couette viscosity does not depend on the sound speed.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "engine/run/simulation.hpp"
#include "tests/engine/scene_helpers.hpp"

namespace vesph {
namespace {

test::CouetteCase couette(double mach) {
  test::CouetteCase c;
  c.length = 1.0;
  c.dx = 1.0 / 16.0;
  c.initial_velocity = "couette";
  c.sound_speed = c.wall_speed() / mach;
  c.reference_density_ratio = 0.0;  // the default
  c.form = "momentum";              // whose P0 this is (the transport form's shift goes by a rate)
  c.duration = 3.0;
  c.average_from = 1.5;
  return c;
}

// P0 = c_s²(ρ0 − ρ_ref), written out.
double background_of(const SceneSpec& s) {
  return s.fluid.sound_speed * s.fluid.sound_speed * (s.fluid.density - s.fluid.reference_density);
}

TEST(BackgroundPressure, DefaultIsThirtyTimesTheFlowStressWhereTheSoundSpeedLeavesRoom) {
  // η_tγ̇ = 1 is the flow stress (ρ0V_w² = 0.25 is not a stress the particles feel: a frame).
  for (double mach : {0.05, 0.01}) {  // ρ0c_s² = 100 and 2 500: room for 30
    const SceneSpec s = couette(mach).spec();
    EXPECT_NEAR(background_of(s), 30.0, 1e-9 * s.fluid.sound_speed * s.fluid.sound_speed) << mach;
  }
  // Ma 0.3: ρ0c_s² = 2.78, so P0 is capped at half of it.
  const SceneSpec soft = couette(0.3).spec();
  EXPECT_NEAR(background_of(soft), 0.5 * soft.fluid.sound_speed * soft.fluid.sound_speed, 1e-12);
  // With a polymer at De 3 (η_p = 0.5, λ = 3), N1 = 2η_pλγ̇² = 3 is the flow stress.
  test::CouetteCase elastic = couette(0.01);
  elastic.solvent_viscosity = 0.5;
  elastic.polymer_viscosity = 0.5;
  elastic.relaxation_time = 3.0;
  EXPECT_NEAR(background_of(elastic.spec()), 30.0 * 2.0 * 0.5 * 3.0, 1e-9 * 2500.0);
  // Without shear there is no flow stress: 0.1 ρ0c_s², the paper's ρ_ref = 0.9ρ0.
  nlohmann::json still = nlohmann::json::parse(couette(0.01).json());
  still["shear_rate"] = 0.0;
  still["initial_velocity"] = "rest";
  still["run"] = {{"time", 1.0}};
  const SceneSpec s = parse_scene_text(still.dump());
  EXPECT_DOUBLE_EQ(s.fluid.reference_density, 0.9 * s.fluid.density);
  test::CouetteCase given = couette(0.01);
  given.reference_density_ratio = 0.9;
  EXPECT_EQ(given.spec().fluid.reference_density, 0.9);
}

// fluid.background_pressure holds P0 whatever c_s: ρ_ref = ρ0 − P0/c_s².
TEST(BackgroundPressure, AGivenBackgroundPressureSetsTheReferenceDensityAtEverySoundSpeed) {
  for (double mach : {0.3, 0.05, 0.01}) {
    nlohmann::json j = nlohmann::json::parse(couette(mach).json());  // the default: no reference_density
    j["fluid"]["background_pressure"] = 2.0;  // below ρ0c_s² = 2.8 at Mach 0.3
    const SceneSpec s = parse_scene_text(j.dump());
    const double c2 = s.fluid.sound_speed * s.fluid.sound_speed;
    EXPECT_NEAR(c2 * (s.fluid.density - s.fluid.reference_density), 2.0, 1e-9 * c2) << mach;
  }
}

// Newtonian steady Couette at L_z/dx = 16 over the same window at Ma = 0.05 and 0.01 (K = 100
// and 2 500), P0 the default 30 at both. The wall lattice's registry makes the wall force
// oscillate (period about one time unit here, amplitude growing with the background
// pressure), and both runs see the same registry: with P0 = 0.1 ρ0 c_s² at Ma 0.3 and 0.01
// (0.28 and 250 against a stress of 1), Ma 0.01 read 1.25 % below Ma 0.3; with P0 held they
// must agree within the 0.3 % a sound-speed independent viscosity is asked for.
TEST(BackgroundPressure, CouetteViscosityIsTheSameFromMachPointZeroFiveToPointZeroOne) {
  double eta[2];
  int k = 0;
  for (double mach : {0.05, 0.01}) {
    Simulation sim(couette(mach).spec());
    eta[k++] = sim.run().steady.at("viscosity").mean;
  }
  EXPECT_NEAR(eta[1] / eta[0], 1.0, 0.003);
}

// The run's pressure floor (engine/observe/pressure_floor.hpp) on a pure fluid started 0.3 dx off
// its lattice at K = 120: with P0 a tenth of the viscous stress the density noise drives the
// pressure negative in the typical sample (the tensile regime); at the default 30 η_tγ̇ it stays
// positive everywhere.
TEST(BackgroundPressure, ARunBelowItsDensityNoiseIsFlaggedTensileAndOneAboveItIsNot) {
  for (const double p0 : {0.1, 30.0}) {
    test::CouetteCase c = couette(0.05);
    c.sound_speed = std::sqrt(120.0);  // K = ρ0c_s²/(η_tγ̇) = 120
    nlohmann::json j = nlohmann::json::parse(c.json());
    j["initial_disorder"] = 0.3;
    j["fluid"]["background_pressure"] = p0;
    Simulation sim(parse_scene_text(j.dump()));
    const RunResult r = sim.run();
    ASSERT_TRUE(r.pressure_floor.tested);
    if (p0 < 1.0) {
      EXPECT_TRUE(r.pressure_floor.tensile()) << r.pressure_floor.mean_lowest;
      EXPECT_FALSE(run_end_warnings(r, sim.system().spec).empty());
    } else {
      EXPECT_FALSE(r.pressure_floor.tensile());
      EXPECT_GT(r.pressure_floor.lowest, 0.0);
    }
  }
}

}  // namespace
}  // namespace vesph
