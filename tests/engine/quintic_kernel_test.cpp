#include "engine/kernel/quintic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vesph {
namespace {

// Composite Simpson rule on [a, b] with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
  return s * h / 3.0;
}

TEST(QuinticKernel, IntegratesToOneOverItsSupport) {
  for (double cutoff : {0.3, 1.0, 4.0}) {
    const QuinticKernel w(cutoff);
    // The kernel is piecewise polynomial with knots at h and 2h: integrate piecewise.
    const double h = cutoff / 3.0;
    double total = 0.0;
    for (int piece = 0; piece < 3; ++piece)
      total += simpson([&](double r) { return 4.0 * std::numbers::pi * r * r * w.value(r); }, piece * h,
                       (piece + 1) * h, 200);
    EXPECT_NEAR(total, 1.0, 1e-12) << "cutoff " << cutoff;
  }
}

TEST(QuinticKernel, DerivativeMatchesCentralDifferences) {
  const QuinticKernel w(1.2);
  for (double r = 0.01; r < 1.2; r += 0.0137) {
    const double eps = 1e-6;
    const double numeric = (w.value(r + eps) - w.value(r - eps)) / (2.0 * eps);
    EXPECT_NEAR(w.derivative(r), numeric, 1e-7 * std::abs(w.value(0.0))) << "r = " << r;
    EXPECT_LE(w.derivative(r), 0.0);
  }
}

TEST(QuinticKernel, VanishesSmoothlyAtTheCutoff) {
  const QuinticKernel w(2.0);
  EXPECT_EQ(w.value(2.0), 0.0);
  EXPECT_EQ(w.derivative(2.0), 0.0);
  EXPECT_EQ(w.value(2.5), 0.0);
  EXPECT_NEAR(w.value(2.0 - 1e-3), 0.0, 1e-12);
}

TEST(QuinticKernel, FirstMomentOfTheGradientIsTheIdentity) {
  // −∫ r W'(r) ê⊗ê dV = I is what makes κ exact for a linear velocity field:
  // −(4π/3) ∫ r³ W' dr = 1.
  const QuinticKernel w(1.0);
  const double h = 1.0 / 3.0;
  double m = 0.0;
  for (int piece = 0; piece < 3; ++piece)
    m += simpson([&](double r) { return -4.0 * std::numbers::pi / 3.0 * r * r * r * w.derivative(r); },
                 piece * h, (piece + 1) * h, 200);
  EXPECT_NEAR(m, 1.0, 1e-12);
}

TEST(QuinticKernel, LatticeSumGivesTheNumberDensity) {
  // On a cubic lattice with cutoff 4dx the discrete sum Σ W reproduces 1/dx³.
  const double dx = 0.1;
  const QuinticKernel w(4.0 * dx);
  double d = 0.0;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j)
      for (int k = -5; k <= 5; ++k) d += w.value(dx * std::sqrt(double(i * i + j * j + k * k)));
  EXPECT_NEAR(d * dx * dx * dx, 1.0, 1e-3);
}

}  // namespace
}  // namespace vesph
