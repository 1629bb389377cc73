// Start-up plane Couette flow of a Newtonian fluid against the analytic series.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/run/simulation.hpp"
#include "tests/engine/scene_helpers.hpp"
#include "studies/reference/couette_startup_1d.hpp"

namespace vesph {
namespace {

TEST(NewtonianStartupCouette, VelocityProfileFollowsTheSeriesSolution) {
  test::CouetteCase c;  // L = 1, dx = L/20, ν = 1, V = 0.5, Ma = 0.05
  Simulation sim(c.spec());
  const double dt = sim.time_step();
  // Error budget, from the resolution: the Morris wall extrapolation is capped
  // (v_ij ≤ 1.5(v_i − V_w)), which leaves a slip of a fraction of dx at each
  // wall, i.e. a velocity error of order V·dx/L; the SPH Laplacian adds
  // O((h/δ)²) on a diffusion front of width δ = √(νt). Tolerance: V·dx/L plus
  // V·(h/δ)²/4, evaluated at each time.
  const double h = c.dx * 4.0 / 3.0;
  for (double t : {0.02, 0.05, 0.1, 0.2, 0.6}) {
    sim.advance(std::llround((t - sim.system().time) / dt));
    const System& s = sim.system();
    const auto u = test::layer_average(s, [&](std::size_t i) { return s.particles.velocity[i].x(); });
    const double delta = std::sqrt(c.solvent_viscosity / c.density * s.time);
    const double tolerance = c.wall_speed() * (c.dx / c.length + 0.25 * (h / delta) * (h / delta));
    double worst = 0.0;
    for (std::size_t k = 0; k < u.size(); ++k) {
      const double z = test::layer_height(s, static_cast<int>(k));
      const double exact = reference::newtonian_startup_velocity(z, s.time, c.length, c.wall_speed(), 1.0);
      worst = std::max(worst, std::abs(u[k] - exact));
    }
    EXPECT_LT(worst, tolerance) << "t = " << s.time;
    std::printf("t = %.3f: max |u - u_exact| = %.4g V (tolerance %.4g V)\n", s.time, worst / c.wall_speed(),
                tolerance / c.wall_speed());
  }
}

TEST(NewtonianStartupCouette, SteadyWallStressGivesTheViscosity) {
  test::CouetteCase c;
  c.initial_velocity = "couette";
  // The window spans whole periods of the layers' sliding (adjacent layers slide by dx per
  // unit strain), over which the operator's lattice sum takes its offset average.
  c.duration = 3.0;
  c.average_from = 1.0;
  Simulation sim(c.spec());
  const RunResult r = sim.run();
  const auto& eta = r.steady.at("viscosity");
  // The floored walls do not slip and the calibrated operator has the set viscosity on the
  // sliding lattice (engine/fluid/viscous_calibration.hpp): η_s within the window's
  // statistics (measured 1.0005 ± 0.0025 from t = 0.3; the uncalibrated operator 0.9832).
  std::printf("eta %.5f +/- %.5f\n", eta.mean, eta.stderr_);
  EXPECT_NEAR(eta.mean, c.solvent_viscosity, 3 * eta.stderr_ + 2e-3 * c.solvent_viscosity);
  // Both walls carry the same shear force in steady state.
  const auto& bottom = r.steady.at("wall_force_bottom_x");
  const auto& top = r.steady.at("wall_force_top_x");
  EXPECT_NEAR(-bottom.mean, top.mean, 1e-3 * top.mean + 3 * (bottom.stderr_ + top.stderr_));
  EXPECT_FALSE(r.series.has("mean_trace_c"));
}

}  // namespace
}  // namespace vesph
