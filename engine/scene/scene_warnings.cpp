#include "engine/scene/scene_warnings.hpp"

#include <cmath>
#include <cstdio>

#include "engine/fluid/steady_shear.hpp"
#include "engine/core/number_text.hpp"
#include "engine/scene/background_pressure_choice.hpp"
#include "engine/scene/sound_speed_choice.hpp"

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
  // Around a sphere η_r falls where P0 drops below the density noise's pressure, and depends on
  // P0/(η_tγ̇) at every resolution (results/sound_speed/README.md §8–9): −0.8 … −1.6 % from 30 to
  // 10 η_tγ̇ over a/dx 2.5–6.67. Half the recommended P0 is warned about, whichever key set it, in
  // scenes with spheres (a pure fluid on its lattice has no surface to leave).
  if (spec.spheres && spec.shear_rate > 0.0 && spec.boundaries == Boundaries::walls && !spec.numerics.shift_rate) {
    const double p0 = spec.fluid.background_pressure();
    const double recommended = recommended_background_pressure(spec), stress = flow_stress(spec);
    if (p0 < 0.5 * recommended) {
      const double room = choose_sound_speed(spec).sound_speed;  // the c_s the engine would take
      char b[700];
      std::snprintf(b, sizeof b,
                    "fluid.background_pressure: P0 = %.4g is %.3g times the flow stress max(eta_t gamma, N1) = %.4g, "
                    "below the %.0f times the default holds; around a sphere eta_r then falls (by 0.8-1.6 %% from 30 to "
                    "10 at a/dx 2.5-6.67) and below the density noise's pressure the fluid leaves the surface "
                    "(results/sound_speed/README.md); leave background_pressure and reference_density out%s",
                    p0, p0 / stress, stress, kBackgroundOverFlowStress,
                    !spec.fluid.sound_speed_choice && spec.fluid.sound_speed < room
                        ? (", and give sound_speed at least " + significant(room) + " (or leave it out)").c_str()
                        : "");
      out.emplace_back(b);
    }
  }
  // From K ≈ 1 000 the density noise (its pressure reaches the default P0 near K 2 000) and the
  // disordered fluid's viscosity, growing with K, bias η_r by 0.3–1 % in the momentum form; with
  // the shift at a rate η_r rises by a measured fraction per doubling of K, said with its sum.
  if (spec.spheres && spec.shear_rate > 0.0 && spec.boundaries == Boundaries::walls) {
    const double k = compressibility_stiffness(spec, spec.fluid.sound_speed);
    if (k > kHighestAdvisedStiffness) {
      const std::string advice =
          spec.fluid.sound_speed_choice
              ? "the engine chose it for the Mach number V_w/c_s <= 0.24: a narrower gap or a slower wall lowers it"
              : "keep it below " + significant(kHighestAdvisedStiffness) + " (c_s " +
                    significant(spec.fluid.sound_speed * std::sqrt(kHighestAdvisedStiffness / k)) +
                    " here) or leave sound_speed out for the engine to choose";
      char b[600];
      if (spec.numerics.shift_rate) {
        const double chosen = compressibility_stiffness(spec, choose_sound_speed(spec).sound_speed);
        std::snprintf(b, sizeof b,
                      "fluid.sound_speed: rho0 c_s^2/(eta_t gamma) = %.4g is high; around a sphere eta_r rises by up to "
                      "%.2g %% per factor 2 in it (results/sound_speed/README.md §11), +%.2g %% here against the "
                      "engine's %.3g; %s",
                      k, 100.0 * kShiftRateRisePerStiffnessDoubling,
                      100.0 * kShiftRateRisePerStiffnessDoubling * std::log2(k / chosen), chosen, advice.c_str());
      } else {
        std::snprintf(b, sizeof b,
                      "fluid.sound_speed: rho0 c_s^2/(eta_t gamma) = %.4g is high; the particles' density noise grows "
                      "with it and around a sphere biases eta_r by 0.3-1 %% (results/sound_speed/README.md §8); %s",
                      k, advice.c_str());
      }
      out.emplace_back(b);
    }
  }
  if (spec.numerics.particle_shifting > 0.0) {
    out.emplace_back(
        "numerics.particle_shifting: experimental; the shift's work is not in the energy budget, and around spheres "
        "it stirs the fluid (the dissipation exceeded the walls' input by 7 % at rho0 c_s^2/(eta_t gamma) = 320), so "
        "dissipation_relative_viscosity is not valid with it");
    if (spec.fluid.polymer && spec.spheres)
      out.emplace_back(
          "numerics.particle_shifting with a polymer matrix and spheres: the stirring stretches the polymer "
          "(measured around a sphere, Oldroyd-B De 1: mean tr c 9.4 and 37 against 5.3 without the shift, eta_r "
          "+33 % and +49 %, at rho0 c_s^2/(eta_t gamma) = 1280 and 5120; results/sound_speed/README.md), so its "
          "polymer statistics are not valid");
  }
  return out;
}

}  // namespace vesph
