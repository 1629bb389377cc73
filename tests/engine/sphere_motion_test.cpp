// Prescribed sphere motion and the rigid-field no-slip: fluid in rigid motion with a
// sphere exerts no force or torque on it (to round-off, for both no-slip rules, with the
// sphere inside the box or across its periodic edges), a
// held sphere stays put and reports what holds it, and the scene keys are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "engine/run/simulation.hpp"
#include "engine/scene/scene_json.hpp"
#include "engine/scene/scene_error.hpp"
#include "tests/engine/sphere_scenes.hpp"

namespace vesph {
namespace {

// A sphere of radius 1 spun about its fixed centre in a fully periodic Newtonian box
// wide enough (6.4 > 2(a + r_cut)) that every fluid particle within reach of its shells
// sees it through one image: at the box's centre, or across a corner of x and y, where
// its boundary particles are wrapped into the box apart from its centre and the fluid
// sees them, and the centre, through periodic images.
std::string spun_sphere_scene(const std::string& no_slip, bool across_the_corner = false) {
  const std::string placement =
      across_the_corner ? R"("placement": "explicit", "positions": [[0.2, 6.3, 3.2]])" : R"("placement": "center")";
  return R"({"box": [6.4, 6.4, 6.4], "dx": 0.4, "boundaries": "periodic",
    "fluid": {"density": 1.0, "solvent_viscosity": 2.0, "sound_speed": 10.0},
    "spheres": {"radius": 1.0, )" + placement + R"(, "motion": "spinning", "spin": [0.3, 1.0, -0.5]},
    "numerics": {"no_slip": ")" + no_slip + R"("}, "run": {"time": 0.01}})";
}

class RigidMotion : public ::testing::TestWithParam<std::tuple<std::string, bool>> {};

// The viscous pair terms are linear in the velocities and the pressure terms do not
// depend on them, so the force and torque of the rigid state less those of the state
// at rest are the viscous response to rigid motion, which must vanish. The scale is the
// Stokes torque 8πηa³|Ω| (and 6πηa|V|): the surface-point form gave 0.18 of it.
TEST_P(RigidMotion, FluidMovingRigidlyWithTheSphereExertsNoForceOrTorque) {
  Simulation sim(parse_scene_text(spun_sphere_scene(std::get<0>(GetParam()), std::get<1>(GetParam()))));
  System& s = sim.system();
  RigidSpheres& sp = *s.spheres;
  if (std::get<1>(GetParam())) {
    std::size_t wrapped = 0;
    for (const Vec3& image : sp.image) wrapped += image.squaredNorm() > 0.0;
    ASSERT_GT(wrapped, sp.image.size() / 10) << "the sphere's boundary particles wrapped apart from its centre";
  }
  const Vec3 centre = sp.centre[0], spin = sp.spin[0], translation(0.4, -0.2, 0.7);
  const double eta = 2.0, a = 1.0;
  // Sphere moving with V, Ω; the fluid with it (rigidly) or at rest.
  auto reactions = [&](const Vec3& v, const Vec3& omega, bool fluid_moves_with_it = true) {
    sp.velocity[0] = v;
    sp.spin[0] = omega;
    for (std::size_t i = 0; i < s.particles.fluid_count; ++i)
      s.particles.velocity[i] =
          fluid_moves_with_it ? Vec3(v + omega.cross(s.box().separation(s.particles.position[i], centre))) : Vec3::Zero();
    sim.refresh();
    return std::pair{sp.force[0], sp.torque[0]};
  };
  const auto [f0, t0] = reactions(Vec3::Zero(), Vec3::Zero());
  const auto [f1, t1] = reactions(translation, spin);
  const double torque_scale = 8.0 * M_PI * eta * a * a * a * spin.norm();
  const double force_scale = 6.0 * M_PI * eta * a * translation.norm() + torque_scale / a;
  EXPECT_LT((t1 - t0).norm(), 1e-10 * torque_scale) << (t1 - t0).transpose();
  EXPECT_LT((f1 - f0).norm(), 1e-10 * force_scale) << (f1 - f0).transpose();
  // The fluid at rest around the spinning sphere is not a rigid motion: it resists.
  const auto [f2, t2] = reactions(Vec3::Zero(), spin, false);
  EXPECT_LT((t2 - t0).dot(spin), -0.3 * torque_scale * spin.norm());
}

INSTANTIATE_TEST_SUITE_P(NoSlip, RigidMotion,
                         ::testing::Combine(::testing::Values("capped", "floored"), ::testing::Bool()),
                         [](const auto& info) {
                           return std::get<0>(info.param) + (std::get<1>(info.param) ? "_AcrossTheCorner" : "_Centred");
                         });

TEST(SphereMotion, HeldSphereStaysPutAndReportsTheTorqueThatHoldsIt) {
  test::SphereCase c;
  c.strain = 0.5;
  c.spheres = R"({"radius": 1.0, "placement": "center", "motion": "fixed"})";
  Simulation sim(parse_scene_text(c.json()));
  const Vec3 start = sim.system().spheres->centre[0];
  double torque = 0.0;
  const auto steps = static_cast<std::int64_t>(std::llround(c.strain / c.shear_rate() / sim.time_step()));
  for (std::int64_t k = 0; k < steps; ++k) {
    sim.advance(1);
    if (2 * k >= steps) torque += sim.system().spheres->torque[0].y();
  }
  const RigidSpheres& s = *sim.system().spheres;
  EXPECT_EQ(s.centre[0], start);
  EXPECT_EQ(s.velocity[0], Vec3::Zero());
  EXPECT_EQ(s.spin[0], Vec3::Zero());
  // The shear's vorticity is +γ̇ ŷ: the fluid turns a held sphere about +y with a torque
  // of the order of Stokes's 4πηa³γ̇ (less at this resolution, where the surface slips).
  const double stokes = 4.0 * M_PI * 8.46 * c.shear_rate();
  torque /= static_cast<double>(steps - (steps + 1) / 2);
  EXPECT_GT(torque, 0.4 * stokes);
  EXPECT_LT(torque, 1.3 * stokes);
}

TEST(SphereMotion, SpinKeyIsRequiredForSpinningAndRefusedOtherwise) {
  test::SphereCase c;
  c.spheres = R"({"radius": 1.0, "placement": "center", "motion": "spinning"})";
  try {
    (void)parse_scene_text(c.json());
    FAIL() << "accepted a spinning sphere without spin";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("spheres.spin"), std::string::npos) << e.what();
  }
  c.spheres = R"({"radius": 1.0, "placement": "center", "spin": [0, 1, 0]})";
  try {
    (void)parse_scene_text(c.json());
    FAIL() << "accepted spin for a free sphere";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("spheres.spin"), std::string::npos) << e.what();
  }
  c.spheres = R"({"radius": 1.0, "placement": "center", "motion": "glued"})";
  EXPECT_THROW((void)parse_scene_text(c.json()), SceneError);
}

// A translating sphere is carried at its prescribed velocity without turning, and the
// fluid at rest around it pulls against its motion, as Stokes drag −6πηaV does.
TEST(SphereMotion, TranslatingSphereMovesAtItsVelocityAndFeelsDragAgainstIt) {
  test::SphereCase c;
  c.strain = 0.3;
  const Vec3 v(0.4, 0.0, 0.1);
  c.spheres = R"({"radius": 1.0, "placement": "center", "motion": "translating", "velocities": [[0.4, 0.0, 0.1]]})";
  const SceneSpec spec = parse_scene_text(c.json());
  // The resolved scene keeps the velocities, so a run replays.
  EXPECT_EQ(parse_scene_text(resolved_scene_json(spec)).spheres->velocities, spec.spheres->velocities);
  Simulation sim(spec);
  const Vec3 start = sim.system().spheres->centre[0];
  const auto steps = static_cast<std::int64_t>(std::llround(c.strain / c.shear_rate() / sim.time_step()));
  sim.advance(steps);
  const RigidSpheres& s = *sim.system().spheres;
  EXPECT_EQ(s.velocity[0], v);
  EXPECT_EQ(s.spin[0], Vec3::Zero());
  // The centre is wrapped at neighbour rebuilds: compare through the nearest image.
  const Vec3 moved = sim.system().box().separation(s.centre[0], start);
  EXPECT_LT((moved - v * sim.system().time).norm(), 1e-9);
  // Along V the drag must oppose it (the shear adds a force across V, not along it).
  EXPECT_LT(s.force[0].dot(v), -0.1 * 6.0 * M_PI * 8.46 * v.squaredNorm());
}

TEST(SphereMotion, VelocitiesAreRequiredForTranslatingOnePerSphereAndRefusedOtherwise) {
  test::SphereCase c;
  for (const char* spheres :
       {R"({"radius": 1.0, "placement": "center", "motion": "translating"})",
        R"({"radius": 1.0, "placement": "center", "motion": "translating", "velocities": [[1, 0, 0], [0, 1, 0]]})",
        R"({"radius": 1.0, "placement": "center", "velocities": [[1, 0, 0]]})"}) {
    c.spheres = spheres;
    try {
      (void)parse_scene_text(c.json());
      ADD_FAILURE() << "accepted " << spheres;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("spheres.velocities"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vesph
