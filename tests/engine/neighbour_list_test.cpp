// The neighbour list against a brute-force search over every particle and periodic
// image, and the vectorised density pass against a brute-force kernel sum: the pair
// loops read partners, images and distances only through these.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "engine/neighbour/neighbour_list.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/step/density_phase.hpp"

namespace vesph {
namespace {

using Pair = std::tuple<std::uint32_t, int, int, int>;  // partner, image along x, y, z

std::vector<Pair> listed_pairs(const NeighbourList& list, std::size_t i) {
  std::vector<Pair> out;
  for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
    const std::uint32_t e = list.entries()[k];
    out.emplace_back(list.partner(k), NeighbourList::image_along(e, 0), NeighbourList::image_along(e, 1),
                     NeighbourList::image_along(e, 2));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Pair> brute_force_pairs(const std::vector<Vec3>& x, std::size_t i, const Box& box, double reach) {
  std::vector<Pair> out;
  const int z_images = box.periodic_z ? 1 : 0;
  for (std::uint32_t j = 0; j < x.size(); ++j) {
    if (j == i) continue;
    for (int iz = -z_images; iz <= z_images; ++iz)
      for (int iy = -1; iy <= 1; ++iy)
        for (int ix = -1; ix <= 1; ++ix) {
          const Vec3 shift(ix * box.length.x(), iy * box.length.y(), iz * box.length.z());
          if ((x[i] - x[j] - shift).squaredNorm() < reach * reach) out.emplace_back(j, ix, iy, iz);
        }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Vec3> random_positions(std::size_t n, const Vec3& lo, const Vec3& hi, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(n);
  for (auto& p : x) p = lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
  return x;
}

// Boxes from the thinnest the scene validation accepts (2 cutoffs, where a partner can
// be listed directly and through an image) to several reaches.
TEST(NeighbourList, MatchesBruteForceInFullyPeriodicBoxes) {
  const double cutoff = 0.4, skin = 0.04, reach = cutoff + skin;
  std::mt19937 rng(7);
  for (const Vec3 length : {Vec3(0.8, 0.8, 0.8), Vec3(1.3, 0.9, 2.1), Vec3(2.0, 2.0, 2.0)}) {
    Box box;
    box.length = length;
    box.periodic_z = true;
    const std::vector<Vec3> x = random_positions(400, Vec3::Zero(), length, rng);
    NeighbourList list;
    list.build(x, x.size(), box, cutoff, skin);
    std::size_t entries = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto expected = brute_force_pairs(x, i, box, reach);
      ASSERT_EQ(listed_pairs(list, i), expected) << "particle " << i << " in box " << length.transpose();
      EXPECT_EQ(list.boundary_begin(i), list.end(i));  // no boundary particles
      entries += expected.size();
    }
    EXPECT_EQ(list.entry_count(), entries);
  }
}

// Walls: z is not periodic; boundary particles (indices from fluid_count on) sit below
// and above the fluid and are listed after every fluid partner.
TEST(NeighbourList, ListsFluidPartnersBeforeBoundaryOnesBetweenWalls) {
  const double cutoff = 0.4, skin = 0.04, reach = cutoff + skin;
  std::mt19937 rng(11);
  Box box;
  box.length = Vec3(1.2, 0.9, 1.5);
  box.periodic_z = false;
  std::vector<Vec3> x = random_positions(500, Vec3::Zero(), box.length, rng);
  const std::size_t fluid = x.size();
  for (const auto& p : random_positions(150, Vec3(0, 0, -reach), Vec3(1.2, 0.9, 0.0), rng)) x.push_back(p);
  for (const auto& p : random_positions(150, Vec3(0, 0, 1.5), Vec3(1.2, 0.9, 1.5 + reach), rng)) x.push_back(p);
  NeighbourList list;
  list.build(x, fluid, box, cutoff, skin);
  std::size_t with_boundary = 0;
  for (std::size_t i = 0; i < fluid; ++i) {
    ASSERT_EQ(listed_pairs(list, i), brute_force_pairs(x, i, box, reach)) << "particle " << i;
    for (std::size_t k = list.begin(i); k < list.boundary_begin(i); ++k) EXPECT_LT(list.partner(k), fluid);
    for (std::size_t k = list.boundary_begin(i); k < list.end(i); ++k) EXPECT_GE(list.partner(k), fluid);
    for (std::size_t k = list.begin(i); k < list.end(i); ++k)
      EXPECT_EQ(NeighbourList::image_along(list.entries()[k], 2), 0);
    with_boundary += list.boundary_begin(i) < list.end(i);
  }
  EXPECT_GT(with_boundary, fluid / 4);  // the case is exercised
}

// d_i = W(0) + Σ_j W(|r_ij|) over the minimum images within the cutoff, summed here
// particle by particle; the engine's (vectorised where the machine allows) pass must
// agree to round-off on a disordered configuration.
TEST(DensityPass, MatchesBruteForceKernelSumOnDisorderedParticles) {
  const SceneSpec spec = parse_scene_text(
      R"({"box": [1.0, 0.9, 1.1], "dx": 0.1, "cutoff": 0.4, "boundaries": "periodic",
          "fluid": {"density": 1.0, "solvent_viscosity": 1.0, "sound_speed": 10.0}, "run": {"time": 1.0}})");
  Simulation sim(spec);
  System& s = sim.system();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  for (std::size_t i = 0; i < s.particles.fluid_count; ++i)
    s.particles.position[i] = s.box().wrap(s.particles.position[i] + Vec3(jitter(rng), jitter(rng), jitter(rng)));
  sim.refresh();
  compute_number_density(s);
  const QuinticKernel& kernel = s.kernel;
  const auto& x = s.particles.position;
  double largest = 0.0;
  for (std::size_t i = 0; i < s.particles.fluid_count; ++i) {
    double d = kernel.value(0.0);
    for (std::size_t j = 0; j < s.particles.fluid_count; ++j) {
      if (j == i) continue;
      const double r = s.box().separation(x[i], x[j]).norm();
      if (r < kernel.cutoff()) d += kernel.value(r);
    }
    largest = std::max(largest, std::abs(s.particles.number_density[i] - d) / d);
  }
  // ~250 terms of O(d/250) each: the summation orders differ by a few ulp per term.
  EXPECT_LT(largest, 1e-13);
}

}  // namespace
}  // namespace vesph
