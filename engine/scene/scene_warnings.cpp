#include "engine/scene/scene_warnings.hpp"

#include <cstdio>

#include "engine/fluid/steady_shear.hpp"

namespace vesph {

std::vector<std::string> scene_warnings(const SceneSpec& spec) {
  std::vector<std::string> out;
  if (spec.fluid.polymer && spec.shear_rate > 0.0) {
    const double n1 =
        oldroyd_b_first_normal_stress(spec.fluid.polymer->viscosity, spec.fluid.polymer->relaxation_time, spec.shear_rate);
    const double stiffness = spec.fluid.density * spec.fluid.sound_speed * spec.fluid.sound_speed;
    if (stiffness < 10.0 * n1) {
      char b[400];
      std::snprintf(b, sizeof b,
                    "fluid.sound_speed: rho0 c_s^2 = %.3g is only %.2g times the steady N1 = %.3g; the polymer "
                    "stress will compress the matrix by about N1/(rho0 c_s^2) and may drive the density out of its "
                    "bounds (keep rho0 c_s^2 above 10 N1: raise sound_speed, or density)",
                    stiffness, stiffness / n1, n1);
      out.emplace_back(b);
    }
  }
  // Weak compressibility: the measured η_r still moves by 1 % from Ma = V_w/c_s 0.24 to 0.12
  // in the single-sphere scene (results/convergence/single_sphere_convergence).
  if (spec.shear_rate > 0.0 && spec.boundaries == Boundaries::walls) {
    const double mach = spec.wall_speed() / spec.fluid.sound_speed;
    if (mach > 0.3) {
      char b[300];
      std::snprintf(b, sizeof b,
                    "fluid.sound_speed: Ma = V_w/c_s = %.3g; the weakly compressible model needs Ma well below 1 "
                    "(measured: eta_r moves by 1 %% between Ma 0.24 and 0.12 around a sphere); raise sound_speed",
                    mach);
      out.emplace_back(b);
    }
  }
  return out;
}

}  // namespace vesph
