#include "engine/step/time_step.hpp"

#include <cmath>
#include <limits>

#include "engine/fluid/steady_shear.hpp"

namespace vesph {

TimeStepLimits automatic_time_step(const SceneSpec& spec) {
  const double h = QuinticKernel::smoothing_length_of(spec.cutoff);
  const double rho = spec.fluid.density;
  const double safety = spec.numerics.time_step_safety;
  double wave2 = spec.fluid.sound_speed * spec.fluid.sound_speed;
  const double tau_s = 0.125 * h * h * rho / spec.fluid.solvent_viscosity;
  double eta = spec.fluid.solvent_viscosity;
  if (const auto& p = spec.fluid.polymer) {
    const double de = spec.deborah();
    // A polymer that relaxes within the viscous time τ_s carries no elastic wave
    // but adds viscosity; one that relaxes slowly carries the wave: weight by λ/(λ + τ_s).
    const double elastic_weight = p->relaxation_time / (p->relaxation_time + tau_s);
    wave2 += elastic_weight * p->modulus() * oldroyd_b_conformation_xx(de) / rho;
    eta += (1.0 - elastic_weight) * p->viscosity;
  }
  TimeStepLimits t;
  t.safety = safety;
  t.acoustic = safety * 0.25 * h / std::sqrt(wave2);
  t.viscous = safety * 0.125 * h * h * rho / eta;
  if (spec.numerics.time_step) {
    t.chosen = *spec.numerics.time_step;
    t.limited_by = "fixed";
  } else if (t.acoustic < t.viscous) {
    t.chosen = t.acoustic;
    t.limited_by = "acoustic";
  } else {
    t.chosen = t.viscous;
    t.limited_by = "viscous";
  }
  return t;
}

double force_time_step_limit(const QuinticKernel& kernel, double safety, double max_acceleration) {
  if (!(max_acceleration > 0.0)) return std::numeric_limits<double>::infinity();
  return safety * 0.25 * std::sqrt(kernel.smoothing_length() / max_acceleration);
}

}  // namespace vesph
