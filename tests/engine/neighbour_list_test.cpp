// The neighbour list against a brute-force search over every particle and periodic
// image, and the vectorised density pass against a brute-force kernel sum: the pair
// loops read partners, images and distances only through these.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "engine/neighbour/neighbour_list.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/step/density_phase.hpp"
#include "engine/neighbour/partner_traversal.hpp"

namespace vesph {
namespace {

using Pair = std::tuple<std::uint32_t, int, int, int>;  // partner, image along x, y, z

Pair pair_of(std::uint32_t entry) {
  return {NeighbourList::index_of(entry), NeighbourList::image_along(entry, 0), NeighbourList::image_along(entry, 1),
          NeighbourList::image_along(entry, 2)};
}

std::vector<Pair> listed(const NeighbourList& list, std::size_t begin, std::size_t end) {
  std::vector<Pair> out;
  for (std::size_t k = begin; k < end; ++k) out.push_back(pair_of(list.entries()[k]));
  std::sort(out.begin(), out.end());
  return out;
}

// Partners j in [first, last) and images within `reach` of the box [lo, hi] (a point when lo = hi).
std::vector<Pair> brute_force_pairs(const std::vector<Vec3>& x, std::size_t first, std::size_t last, const Vec3& lo,
                                    const Vec3& hi, const Box& box, double reach) {
  std::vector<Pair> out;
  const int z_images = box.periodic_z ? 1 : 0;
  for (std::size_t j = first; j < last; ++j)
    for (int iz = -z_images; iz <= z_images; ++iz)
      for (int iy = -1; iy <= 1; ++iy)
        for (int ix = -1; ix <= 1; ++ix) {
          const Vec3 xj = x[j] + Vec3(ix * box.length.x(), iy * box.length.y(), iz * box.length.z());
          const Vec3 gap = (lo - xj).cwiseMax(xj - hi).cwiseMax(0.0);
          if (gap.squaredNorm() < reach * reach) out.emplace_back(static_cast<std::uint32_t>(j), ix, iy, iz);
        }
  std::sort(out.begin(), out.end());
  return out;
}

// The partners of fluid particle i the scalar traversal (observers) visits: its cluster's
// entries within the reach of i, i itself left out, then its boundary entries.
std::vector<Pair> traversed_pairs(const NeighbourList& list, const std::vector<Vec3>& x, std::size_t i, double reach) {
  std::vector<Pair> out;
  for_each_partner(list, x.data(), i, reach * reach, [&](std::uint32_t j, const Vec3& r, double) {
    const Vec3 shift = x[i] - x[j] - r;  // the image's period multiples
    out.emplace_back(j, static_cast<int>(std::lround(shift.x() / list.period().x())),
                     static_cast<int>(std::lround(shift.y() / list.period().y())),
                     static_cast<int>(std::lround(shift.z() / list.period().z())));
  });
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Vec3> random_positions(std::size_t n, const Vec3& lo, const Vec3& hi, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(n);
  for (auto& p : x) p = lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
  return x;
}

// Every fluid particle is a member of exactly one cluster, the one cluster_of names;
// unused lanes repeat the last member; each cluster lists exactly the fluid particles
// and images within the reach of its members' bounding box, then exactly the boundary
// ones, those sorted by index.
void expect_clusters_match_brute_force(const NeighbourList& list, const std::vector<Vec3>& x, std::size_t fluid,
                                       const Box& box, double reach) {
  std::vector<int> seen(fluid, 0);
  for (std::size_t c = 0; c < list.cluster_count(); ++c) {
    const std::uint32_t* m = list.cluster_members(c);
    const std::size_t size = list.cluster_size(c);
    ASSERT_GE(size, 1u);
    ASSERT_LE(size, NeighbourList::cluster_width);
    Vec3 lo = x[m[0]], hi = x[m[0]];
    for (std::size_t lane = 0; lane < NeighbourList::cluster_width; ++lane) {
      if (lane >= size) {
        EXPECT_EQ(m[lane], m[size - 1]);
        continue;
      }
      ASSERT_LT(m[lane], fluid);
      ++seen[m[lane]];
      EXPECT_EQ(list.cluster_of(m[lane]), c);
      lo = lo.cwiseMin(x[m[lane]]);
      hi = hi.cwiseMax(x[m[lane]]);
    }
    ASSERT_EQ(listed(list, list.cluster_begin(c), list.boundary_begin(c)),
              brute_force_pairs(x, 0, fluid, lo, hi, box, reach))
        << "cluster " << c << " in box " << box.length.transpose();
    ASSERT_EQ(listed(list, list.boundary_begin(c), list.cluster_end(c)),
              brute_force_pairs(x, fluid, x.size(), lo, hi, box, reach))
        << "boundary partners of cluster " << c;
    for (std::size_t k = list.boundary_begin(c); k + 1 < list.cluster_end(c); ++k)
      EXPECT_LE(list.partner(k), list.partner(k + 1));
  }
  for (std::size_t i = 0; i < fluid; ++i) EXPECT_EQ(seen[i], 1) << "particle " << i;
}

// What a particle's scalar traversal visits: every partner and image within the reach
// (here the cutoff passed), itself left out.
void expect_traversal_matches_brute_force(const NeighbourList& list, const std::vector<Vec3>& x, std::size_t fluid,
                                          const Box& box, double reach) {
  for (std::size_t i = 0; i < fluid; ++i) {
    std::vector<Pair> expected = brute_force_pairs(x, 0, x.size(), x[i], x[i], box, reach);
    expected.erase(std::find(expected.begin(), expected.end(), Pair{static_cast<std::uint32_t>(i), 0, 0, 0}));
    ASSERT_EQ(traversed_pairs(list, x, i, reach), expected) << "particle " << i << " in box " << box.length.transpose();
  }
}

// Boxes from the thinnest the scene validation accepts (2 cutoffs, where a partner can
// be listed directly and through an image) to several reaches.
TEST(NeighbourList, MatchesBruteForceInFullyPeriodicBoxes) {
  const double cutoff = 0.4, skin = 0.04, reach = cutoff + skin;
  std::mt19937 rng(7);
  for (const Vec3& length : {Vec3(0.8, 0.8, 0.8), Vec3(1.3, 0.9, 2.1), Vec3(2.0, 2.0, 2.0)}) {
    Box box;
    box.length = length;
    box.periodic_z = true;
    const std::vector<Vec3> x = random_positions(400, Vec3::Zero(), length, rng);
    NeighbourList list;
    list.build(x, x.size(), box, cutoff, skin);
    expect_clusters_match_brute_force(list, x, x.size(), box, reach);
    expect_traversal_matches_brute_force(list, x, x.size(), box, reach);
    for (std::size_t c = 0; c < list.cluster_count(); ++c) EXPECT_EQ(list.boundary_begin(c), list.cluster_end(c));
  }
}

// Walls: z is not periodic; boundary particles (indices from fluid_count on) sit below
// and above the fluid and follow the fluid partners in each cluster's list.
TEST(NeighbourList, ListsBoundaryPartnersAfterFluidOnesBetweenWalls) {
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
  expect_clusters_match_brute_force(list, x, fluid, box, reach);
  expect_traversal_matches_brute_force(list, x, fluid, box, reach);
  std::size_t with_boundary = 0;
  for (std::size_t c = 0; c < list.cluster_count(); ++c) with_boundary += list.boundary_begin(c) < list.cluster_end(c);
  EXPECT_GT(with_boundary, list.cluster_count() / 4);  // the case is exercised
  for (std::size_t k = 0; k < list.entry_count(); ++k) EXPECT_EQ(NeighbourList::image_along(list.entries()[k], 2), 0);
}

// A reach beyond a period cannot be listed with one image either way: a clear error.
TEST(NeighbourList, RejectsAReachBeyondThePeriod) {
  Box box;
  box.length = Vec3(1.0, 0.5, 1.0);
  box.periodic_z = true;
  std::mt19937 rng(5);
  const std::vector<Vec3> x = random_positions(50, Vec3::Zero(), box.length, rng);
  NeighbourList list;
  EXPECT_THROW(list.build(x, x.size(), box, 0.4, 0.2), std::invalid_argument);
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
