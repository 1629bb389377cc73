// The pair terms of (2.1) that the force pass, the flow-field observer and the energy
// budget share, each lane against a plain transcription of MODEL.md §3 with Eigen:
// the stress term (Π/d²)·e and one partner's velocity-gradient term −(W'/d) v_ij ⊗ e.
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "engine/core/box.hpp"
#include "engine/step/stress_term.hpp"
#include "engine/step/velocity_gradient_term.hpp"

namespace vesph {
namespace {

struct Sample {
  std::array<Vec3, 8> e, v;
  std::array<double, 8> w;
};

Sample random_sample(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Sample s;
  for (int l = 0; l < 8; ++l) {
    s.e[l] = Vec3(u(rng), u(rng), u(rng)).normalized();
    s.v[l] = Vec3(u(rng), u(rng), u(rng));
    s.w[l] = u(rng);
  }
  return s;
}

Lanes lanes(const std::array<double, 8>& a) {
  return Lanes([&](auto l) { return a[l]; });
}
Lanes component(const std::array<Vec3, 8>& a, int d) {
  return Lanes([&](auto l) { return a[l][d]; });
}

TEST(PairTerms, StressTermIsTheSymmetricTensorTimesTheDirection) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Sample s = random_sample(rng);
    Mat3 m;
    m << u(rng), u(rng), u(rng), 0, u(rng), u(rng), 0, 0, u(rng);
    m(1, 0) = m(0, 1);
    m(2, 0) = m(0, 2);
    m(2, 1) = m(1, 2);
    const std::array<double, 6> stored = {m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(0, 2), m(1, 2)};
    // One partner's tensor (doubles, broadcast) and the cluster's own (lanes: a different
    // tensor per lane, here the same one scaled by the lane's w).
    const Lanes3 broadcast = symmetric_times(stored.data(), component(s.e, 0), component(s.e, 1), component(s.e, 2));
    std::array<Lanes, 6> per_lane;
    for (int k = 0; k < 6; ++k) per_lane[k] = stored[k] * lanes(s.w);
    const Lanes3 own = symmetric_times(per_lane, component(s.e, 0), component(s.e, 1), component(s.e, 2));
    for (int l = 0; l < 8; ++l) {
      const Vec3 exact = m * s.e[l], exact_own = s.w[l] * m * s.e[l];
      EXPECT_NEAR(broadcast.x[l], exact.x(), 1e-14);
      EXPECT_NEAR(broadcast.y[l], exact.y(), 1e-14);
      EXPECT_NEAR(broadcast.z[l], exact.z(), 1e-14);
      EXPECT_NEAR(own.x[l], exact_own.x(), 1e-14);
      EXPECT_NEAR(own.y[l], exact_own.y(), 1e-14);
      EXPECT_NEAR(own.z[l], exact_own.z(), 1e-14);
    }
  }
}

TEST(PairTerms, VelocityGradientTermIsMinusWOverDTimesTheOuterProduct) {
  std::mt19937 rng(12);
  const Sample s = random_sample(rng);
  std::array<Lanes, 9> kappa{};
  // Two partners summed, as a pass sums them: κ_i = −Σ_j (W'_ij/d) v_ij ⊗ e_ij.
  for (int partner = 0; partner < 2; ++partner)
    add_velocity_gradient_term(kappa, lanes(s.w), component(s.v, 0), component(s.v, 1), component(s.v, 2),
                               component(s.e, 0), component(s.e, 1), component(s.e, 2));
  for (int l = 0; l < 8; ++l) {
    const Mat3 exact = -2.0 * s.w[l] * s.v[l] * s.e[l].transpose();  // κ_αβ ≈ ∂v_α/∂x_β: row α = velocity
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(kappa[3 * a + b][l], exact(a, b), 1e-14) << a << b;
  }
}

}  // namespace
}  // namespace vesph
