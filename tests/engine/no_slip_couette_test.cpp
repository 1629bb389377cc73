// Steady Couette flow of a Newtonian fluid between particle walls, with each no-slip
// rule. The floored rule extrapolates a linear profile exactly, so the walls must not
// slip: the bulk gradient is γ̇ and the wall stress is the viscous operator's own value
// for the particles' arrangement. In Couette flow the lattice stays a lattice whose
// layers slide past each other, and the (D+2) form of (2.1) on it gives the viscosity
//   η_lattice/η = −5 dx³ ⟨Σ_j W'(r_j) x_j² z_j² / r_j³⟩,
// averaged over the layers' sliding offsets (continuum: −5·(−1/5) = 1). That sum is
// computed here from docs/model.md §2's kernel, independently of the engine. The capped rule
// slips by a fraction of dx and falls short of it.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/boundary/boundary_pressure.hpp"
#include "engine/fluid/viscous_calibration.hpp"
#include "engine/run/simulation.hpp"
#include "tests/engine/scene_helpers.hpp"

namespace vesph {
namespace {

// dW/dr of the quintic spline of docs/model.md §2 (h = r_cut/3), in units of dx.
double kernel_derivative(double r, double h) {
  const double q = r / h, sigma = 1.0 / (120.0 * M_PI * h * h * h);
  auto p4 = [](double a) { return a > 0.0 ? a * a * a * a : 0.0; };
  return sigma / h * (-5.0 * p4(3.0 - q) + 30.0 * p4(2.0 - q) - 75.0 * p4(1.0 - q));
}

// η_lattice/η for a cubic lattice of spacing 1 whose z-layers slide along x.
double sliding_lattice_viscosity(double cutoff) {
  const double h = cutoff / 3.0;
  const int reach = static_cast<int>(std::ceil(cutoff)) + 1;
  const int offsets = 200;
  double sum = 0.0;
  for (int o = 0; o < offsets; ++o) {
    const double shift = (o + 0.5) / offsets;
    for (int ix = -reach; ix <= reach; ++ix)
      for (int iy = -reach; iy <= reach; ++iy)
        for (int iz = -reach; iz <= reach; ++iz) {
          const double x = ix + (iz != 0 ? shift : 0.0), y = iy, z = iz;
          const double r = std::sqrt(x * x + y * y + z * z);
          if (r > 0.0 && r < cutoff) sum += kernel_derivative(r, h) * x * x * z * z / (r * r * r);
        }
  }
  return -5.0 * sum / offsets;
}

struct CouetteResult {
  MeanError eta_r;
  double bulk_gradient = 0.0;  // over γ̇, from the middle half of the layers
};

CouetteResult run_couette(const std::string& no_slip) {
  test::CouetteCase c;
  c.length = 1.6;  // L_z/dx = 16
  c.dx = 0.1;
  c.solvent_viscosity = 8.46;
  c.shear_rate = 2.0;
  c.sound_speed = 42.3;
  c.initial_velocity = "couette";
  c.duration = 3.0;
  c.average_from = 1.0;
  c.sample_every = 0.025;
  c.no_slip = no_slip;
  Simulation sim(c.spec());
  const RunResult r = sim.run();
  const System& s = sim.system();
  const auto u = test::layer_average(s, [&](std::size_t i) { return s.particles.velocity[i].x(); });
  const int n = static_cast<int>(u.size());
  const double gradient = (u[3 * n / 4] - u[n / 4]) / (test::layer_height(s, 3 * n / 4) - test::layer_height(s, n / 4));
  return {r.steady.at("relative_viscosity"), gradient / c.shear_rate};
}

TEST(NoSlipCouette, TheEnginesCalibrationIsTheSlidingLatticeSum) {
  // The engine's factor divides by the lattice's d_L² as well (the pair term's 1/(d_i d_j)).
  for (double cutoff : {3.0, 4.0, 5.0}) {
    const QuinticKernel kernel(cutoff);
    const double d = BoundaryPressure::lattice_number_density(kernel, 1.0);
    EXPECT_NEAR(sliding_lattice_viscosity_factor(cutoff), sliding_lattice_viscosity(cutoff) / (d * d), 1e-9)
        << "r_cut " << cutoff << " dx";
  }
  EXPECT_NEAR(sliding_lattice_viscosity(4.0), 0.9825, 5e-4);  // the operator's error at r_cut = 4dx, whatever dx
}

TEST(NoSlipCouette, FlooredWallsDoNotSlipAndCappedOnesDo) {
  // The calibrated operator's sliding-lattice value is the set viscosity.
  const double lattice = 1.0;
  const CouetteResult floored = run_couette("floored"), capped = run_couette("capped");
  // No slip: the profile is the wall-to-wall line (layer averages of a lattice in shear).
  EXPECT_NEAR(floored.bulk_gradient, 1.0, 1e-3);
  // The wall stress is the lattice operator's, within the run's statistical error.
  EXPECT_NEAR(floored.eta_r.mean, lattice, 3.0 * floored.eta_r.stderr_ + 1e-3) << "stderr " << floored.eta_r.stderr_;
  // The capped rule slips: a lower gradient and a viscosity short of the operator's by
  // more than the statistics allow (measured 0.979 γ̇, and 0.960 with the uncalibrated operator).
  EXPECT_LT(capped.bulk_gradient, 0.99);
  EXPECT_LT(capped.eta_r.mean, lattice - 3.0 * (capped.eta_r.stderr_ + floored.eta_r.stderr_));
}

}  // namespace
}  // namespace vesph
