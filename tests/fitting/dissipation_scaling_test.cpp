// De^α scaling of the viscoelastic dissipation: a pure power law gives α exactly,
// a broken one is detected with the right break and the right onset interval.
#include <gtest/gtest.h>

#include <cmath>

#include "fitting/data/csv_table.hpp"
#include "fitting/suspension/dissipation_scaling.hpp"

namespace vesph::fitting {
namespace {

ScalingData law(double (*f)(double), std::size_t n) {
  ScalingData d;
  d.source = "synthetic";
  d.quantity = "mean_conformation_excess";
  for (std::size_t k = 0; k < n; ++k) {
    const double de = 0.1 * std::pow(30.0, static_cast<double>(k) / (n - 1));
    d.deborah.push_back(de);
    d.value.push_back(f(de));
  }
  return d;
}

TEST(DissipationScaling, PurePowerLawGivesAlphaExactlyAndNoThickening) {
  const auto r = fit_dissipation_scaling(law([](double de) { return 2.0 * de * de; }, 10), std::nullopt, std::nullopt);
  EXPECT_NEAR(r.power_law.parameter("alpha").value, 2.0, 1e-10);
  EXPECT_NEAR(r.power_law.parameter("prefactor").value, 2.0, 1e-9);
  for (const auto& e : r.local) EXPECT_NEAR(e.exponent, 2.0, 1e-10);
  EXPECT_FALSE(r.thickening.has_value());
}

TEST(DissipationScaling, BrokenPowerLawIsDetectedAtItsBreak) {
  // 2De² below De = 1, 2De³ above (continuous at the break).
  const auto data = law([](double de) { return de < 1.0 ? 2.0 * de * de : 2.0 * de * de * de; }, 12);
  const auto r = fit_dissipation_scaling(data, std::nullopt, std::nullopt);
  ASSERT_TRUE(r.broken_power_law.has_value());
  EXPECT_NEAR(r.broken_power_law->parameter("break_deborah").value, 1.0, 1e-6);
  EXPECT_NEAR(r.broken_power_law->parameter("exponent_low").value, 2.0, 1e-6);
  EXPECT_NEAR(r.broken_power_law->parameter("exponent_high").value, 3.0, 1e-6);
  ASSERT_TRUE(r.thickening.has_value());
  // The onset is the interval that contains the break.
  EXPECT_LT(r.thickening->de_low, 1.0);
  EXPECT_GT(r.thickening->de_high, 1.0);
  // The window restricts the power-law fit: below the break α = 2.
  const auto below = fit_dissipation_scaling(data, 0.1, 0.95);
  EXPECT_NEAR(below.power_law.parameter("alpha").value, 2.0, 1e-9);
}

TEST(DissipationScaling, ErrorsSetTheOnsetMargin) {
  // α = 2.1 everywhere with 5 % errors per point: each local exponent has an
  // error above 0.1, so no interval exceeds 2 by more than its error.
  auto d = law([](double de) { return std::pow(de, 2.1); }, 8);
  for (double v : d.value) d.stderr_.push_back(0.05 * v);
  EXPECT_FALSE(fit_dissipation_scaling(d, std::nullopt, std::nullopt).thickening.has_value());
  auto clean = law([](double de) { return std::pow(de, 2.1); }, 8);
  EXPECT_TRUE(fit_dissipation_scaling(clean, std::nullopt, std::nullopt).thickening.has_value());
}

TEST(DissipationScaling, TooFewOrNonPositivePointsAreErrors) {
  auto d = law([](double de) { return de * de; }, 2);
  EXPECT_THROW((void)fit_dissipation_scaling(d, std::nullopt, std::nullopt), DataError);
  d = law([](double de) { return de * de - 0.5; }, 6);
  EXPECT_THROW((void)fit_dissipation_scaling(d, std::nullopt, std::nullopt), DataError);
}

}  // namespace
}  // namespace vesph::fitting
