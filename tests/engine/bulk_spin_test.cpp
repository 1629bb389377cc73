// The spin statistics the paper compares (figure 6) are over the bulk: spheres whose
// centres are at least 6a from both walls. A sphere nearer a wall turns differently
// (the wall's own shear and its image), so it must not enter ⟨ω_y⟩/γ̇ or the spin p.d.f.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/observe/microstructure.hpp"
#include "engine/run/simulation.hpp"

namespace vesph {
namespace {

TEST(BulkSpin, TheSpinMeanLeavesOutSpheresWithinSixRadiiOfAWall) {
  // L_z = 13a: the sphere at z = 6.5 is 6.5a from both walls, the one at z = 2 is 2a from the bottom.
  const char* scene = R"({"box": [6.0, 6.0, 13.0], "dx": 0.5,
    "fluid": {"density": 1.0, "solvent_viscosity": 8.46, "sound_speed": 60.0},
    "shear_rate": 0.5, "initial_velocity": "couette",
    "spheres": {"radius": 1.0, "placement": "explicit", "positions": [[3.0, 3.0, 6.5], [3.0, 3.0, 2.0]]},
    "run": {"strain": 1, "average_from_strain": 0.5, "sample_every_strain": 0.1}})";
  Simulation sim(parse_scene_text(scene));
  System& s = sim.system();
  s.spheres->spin = {Vec3(0.0, 0.2, 0.0), Vec3(0.0, 0.45, 0.0)};
  Microstructure micro(s);
  const auto& columns = micro.columns();
  const auto at = std::find(columns.begin(), columns.end(), "mean_spin_over_shear_rate");
  ASSERT_NE(at, columns.end());
  micro.evaluate(s);
  const StateAverages averages = average_state(s, true);
  std::vector<double> row;
  micro.sample({s, sim.wall_forces(), averages, micro.last_fields(), micro.last_budget(), true}, row);
  ASSERT_EQ(row.size(), columns.size());
  EXPECT_DOUBLE_EQ(row[static_cast<std::size_t>(at - columns.begin())], 0.2 / 0.5);  // the bulk sphere alone
  EXPECT_EQ(micro.spheres()->spin_average_over, "spheres at least 6a from the walls");
  micro.finish(s, 0.0);
  EXPECT_EQ(micro.spheres()->spin_pdf.samples(), 1u);  // one sample of the bulk sphere
}

}  // namespace
}  // namespace vesph
