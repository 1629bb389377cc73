// The conformation update in homogeneous flow against exact solutions of
// ċ = κc + cκᵀ + (I − c)/λ, for the direct and the log-conformation scheme.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "engine/fluid/oldroyd_b.hpp"

namespace vesph {
namespace {

Mat3 simple_shear(double rate) {  // u_x = γ̇ z: κ_xz = ∂v_x/∂z
  Mat3 k = Mat3::Zero();
  k(0, 2) = rate;
  return k;
}

// Integrates with `steps` sub-steps of h = t/steps.
Mat3 integrate(const OldroydB& law, const Mat3& kappa, double t, int steps) {
  Mat3 c = Mat3::Identity();
  for (int k = 0; k < steps; ++k) c = law.advance(c, kappa, t / steps);
  return c;
}

class ConformationScheme_ : public ::testing::TestWithParam<ConformationScheme> {};

TEST_P(ConformationScheme_, StartUpOfSimpleShearConvergesToTheExactTransient) {
  // Exact: c_xz = De(1 − e^{−s}), c_xx = 1 + 2De²[1 − (1 + s)e^{−s}], s = t/λ.
  const OldroydB law{.viscosity = 1.0, .relaxation_time = 1.0, .scheme = GetParam()};
  const double de = 2.0, t = 1.5;
  const double s = t / law.relaxation_time;
  const double cxz = de * (1 - std::exp(-s)), cxx = 1 + 2 * de * de * (1 - (1 + s) * std::exp(-s));
  double previous = 0.0;
  for (int steps : {200, 400, 800}) {
    const Mat3 c = integrate(law, simple_shear(de / law.relaxation_time), t, steps);
    // c_zz = 1 exactly; the direct update keeps it to round-off, the log update
    // only to its first-order truncation error, counted in err.
    const double err = std::abs(c(0, 2) - cxz) + std::abs(c(0, 0) - cxx) + std::abs(c(2, 2) - 1.0);
    EXPECT_NEAR(c(1, 1), 1.0, 1e-9);
    if (GetParam() == ConformationScheme::direct) EXPECT_NEAR(c(2, 2), 1.0, 1e-12);
    // The sub-step is first order (explicit convection, implicit relaxation):
    // error ≈ C h, so it halves with h and is small at 800 steps.
    if (previous > 0) EXPECT_NEAR(previous / err, 2.0, 0.2) << steps << " steps";
    previous = err;
  }
  EXPECT_LT(previous, 0.01 * cxx);
}

TEST_P(ConformationScheme_, RelaxesAtTheRateOneOverLambda) {
  // MODEL.md decision: relaxation term (I − c)/λ (not the printed 2/λ): a
  // stretched c relaxes as c − I ∝ e^{−t/λ}.
  const OldroydB law{.viscosity = 1.0, .relaxation_time = 0.5, .scheme = GetParam()};
  Mat3 c = Mat3::Identity();
  c(0, 0) = 5.0;
  const int steps = 4000;
  const double t = 0.5;
  for (int k = 0; k < steps; ++k) c = law.advance(c, Mat3::Zero(), t / steps);
  EXPECT_NEAR(c(0, 0) - 1.0, 4.0 * std::exp(-1.0), 4.0 * 1e-3);
}

TEST_P(ConformationScheme_, StiffRelaxationGivesTheNewtonianLimit) {
  // λ ≪ h: c → I + λ(κ + κᵀ), so the polymer stress G(c − I) → η_p(κ + κᵀ).
  const OldroydB law{.viscosity = 0.3, .relaxation_time = 1e-7, .scheme = GetParam()};
  const Mat3 kappa = simple_shear(2.0);
  Mat3 c = Mat3::Identity();
  for (int k = 0; k < 10; ++k) c = law.advance(c, kappa, 1e-3);
  const Mat3 tau = law.modulus() * (c - Mat3::Identity());
  EXPECT_NEAR(tau(0, 2), law.viscosity * 2.0, 1e-3 * law.viscosity * 2.0);
  EXPECT_TRUE(is_positive_definite(c));
}

INSTANTIATE_TEST_SUITE_P(Schemes, ConformationScheme_,
                         ::testing::Values(ConformationScheme::direct, ConformationScheme::log),
                         [](const auto& info) { return info.param == ConformationScheme::log ? "log" : "direct"; });

TEST(ConformationUpdate, LogSchemeStaysPositiveDefiniteWhereTheDirectOneFails) {
  // Strong extension with a step far beyond the explicit limit h|κ| ≪ 1.
  Mat3 kappa = Mat3::Zero();
  kappa(0, 0) = -3.0;
  kappa(1, 1) = 1.5;
  kappa(2, 2) = 1.5;
  OldroydB law{.viscosity = 1.0, .relaxation_time = 10.0, .scheme = ConformationScheme::direct};
  const Mat3 direct = law.advance(Mat3::Identity(), kappa, 0.4);  // c_xx = 1 − 2·3·0.4 < 0
  EXPECT_FALSE(is_positive_definite(direct));
  law.scheme = ConformationScheme::log;
  Mat3 c = Mat3::Identity();
  for (int k = 0; k < 50; ++k) {
    c = law.advance(c, kappa, 0.4);
    ASSERT_TRUE(is_positive_definite(c)) << "step " << k;
  }
}

TEST(ConformationUpdate, ElasticDissipationVanishesAtRestAndMatchesSteadyShear) {
  const OldroydB law{.viscosity = 2.0, .relaxation_time = 0.5};
  EXPECT_NEAR(law.elastic_dissipation(Mat3::Identity()), 0.0, 1e-14);
  // Steady shear: Tr c + Tr c⁻¹ − 6 = 2De² exactly.
  const double de = 1.7;
  Mat3 c = Mat3::Identity();
  c(0, 0) = 1 + 2 * de * de;
  c(0, 2) = c(2, 0) = de;
  EXPECT_NEAR(conformation_excess(c), 2 * de * de, 1e-12);
}

}  // namespace
}  // namespace vesph
