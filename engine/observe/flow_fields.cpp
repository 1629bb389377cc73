#include "engine/observe/flow_fields.hpp"

#include <cmath>

#include "engine/fluid/oldroyd_b.hpp"
#include "engine/step/boundary_partner.hpp"
#include "engine/step/pair_loop.hpp"

namespace vesph {
namespace {
constexpr double kDimensions = 3.0;

struct Totals {
  double viscous = 0.0, elastic = 0.0;
  Totals& operator+=(const Totals& o) {
    viscous += o.viscous;
    elastic += o.elastic;
    return *this;
  }
};
}  // namespace

double flow_type_parameter(const Mat3& k) {
  const Mat3 d = 0.5 * (k + k.transpose()), w = 0.5 * (k - k.transpose());
  const double ld2 = 0.5 * d.squaredNorm(), lw2 = 0.5 * w.squaredNorm();
  return ld2 + lw2 > 0.0 ? (ld2 - lw2) / (ld2 + lw2) : 0.0;
}

FlowFields compute_flow_fields(const System& system) {
  const Particles& p = system.particles;
  const std::size_t n = p.fluid_count;
  const QuinticKernel& kernel = system.kernel;
  const BoundaryPartner boundary(system);
  const double cutoff2 = kernel.cutoff() * kernel.cutoff();
  const double eta_s = system.spec.fluid.solvent_viscosity;
  const Vec3* x = p.position.data();
  FlowFields f;
  f.viscous_dissipation.resize(n);
  f.flow_type.resize(n);
  f.extension_rate.resize(n);
  if (system.polymer) f.elastic_dissipation.resize(n);

  const Totals t = parallel_sum_over<Totals>(n, [&](std::size_t i) {
    const Vec3 vi = p.velocity[i];
    const double inv_di = 1.0 / p.number_density[i];
    double theta = 0.0;
    Mat3 kappa = Mat3::Zero();
    for_each_partner(system.neighbours, x, i, cutoff2, [&](std::uint32_t j, const Vec3& r, double r2) {
      const double rij = std::sqrt(r2);
      const Vec3 e = r / rij;
      const double dw = kernel.derivative(rij);
      const bool fluid = boundary.is_fluid(j);
      const Vec3 vij = vi - (fluid ? p.velocity[j] : boundary.velocity(i, vi, j, r));
      const double inv_dj = fluid ? 1.0 / p.number_density[j] : inv_di;
      // (3.1) with the 1/r_ij that makes Σ_i θ_i/d_i the power the viscous term
      // of (2.1) dissipates (the printed (3.1) drops it).
      const double ev = e.dot(vij);
      theta -= dw * inv_dj * ev * ev / rij;
      kappa.noalias() -= (dw * inv_dj) * vij * e.transpose();
    });
    theta *= (kDimensions + 2.0) * eta_s;
    f.viscous_dissipation[i] = theta;
    f.flow_type[i] = flow_type_parameter(kappa);
    const Mat3 d = 0.5 * (kappa + kappa.transpose());
    f.extension_rate[i] = std::sqrt(0.5 * d.squaredNorm());
    Totals out{theta * inv_di, 0.0};
    if (system.polymer) {
      const double elastic = system.polymer->elastic_dissipation(p.conformation[i]);
      f.elastic_dissipation[i] = elastic;
      out.elastic = elastic * inv_di;
    }
    return out;
  });
  const double volume = system.box().volume();
  f.mean_viscous_dissipation = t.viscous / volume;
  f.mean_elastic_dissipation = t.elastic / volume;
  return f;
}

}  // namespace vesph
