// Mutual pairs (NeighbourList::mutual_pairs): a pair whose members lie in one block of
// clusters is evaluated once, its share written to both sides. Checked against a
// brute-force minimum-image pair sum written here from docs/model.md's density and momentum
// equations (Newtonian), against the one-sided list on a walled, sheared scene with a
// sphere (Newtonian and Oldroyd-B: forces, κ, drag, reactions; the sample's flow fields and
// energy budget), and for its bits under one and two threads.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "engine/run/simulation.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/observe/energy_budget.hpp"
#include "engine/step/density_phase.hpp"
#include "engine/step/force_phase.hpp"
#include "engine/neighbour/partner_traversal.hpp"
#include "tests/engine/sphere_scenes.hpp"

namespace vesph {
namespace {

// 20³ fluid particles, jittered off the lattice by up to 0.7 spacings (so that clusters
// of fewer than 8 form) and moving at random: 1 000 clusters or so, in 16 or 17 blocks.
// Oldroyd-B: random conformations c = I + a random symmetric part (eigenvalues within
// 1 ± 0.9, positive definite), the direct scheme.
Simulation disordered_periodic_box(bool polymer) {
  Simulation sim(parse_scene_text(
      std::string(R"({"box": [2.0, 2.0, 2.0], "dx": 0.1, "cutoff": 0.4, "boundaries": "periodic",
          "fluid": {"density": 1.0, "solvent_viscosity": 1.0, "sound_speed": 10.0)") +
      (polymer ? R"(, "polymer": {"viscosity": 0.5, "relaxation_time": 1.0})" : "") +
      R"(}, "numerics": {"conformation": "direct"}, "run": {"time": 1.0}})"));
  System& s = sim.system();
  std::mt19937 rng(polymer ? 11 : 5);
  std::uniform_real_distribution<double> jitter(-0.07, 0.07), part(-0.3, 0.3);
  std::normal_distribution<double> noise(0.0, 0.2);
  for (std::size_t i = 0; i < s.particles.fluid_count; ++i) {
    s.particles.position[i] = s.box().wrap(s.particles.position[i] + Vec3(jitter(rng), jitter(rng), jitter(rng)));
    s.particles.velocity[i] = Vec3(noise(rng), noise(rng), noise(rng));
    if (!polymer) continue;
    Mat3 a;
    a << part(rng), part(rng), part(rng), 0, part(rng), part(rng), 0, 0, part(rng);
    s.particles.conformation[i] = Mat3::Identity() + 0.5 * (a + a.transpose());
  }
  sim.refresh();
  return sim;
}

// max_i |a_i − b_i| / |b_i|.
double largest_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / std::abs(b[i]));
  return worst;
}

// d_i = W(0) + Σ_j W(r_ij) for each fluid particle, over particles [0, partners) other than i
// through the minimum image (x and y, and z where periodic), summed pair by pair.
std::vector<double> brute_force_densities(const System& s, std::size_t partners) {
  const auto& x = s.particles.position;
  std::vector<double> d(s.particles.fluid_count, s.kernel.value(0.0));
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = 0; j < partners; ++j) {
      const double r = s.box().separation(x[i], x[j]).norm();
      if (j != i && r < s.kernel.cutoff()) d[i] += s.kernel.value(r);
    }
  return d;
}

// The brute-force densities of the fluid among itself, checked against the passes' (~250 terms
// of O(d/250) each, summed in other orders: a few ulp of d); the force checks build on them.
std::vector<double> checked_fluid_densities(const System& s, const std::vector<double>& engine_density) {
  std::vector<double> d = brute_force_densities(s, s.particles.fluid_count);
  EXPECT_LT(largest_relative_difference(engine_density, d), 1e-13);
  return d;
}

// The paper's single-sphere box at dx 0.2 (about 10⁴ fluid particles, 16 blocks), sheared,
// a few steps on: walls, a sphere, a disordered flow and (Oldroyd-B, De 1) stresses.
Simulation sheared_sphere_scene(bool polymer) {
  test::SphereCase c;
  c.dx = 0.2;
  c.strain = 0.1;
  c.deborah = polymer ? 1.0 : 0.0;
  Simulation sim(parse_scene_text(c.json()));
  sim.advance(3);
  return sim;
}

struct PassResults {
  std::vector<double> density;
  std::vector<Vec3> acceleration;
  std::vector<Mat3> kappa;
  std::vector<std::array<double, 6>> drag;
  WallForces walls;
  std::vector<Vec3> sphere_force, sphere_torque;
};

PassResults run_passes(System& s) {
  compute_number_density(s);
  PassResults r;
  r.walls = compute_forces(s);
  const Particles& p = s.particles;
  r.density.assign(p.number_density.begin(), p.number_density.begin() + static_cast<std::ptrdiff_t>(p.fluid_count));
  r.acceleration.assign(p.acceleration.begin(), p.acceleration.begin() + static_cast<std::ptrdiff_t>(p.fluid_count));
  if (!p.velocity_gradient.empty())
    r.kappa.assign(p.velocity_gradient.begin(), p.velocity_gradient.begin() + static_cast<std::ptrdiff_t>(p.fluid_count));
  if (!p.boundary_drag.empty())
    r.drag.assign(p.boundary_drag.begin(), p.boundary_drag.begin() + static_cast<std::ptrdiff_t>(p.fluid_count));
  if (s.spheres) {
    r.sphere_force = s.spheres->force;
    r.sphere_torque = s.spheres->torque;
  }
  return r;
}

// Mutual entries of clusters with fewer than 8 members, whose unused lanes (repeating the
// last member) must not reach the partner.
std::size_t mutual_entries_of_partial_clusters(const NeighbourList& list) {
  std::size_t n = 0;
  for (std::size_t c = 0; c < list.cluster_count(); ++c)
    if (list.cluster_size(c) < NeighbourList::cluster_width) n += list.mirrored_begin(c) - list.mutual_begin(c);
  return n;
}

// The list of the same positions rebuilt with or without mutual pairs.
void rebuild_list(System& s, bool mutual) {
  s.neighbours.set_mutual_pairs(mutual, 256);
  s.neighbours.build(s.particles.position, s.particles.fluid_count, s.box(), s.kernel.cutoff(), s.neighbour_skin);
}

TEST(MutualPairs, NewtonianPassesMatchABruteForcePairSum) {
  Simulation sim = disordered_periodic_box(false);
  System& s = sim.system();
  ASSERT_TRUE(s.neighbours.mutual_pairs());
  ASSERT_GE(s.neighbours.block_count(), 3u);
  ASSERT_GT(mutual_entries_of_partial_clusters(s.neighbours), 0u);
  const PassResults engine = run_passes(s);

  const std::size_t n = s.particles.fluid_count;
  const auto& x = s.particles.position;
  const auto& v = s.particles.velocity;
  const QuinticKernel& kernel = s.kernel;
  const double rc = kernel.cutoff();
  const std::vector<double> d = checked_fluid_densities(s, engine.density);

  // m a_i = Σ_j [2(D+2)η_s W'(e·v_ij)/(r d_i d_j) − W'(P_i/d_i² + P_j/d_j²)] e, P = c²(m d − ρ₀).
  const double viscous = s.solvent.pair_coefficient(), mass = s.equation_of_state.particle_mass;
  std::vector<double> p_over_d2(n);
  for (std::size_t i = 0; i < n; ++i) p_over_d2[i] = s.equation_of_state.pressure(d[i]) / (d[i] * d[i]);
  double worst_force = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 force = Vec3::Zero();
    double magnitude = 0.0;  // Σ_j |f_ij|: the scale of the sum's round-off
    for (std::size_t j = 0; j < n; ++j) {
      const Vec3 rij = s.box().separation(x[i], x[j]);
      const double r = rij.norm();
      if (j == i || r >= rc) continue;
      const Vec3 e = rij / r;
      const double dw = kernel.derivative(r);
      const double along = viscous * dw * e.dot(v[i] - v[j]) / (r * d[i] * d[j]) - dw * (p_over_d2[i] + p_over_d2[j]);
      force += along * e;
      magnitude += std::abs(along);
    }
    // ~250 terms, in another order, from inputs (d, P) that carry their own few ulp.
    worst_force = std::max(worst_force, (mass * engine.acceleration[i] - force).norm() / magnitude);
  }
  EXPECT_LT(worst_force, 1e-13);
}

// The Oldroyd-B passes in the same box with random conformations (c = I + a random symmetric
// part, positive definite): m a_i = Σ_j [−W'(Π_i/d_i² + Π_j/d_j²)·e + 2(D+2)η_s W'(e·v_ij)/(r d_i d_j) e],
// Π = P I − G(c − I), and κ_i = −Σ_j (W'/d_j) v_ij eᵀ, summed here pair by pair.
TEST(MutualPairs, OldroydBForcesAndVelocityGradientMatchABruteForcePairSum) {
  Simulation sim = disordered_periodic_box(true);
  System& s = sim.system();
  ASSERT_TRUE(s.neighbours.mutual_pairs());
  ASSERT_GT(mutual_entries_of_partial_clusters(s.neighbours), 0u);
  const PassResults engine = run_passes(s);

  const std::size_t n = s.particles.fluid_count;
  const auto& x = s.particles.position;
  const auto& v = s.particles.velocity;
  const QuinticKernel& kernel = s.kernel;
  const double rc = kernel.cutoff(), viscous = s.solvent.pair_coefficient(), mass = s.equation_of_state.particle_mass;
  const double g = 0.5 / 1.0;  // G = η_p/λ
  const std::vector<double> d = checked_fluid_densities(s, engine.density);
  std::vector<Mat3> s_over_d2(n);  // Π/d²
  for (std::size_t i = 0; i < n; ++i)
    s_over_d2[i] = (s.equation_of_state.pressure(d[i]) * Mat3::Identity() -
                    g * (s.particles.conformation[i] - Mat3::Identity())) / (d[i] * d[i]);
  double worst_force = 0.0, worst_kappa = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 force = Vec3::Zero();
    Mat3 kappa = Mat3::Zero();
    double force_magnitude = 0.0, kappa_magnitude = 0.0;  // Σ_j of each term's size: the round-off's scale
    for (std::size_t j = 0; j < n; ++j) {
      const Vec3 rij = s.box().separation(x[i], x[j]);
      const double r = rij.norm();
      if (j == i || r >= rc) continue;
      const Vec3 e = rij / r, vij = v[i] - v[j];
      const double dw = kernel.derivative(r);
      const double viscous_along = viscous * dw * e.dot(vij) / (r * d[i] * d[j]);
      force += viscous_along * e - dw * (s_over_d2[i] + s_over_d2[j]) * e;
      kappa -= (dw / d[j]) * vij * e.transpose();
      force_magnitude += std::abs(viscous_along) + std::abs(dw) * (s_over_d2[i].norm() + s_over_d2[j].norm());
      kappa_magnitude += std::abs(dw) / d[j] * vij.norm();
    }
    worst_force = std::max(worst_force, (mass * engine.acceleration[i] - force).norm() / force_magnitude);
    worst_kappa = std::max(worst_kappa, (engine.kappa[i] - kappa).norm() / kappa_magnitude);
  }
  // ~250 terms each, summed in other orders, from inputs (d, Π) with their own few ulp.
  EXPECT_LT(worst_force, 1e-13);
  EXPECT_LT(worst_kappa, 1e-13);
}

// With walls and a sphere: d_i = W(0) + Σ_j W(r_ij) over every other particle, fluid, wall or
// sphere shell, through the minimum image along x and y.
TEST(MutualPairs, DensitiesWithWallsAndASphereMatchABruteForceKernelSum) {
  Simulation sim = sheared_sphere_scene(false);
  System& s = sim.system();
  ASSERT_TRUE(s.neighbours.mutual_pairs());
  const PassResults engine = run_passes(s);
  const std::vector<double> d = brute_force_densities(s, s.particles.position.size());
  EXPECT_GT(largest_relative_difference(d, brute_force_densities(s, s.particles.fluid_count)), 0.1)
      << "the walls and the sphere add to the densities near them";
  EXPECT_LT(largest_relative_difference(engine.density, d), 1e-13);
}

class WalledScene : public ::testing::TestWithParam<bool> {};

TEST_P(WalledScene, MutualPairsAgreeWithTheOneSidedListWithWallsAndASphere) {
  const bool polymer = GetParam();
  Simulation sim = sheared_sphere_scene(polymer);
  System& s = sim.system();
  ASSERT_TRUE(s.neighbours.mutual_pairs());
  ASSERT_GE(s.neighbours.block_count(), 3u);
  rebuild_list(s, true);
  ASSERT_GT(mutual_entries_of_partial_clusters(s.neighbours), 0u);
  const PassResults mutual = run_passes(s);  // prunes: reads the whole list
  // Again at the same positions: the density pass reads its pruned copy instead of the whole
  // list, and the entries it leaves out add exact zeros on both sides of a mutual pair. (The
  // force pass reads that copy both times; pruned_entries_test holds it to the whole list.)
  const PassResults mutual_from_copy = run_passes(s);
  EXPECT_EQ(mutual.density, mutual_from_copy.density);
  std::size_t mutual_entries = 0, fluid_entries = 0;
  for (std::size_t c = 0; c < s.neighbours.cluster_count(); ++c) {
    mutual_entries += s.neighbours.mirrored_begin(c) - s.neighbours.mutual_begin(c);
    fluid_entries += s.neighbours.boundary_begin(c) - s.neighbours.cluster_begin(c);
  }
  EXPECT_GT(static_cast<double>(mutual_entries), 0.15 * static_cast<double>(fluid_entries));
  rebuild_list(s, false);
  const PassResults one_sided = run_passes(s);

  const std::size_t n = s.particles.fluid_count;
  const double mass = s.equation_of_state.particle_mass, viscous = s.solvent.pair_coefficient();
  const auto& x = s.particles.position;
  const auto& v = s.particles.velocity;
  double worst_density = 0.0, worst_force = 0.0, worst_kappa = 0.0, worst_drag = 0.0, largest_force = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    worst_density = std::max(worst_density, std::abs(mutual.density[i] - one_sided.density[i]) / one_sided.density[i]);
    // The scale of the sums' round-off: the magnitudes of their fluid terms, and the sum itself
    // (the boundary terms, one-sided in both, are added to partial sums that differ). A
    // term of the force: |viscous part| + |W'|(‖Π_i/d_i²‖ + ‖Π_j/d_j²‖); of κ: |W'| |v_ij|/d_j.
    const Particles& p = s.particles;
    auto stress_norm = [&](std::size_t k) {
      if (!polymer) return std::sqrt(3.0) * std::abs(p.pressure_over_density2[k]);
      const auto& m = p.stress_over_density2[k];
      return std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + 2.0 * (m[3] * m[3] + m[4] * m[4] + m[5] * m[5]));
    };
    double magnitude = (mass * one_sided.acceleration[i]).norm();
    double kappa_magnitude = polymer ? one_sided.kappa[i].norm() : 0.0;
    for_each_partner(s.neighbours, x.data(), i, s.kernel.cutoff() * s.kernel.cutoff(),
                     [&](std::uint32_t j, const Vec3& r, double r2) {
      if (j >= n) return;
      const double rij = std::sqrt(r2), dw = s.kernel.derivative(rij);
      const Vec3 e = r / rij;
      magnitude += std::abs(viscous * dw * e.dot(v[i] - v[j]) * p.inverse_density[i] * p.inverse_density[j] / rij) +
                   std::abs(dw) * (stress_norm(i) + stress_norm(j));
      kappa_magnitude += std::abs(dw) * p.inverse_density[j] * (v[i] - v[j]).norm();
    });
    worst_force = std::max(worst_force, mass * (mutual.acceleration[i] - one_sided.acceleration[i]).norm() / magnitude);
    if (polymer) worst_kappa = std::max(worst_kappa, (mutual.kappa[i] - one_sided.kappa[i]).norm() / kappa_magnitude);
    largest_force = std::max(largest_force, mass * one_sided.acceleration[i].norm());
    // The drag's terms, |c|(1 + ratio) e eᵀ with c ∝ 1/d_i², all share a sign on the diagonal:
    // its trace is the sum of their magnitudes, and d_i differs by round-off.
    const auto& drag = one_sided.drag[i];
    const double drag_scale = std::abs(drag[0] + drag[1] + drag[2]);
    for (int k = 0; k < 6; ++k)
      worst_drag = std::max(worst_drag, drag_scale > 0.0 ? std::abs(mutual.drag[i][k] - drag[k]) / drag_scale : 0.0);
  }
  EXPECT_LT(worst_density, 1e-13);
  EXPECT_LT(worst_force, 1e-13);
  EXPECT_LT(worst_kappa, 1e-13);
  EXPECT_LT(worst_drag, 1e-13);
  // The reactions: sums over every boundary pair, in another order of the clusters.
  const double reaction_scale = largest_force * static_cast<double>(n);
  EXPECT_LT((mutual.walls.top - one_sided.walls.top).norm(), 1e-13 * reaction_scale);
  EXPECT_LT((mutual.walls.bottom - one_sided.walls.bottom).norm(), 1e-13 * reaction_scale);
  EXPECT_LT((mutual.sphere_force[0] - one_sided.sphere_force[0]).norm(), 1e-13 * reaction_scale);
  EXPECT_LT((mutual.sphere_torque[0] - one_sided.sphere_torque[0]).norm(), 1e-13 * reaction_scale);
}

// The sample's pass (the flow fields and the energy budget, engine/observe/energy_budget.hpp)
// with mutual pairs over the density pass's pruned copy, against the same pass over a one-sided
// list of the same positions: every particle's θ^visc, θ^elast, Q and λ_D and every column of the
// budget, to round-off of their terms' sums (a missed partner side moves a particle's θ by its
// share, ~1/250 of it, and the budget's rates by as much).
TEST_P(WalledScene, TheSamplePassWithMutualPairsAgreesWithTheOneSidedList) {
  const bool polymer = GetParam();
  Simulation sim = sheared_sphere_scene(polymer);
  System& s = sim.system();
  rebuild_list(s, true);
  ASSERT_GT(mutual_entries_of_partial_clusters(s.neighbours), 0u);
  compute_number_density(s);
  ASSERT_TRUE(s.pruned.holds_for(s.neighbours.builds(), s.time)) << "the sample pass must read the pruned copy";
  const SampleObservables mutual = observe_fields_and_budget(s);
  rebuild_list(s, false);
  compute_number_density(s);
  const SampleObservables one_sided = observe_fields_and_budget(s);

  auto expect_near_fields = [&](const std::vector<double>& got, const std::vector<double>& want, const char* what) {
    ASSERT_EQ(got.size(), want.size()) << what;
    double scale = 0.0, worst = 0.0;
    for (const double w : want) scale = std::max(scale, std::abs(w));
    for (std::size_t i = 0; i < want.size(); ++i) worst = std::max(worst, std::abs(got[i] - want[i]));
    EXPECT_GT(scale, 0.0) << what;
    EXPECT_LT(worst, 1e-12 * scale) << what;
  };
  expect_near_fields(mutual.fields.viscous_dissipation, one_sided.fields.viscous_dissipation, "theta_visc");
  expect_near_fields(mutual.fields.extension_rate, one_sided.fields.extension_rate, "extension rate");
  expect_near_fields(mutual.fields.flow_type, one_sided.fields.flow_type, "flow type");
  if (polymer) expect_near_fields(mutual.fields.elastic_dissipation, one_sided.fields.elastic_dissipation, "theta_elast");
  // Each column against the budget's largest term (the rates are differences of sums of it).
  const EnergyBudget& a = mutual.budget;
  const EnergyBudget& b = one_sided.budget;
  const double scale = std::max({std::abs(b.boundary_power), std::abs(b.viscous_dissipation), std::abs(b.kinetic)});
  for (const auto& [name, member] : energy_budget_columns(s))
    EXPECT_LT(std::abs(a.*member - b.*member), 1e-12 * scale) << name;
  EXPECT_LT(std::abs(mutual.fields.mean_viscous_dissipation - one_sided.fields.mean_viscous_dissipation),
            1e-12 * one_sided.fields.mean_viscous_dissipation);
}

INSTANTIATE_TEST_SUITE_P(Matrix, WalledScene, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "PolymerLaw" : "Newtonian"; });

// A block is one task, its clusters in order: the sums do not depend on the threads.
TEST(MutualPairs, OneAndTwoThreadsGiveTheSameBits) {
  for (const int scene : {0, 1, 2}) {
    const char* name = scene == 0 ? "periodic" : scene == 1 ? "walled, Newtonian" : "walled, Oldroyd-B";
    Simulation sim = scene == 0 ? disordered_periodic_box(false) : sheared_sphere_scene(scene == 2);
    System& s = sim.system();
    ASSERT_TRUE(s.neighbours.mutual_pairs());
    PassResults one, two;
    SampleObservables sample_one, sample_two;  // the sample's pass too
    {
      tbb::global_control cap(tbb::global_control::max_allowed_parallelism, 1);
      one = run_passes(s);
      sample_one = observe_fields_and_budget(s);
    }
    {
      tbb::global_control cap(tbb::global_control::max_allowed_parallelism, 2);
      two = run_passes(s);
      sample_two = observe_fields_and_budget(s);
    }
    EXPECT_EQ(sample_one.fields.viscous_dissipation, sample_two.fields.viscous_dissipation) << name;
    EXPECT_EQ(sample_one.fields.flow_type, sample_two.fields.flow_type) << name;
    for (const auto& [column, member] : energy_budget_columns(s))
      EXPECT_EQ(sample_one.budget.*member, sample_two.budget.*member) << name << ", " << column;
    EXPECT_EQ(one.density, two.density) << name;
    EXPECT_EQ(one.acceleration, two.acceleration) << name;
    EXPECT_EQ(one.kappa, two.kappa) << name;
    EXPECT_EQ(one.walls.top, two.walls.top) << name;
    EXPECT_EQ(one.walls.bottom, two.walls.bottom) << name;
    EXPECT_EQ(one.sphere_force, two.sphere_force) << name;
    EXPECT_EQ(one.sphere_torque, two.sphere_torque) << name;
    EXPECT_EQ(one.drag, two.drag) << name;
  }
}

}  // namespace
}  // namespace vesph
