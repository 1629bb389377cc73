// η_r(φ) laws: exact recovery on noiseless data, k within its error on noisy data.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fitting/data/csv_table.hpp"
#include "fitting/suspension/viscosity_law.hpp"

namespace vesph::fitting {
namespace {

PhiData from(double (*law)(double), double noise, unsigned seed) {
  PhiData d;
  d.source = "synthetic";
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (double phi : {0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35}) {
    const double eta = law(phi);
    d.volume_fraction.push_back(phi);
    d.relative_viscosity.push_back(eta * (1.0 + noise * gauss(rng)));
    if (noise > 0) d.stderr_.push_back(noise * eta);
  }
  return d;
}

TEST(ViscosityLaw, NoiselessDataAreRecoveredExactly) {
  const auto quad = fit_viscosity_law(from([](double p) { return 1 + 2.5 * p + 7.6 * p * p; }, 0, 1), ViscosityLaw::quadratic);
  EXPECT_NEAR(quad.parameter("quadratic_coefficient").value, 7.6, 1e-9);
  const auto kd = fit_viscosity_law(from([](double p) { return std::pow(1 - p / 0.6, -2.5 * 0.6); }, 0, 1),
                                    ViscosityLaw::krieger_dougherty);
  EXPECT_NEAR(kd.parameter("max_packing_fraction").value, 0.6, 1e-7);
  EXPECT_NEAR(kd.parameter("intrinsic_viscosity").value, 2.5, 1e-6);
  const auto mp = fit_viscosity_law(from([](double p) { return std::pow(1 - p / 0.68, -2.0); }, 0, 1),
                                    ViscosityLaw::maron_pierce);
  EXPECT_NEAR(mp.parameter("max_packing_fraction").value, 0.68, 1e-9);
  EXPECT_FALSE(mp.parameter("max_packing_fraction").at_bound);
}

TEST(ViscosityLaw, NoisyQuadraticCoefficientLiesWithinItsError) {
  int within = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto fit = fit_viscosity_law(from([](double p) { return 1 + 2.5 * p + 20.9 * p * p; }, 0.01, seed),
                                       ViscosityLaw::quadratic);
    const auto& k = fit.parameter("quadratic_coefficient");
    EXPECT_TRUE(fit.goodness.weighted);
    EXPECT_LT(std::abs(k.value - 20.9), 3.0 * k.stderr_);
    within += std::abs(k.value - 20.9) < k.stderr_;
  }
  // A 1σ interval holds the truth about 68 % of the time: 10–19 of 20 here.
  EXPECT_GE(within, 9);
  EXPECT_LE(within, 19);
}

TEST(ViscosityLaw, BadInputIsAClearError) {
  PhiData d;
  d.source = "bad";
  EXPECT_THROW((void)fit_viscosity_law(d, ViscosityLaw::quadratic), DataError);
  d.volume_fraction = {0.1, 1.2};
  d.relative_viscosity = {1.3, 2.0};
  EXPECT_THROW((void)fit_viscosity_law(d, ViscosityLaw::quadratic), DataError);
  EXPECT_THROW((void)viscosity_law_from_name("einstein"), DataError);
}

}  // namespace
}  // namespace vesph::fitting
