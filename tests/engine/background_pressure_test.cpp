// The default background pressure (engine/scene/scene_parse.cpp default_reference_density):
// 0.1 ρ0 c_s² down to Ma = 0.1, held at its Ma = 0.1 value 10 ρ0 V_w² below, so that the
// Couette viscosity does not depend on the sound speed.
#include <gtest/gtest.h>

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
  c.duration = 3.0;
  c.average_from = 1.5;
  return c;
}

TEST(BackgroundPressure, DefaultIsATenthOfRhoCSquaredAboveMachATenthAndHeldBelow) {
  for (double mach : {0.3, 0.1}) {
    const SceneSpec s = couette(mach).spec();
    EXPECT_NEAR(s.fluid.reference_density, 0.9 * s.fluid.density, 1e-12) << mach;
  }
  const SceneSpec low = couette(0.01).spec();
  const double c2 = low.fluid.sound_speed * low.fluid.sound_speed;
  const double v = low.wall_speed();
  EXPECT_NEAR(c2 * (low.fluid.density - low.fluid.reference_density), 10.0 * low.fluid.density * v * v, 1e-9 * c2);
  test::CouetteCase given = couette(0.01);
  given.reference_density_ratio = 0.9;
  EXPECT_EQ(given.spec().fluid.reference_density, 0.9);
}

// Newtonian steady Couette at L_z/dx = 16 over the same window at Ma = 0.3 and 0.01. The
// wall lattice's registry makes the wall force oscillate (period about one time unit here,
// amplitude growing with the background pressure), and both runs see the same registry:
// with P0 = 0.1 ρ0 c_s² at both, Ma 0.01 read 1.25 % below Ma 0.3; with the default they
// agree within the 0.3 % a sound-speed independent viscosity is asked for.
TEST(BackgroundPressure, CouetteViscosityIsTheSameFromMachPointThreeToPointZeroOne) {
  double eta[2];
  int k = 0;
  for (double mach : {0.3, 0.01}) {
    Simulation sim(couette(mach).spec());
    eta[k++] = sim.run().steady.at("viscosity").mean;
  }
  EXPECT_NEAR(eta[1] / eta[0], 1.0, 0.003);
}

}  // namespace
}  // namespace vesph
