#include "engine/scene/sound_speed_choice.hpp"

#include <cmath>
#include <cstdio>

#include "engine/fluid/steady_shear.hpp"

namespace vesph {

double CompressibilityLaw::bias(double stiffness) const { return -coefficient * std::pow(stiffness, -exponent); }

double CompressibilityLaw::stiffness_for(double tolerance) const {
  return std::pow(coefficient / tolerance, 1.0 / exponent);
}

bool law_measured_at(double stiffness) { return stiffness >= kLawLowestStiffness && stiffness <= kLawHighestStiffness; }

double compressibility_stiffness(const SceneSpec& spec, double sound_speed) {
  return spec.fluid.density * sound_speed * sound_speed / (spec.fluid.total_viscosity() * spec.shear_rate);
}

ChosenSoundSpeed choose_sound_speed(const SceneSpec& spec, double tolerance) {
  const double rho0 = spec.fluid.density;
  ChosenSoundSpeed chosen{std::sqrt(kMeasuredCompressibility.stiffness_for(tolerance) *
                                    spec.fluid.total_viscosity() * spec.shear_rate / rho0),
                          {tolerance, "compressibility"}};
  const auto at_least = [&](double sound_speed, const char* clause) {
    if (sound_speed > chosen.sound_speed) chosen = {sound_speed, {tolerance, clause}};
  };
  if (const auto& p = spec.fluid.polymer)
    at_least(std::sqrt(kStiffnessOverNormalStress *
                       oldroyd_b_first_normal_stress(p->viscosity, p->relaxation_time, spec.shear_rate) / rho0),
             "normal stress");
  if (spec.boundaries == Boundaries::walls) at_least(spec.wall_speed() / kMaxChosenMach, "Mach number");
  return chosen;
}

std::string sound_speed_account(const SceneSpec& spec) {
  char text[400];
  const int n = std::snprintf(text, sizeof text, "sound speed c_s = %.4g", spec.fluid.sound_speed);
  std::string out(text, n);
  if (const auto& how = spec.fluid.sound_speed_choice) {
    std::snprintf(text, sizeof text, " (chosen, limited by %s; tolerance %.3g %%)", how->limited_by.c_str(),
                  100 * how->tolerance);
    out += text;
  } else {
    out += " (given)";
  }
  if (spec.shear_rate > 0.0) {
    const double k = compressibility_stiffness(spec, spec.fluid.sound_speed);
    std::snprintf(text, sizeof text, ", rho0 c_s^2/(eta_t gamma) = %.4g: %s compressibility bias %+.2f %% on eta_r", k,
                  law_measured_at(k) ? "measured" : "extrapolated (the law was measured for K 5-320)",
                  100 * kMeasuredCompressibility.bias(k));
    out += text;
  }
  return out;
}

}  // namespace vesph
