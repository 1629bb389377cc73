#include "engine/scene/sound_speed_choice.hpp"

#include <cmath>
#include <cstdio>

#include "engine/scene/background_pressure_choice.hpp"

namespace vesph {

double compressibility_stiffness(const SceneSpec& spec, double sound_speed) {
  return spec.fluid.density * sound_speed * sound_speed / (spec.fluid.total_viscosity() * spec.shear_rate);
}

ChosenSoundSpeed choose_sound_speed(const SceneSpec& spec, std::optional<double> given_background_pressure) {
  const double background = given_background_pressure.value_or(recommended_background_pressure(spec));
  ChosenSoundSpeed chosen{std::sqrt(background / (kMaxBackgroundFraction * spec.fluid.density)),
                          {given_background_pressure ? "given background pressure" : "background pressure"}};
  if (spec.boundaries == Boundaries::walls && spec.wall_speed() / kMaxChosenMach > chosen.sound_speed)
    chosen = {spec.wall_speed() / kMaxChosenMach, {"Mach number"}};
  return chosen;
}

std::string sound_speed_account(const SceneSpec& spec) {
  char text[400];
  const int n = std::snprintf(text, sizeof text, "sound speed c_s = %.4g", spec.fluid.sound_speed);
  std::string out(text, n);
  if (const auto& how = spec.fluid.sound_speed_choice) {
    std::snprintf(text, sizeof text, " (chosen, limited by the %s)", how->limited_by.c_str());
    out += text;
  } else {
    out += " (given)";
  }
  const double rho0 = spec.fluid.density, c2 = spec.fluid.sound_speed * spec.fluid.sound_speed;
  const double p0 = spec.fluid.background_pressure();
  if (const auto& rate = spec.numerics.shift_rate) {
    std::snprintf(text, sizeof text,
                  ", rho0 c_s^2/(eta_t gamma) = %.4g\n  no background pressure: the transport form's shift relaxes the "
                  "packing at %.4g gamma (numerics.shift_rate)",
                  compressibility_stiffness(spec, spec.fluid.sound_speed), *rate);
  } else if (spec.shear_rate > 0.0) {
    std::snprintf(text, sizeof text,
                  ", rho0 c_s^2/(eta_t gamma) = %.4g\n  background pressure P0 = c_s^2 (rho0 - rho_ref) = %.4g (%.3g "
                  "eta_t gamma, rho_ref %.6g)",
                  compressibility_stiffness(spec, spec.fluid.sound_speed), p0,
                  p0 / (spec.fluid.total_viscosity() * spec.shear_rate), spec.fluid.reference_density);
  } else {
    std::snprintf(text, sizeof text, "\n  background pressure P0 = c_s^2 (rho0 - rho_ref) = %.4g (%.3g rho0 c_s^2, rho_ref %.6g)",
                  p0, p0 / (rho0 * c2), spec.fluid.reference_density);
  }
  out += text;
  // Where P0 acts, and the viscous operator's calibration (docs/model.md §10.4, §10.6).
  if (spec.numerics.background_pressure_form == BackgroundPressureForm::transport && !spec.numerics.shift_rate)
    out += ", in the transport velocity only (numerics.background_pressure_form \"transport\")";
  if (spec.numerics.viscous_calibration == ViscousCalibration::sliding_lattice) {
    std::snprintf(text, sizeof text, "\n  viscous operator divided by its sheared-lattice factor %.4f (numerics.viscous_calibration)",
                  sliding_lattice_viscosity_factor(spec.cutoff / spec.dx));
    out += text;
  }
  return out;
}

}  // namespace vesph
