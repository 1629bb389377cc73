// The density pass keeps, per cluster, exactly the listed entries with a member within the
// cutoff (in the list's order; of the fluid ones all but the mirrored, which hold mutual
// pairs again: NeighbourList::mutual_pairs), and the force pass over those gives, bit for bit, what it
// gives over the whole list: accelerations, κ, the implicit drag, the wall reactions and
// the sphere's force and torque, in a walled Oldroyd-B scene with a sphere.
#include <gtest/gtest.h>

#include <vector>

#include "engine/run/simulation.hpp"
#include "engine/step/density_phase.hpp"
#include "engine/step/force_phase.hpp"
#include "tests/engine/sphere_scenes.hpp"

namespace vesph {
namespace {

Simulation sheared_sphere_scene() {
  test::SphereCase c;
  c.deborah = 1.0;
  c.strain = 0.1;
  Simulation sim(parse_scene_text(c.json()));
  sim.advance(5);  // off the lattice: the velocities and c have structure
  return sim;
}

// Entries of [begin, end) with a member of cluster c closer than the cutoff, in order (scalar).
std::vector<std::uint32_t> near_entries(const System& s, std::size_t c, std::size_t begin, std::size_t end) {
  const NeighbourList& list = s.neighbours;
  const double rc2 = s.kernel.cutoff() * s.kernel.cutoff();
  std::vector<std::uint32_t> near;
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t e = list.entries()[k];
    const Vec3 xj = s.particles.position[NeighbourList::index_of(e)] + list.shift_of_image()[NeighbourList::image_of(e)];
    bool any = false;
    for (std::size_t lane = 0; lane < list.cluster_size(c); ++lane)
      any = any || (s.particles.position[list.cluster_members(c)[lane]] - xj).squaredNorm() < rc2;
    if (any) near.push_back(e);
  }
  return near;
}

TEST(CutoffEntries, AreTheListedEntriesWithAMemberWithinTheCutoff) {
  Simulation sim = sheared_sphere_scene();
  System& s = sim.system();
  compute_number_density(s);
  const NeighbourList& list = s.neighbours;
  const CutoffEntries& within = s.within_cutoff;
  std::size_t kept = 0, boundary_kept = 0;
  for (std::size_t c = 0; c < list.cluster_count(); ++c) {
    const auto* first = within.entries.data();
    const std::vector<std::uint32_t> fluid(first + list.cluster_begin(c), first + list.cluster_begin(c) + within.fluid[c]);
    const std::vector<std::uint32_t> mutual(first + list.cluster_begin(c) + within.fluid[c] - within.mutual[c],
                                            first + list.cluster_begin(c) + within.fluid[c]);
    const std::vector<std::uint32_t> boundary(first + list.boundary_begin(c),
                                              first + list.boundary_begin(c) + within.boundary[c]);
    // Every fluid entry but the mirrored ones (mutual pairs listed again), the mutual ones last.
    ASSERT_EQ(fluid, near_entries(s, c, list.cluster_begin(c), list.mirrored_begin(c))) << "cluster " << c;
    ASSERT_EQ(mutual, near_entries(s, c, list.mutual_begin(c), list.mirrored_begin(c))) << "cluster " << c;
    ASSERT_EQ(boundary, near_entries(s, c, list.boundary_begin(c), list.cluster_end(c))) << "cluster " << c;
    kept += fluid.size() + boundary.size();
    boundary_kept += boundary.size();
  }
  EXPECT_GT(boundary_kept, 0u) << "the scene's walls and sphere are within reach";
  // The cutoff sphere around a cluster's members against the reach around its bounding box.
  EXPECT_LT(static_cast<double>(kept), 0.9 * static_cast<double>(list.entry_count()));
}

TEST(CutoffEntries, TheForcePassOverThemEqualsItOverTheWholeListBitForBit) {
  Simulation sim = sheared_sphere_scene();
  System& s = sim.system();
  compute_number_density(s);
  const WallForces pruned = compute_forces(s);
  const Particles with_kept = s.particles;
  const Vec3 sphere_force = s.spheres->force[0], sphere_torque = s.spheres->torque[0];

  // Every listed entry "kept" (but the mirrored ones): the force pass then runs over the whole list.
  const NeighbourList& list = s.neighbours;
  CutoffEntries& within = s.within_cutoff;
  within.entries.assign(list.entries(), list.entries() + list.entry_count());
  for (std::size_t c = 0; c < list.cluster_count(); ++c) {
    within.fluid[c] = static_cast<std::uint32_t>(list.mirrored_begin(c) - list.cluster_begin(c));
    within.mutual[c] = static_cast<std::uint32_t>(list.mirrored_begin(c) - list.mutual_begin(c));
    within.boundary[c] = static_cast<std::uint32_t>(list.cluster_end(c) - list.boundary_begin(c));
  }
  const WallForces whole = compute_forces(s);
  EXPECT_EQ(pruned.bottom, whole.bottom);
  EXPECT_EQ(pruned.top, whole.top);
  EXPECT_EQ(sphere_force, s.spheres->force[0]);
  EXPECT_EQ(sphere_torque, s.spheres->torque[0]);
  ASSERT_FALSE(s.particles.boundary_drag.empty());
  for (std::size_t i = 0; i < s.particles.fluid_count; ++i) {
    ASSERT_EQ(with_kept.acceleration[i], s.particles.acceleration[i]) << i;
    ASSERT_EQ(with_kept.velocity_gradient[i], s.particles.velocity_gradient[i]) << i;
    ASSERT_EQ(with_kept.boundary_drag[i], s.particles.boundary_drag[i]) << i;
  }
}

TEST(CutoffEntries, AForcePassWithoutTheDensityPassOfItsPositionsIsRefused) {
  Simulation sim = sheared_sphere_scene();
  System& s = sim.system();
  s.time += 1e-3;  // positions of another time than the density pass saw
  EXPECT_THROW((void)compute_forces(s), std::logic_error);
}

}  // namespace
}  // namespace vesph
