#include "engine/observe/microstructure.hpp"

#include <Eigen/LU>
#include <cmath>

#include "engine/fluid/oldroyd_b.hpp"
#include "engine/io/binary_stream.hpp"

namespace vesph {
namespace {
constexpr double kFarFromWall = 6.0;  // spins are averaged over spheres ≥ 6a from the walls (§3.6)
}

Microstructure::Microstructure(const System& s) {
  const SceneSpec& spec = s.spec;
  const bool sheared = spec.shear_rate > 0.0;
  if (sheared) columns_.push_back("dissipation_relative_viscosity");
  if (sheared && s.polymer) columns_.push_back("elastic_relative_viscosity");
  if (s.polymer) trace_c_pdf_ = Histogram(-1.0, 4.0, 250);
  std::vector<std::string> map_fields = {"flow_type", "viscous_dissipation", "extension_rate_squared"};
  if (s.polymer) map_fields.insert(map_fields.end(), {"trace_c", "elastic_dissipation"});
  maps_ = PlaneMap(spec.box, spec.dx, map_fields);
  if (s.spheres) {
    if (sheared) columns_.push_back("mean_spin_over_shear_rate");
    if (s.spheres->count() > 1) columns_.push_back("sample_min_gap");
    SphereRecord r;
    r.count = s.spheres->count();
    const double a = s.spheres->radius;
    far_spheres_exist_ = spec.boundaries == Boundaries::periodic || spec.box.length.z() > 2.0 * kFarFromWall * a;
    r.spin_average_over = far_spheres_exist_ ? "spheres at least 6a from the walls"
                                             : "all spheres (the walls are less than 12a apart)";
    r.spin_pdf = Histogram(-1.0, 2.0, 120);
    r.height_pdf = Histogram(0.0, spec.box.length.z(), 48);
    spheres_ = std::move(r);
  }
  budget_columns_ = energy_budget_columns(s);
  for (const auto& column : budget_columns_) columns_.push_back(column.first);
}

std::vector<double> Microstructure::sample(const System& s, bool in_window) {
  std::vector<double> row;
  const SceneSpec& spec = s.spec;
  const double gamma = spec.shear_rate;
  const double eta_t = spec.fluid.total_viscosity();
  fields_ = compute_flow_fields(s);
  budget_ = compute_energy_budget(s, fields_);
  if (gamma > 0.0) {
    const double scale = eta_t * gamma * gamma;
    row.push_back(budget_.total_dissipation() / scale);                    // (3.3), with lubrication's share
    if (s.polymer) row.push_back(budget_.elastic_dissipation / scale);     // (3.4)
  }
  if (in_window) {
    const Particles& p = s.particles;
    std::vector<double> extension2(p.fluid_count);
    for (std::size_t i = 0; i < p.fluid_count; ++i) extension2[i] = fields_.extension_rate[i] * fields_.extension_rate[i];
    std::vector<const std::vector<double>*> values = {&fields_.flow_type, &fields_.viscous_dissipation, &extension2};
    std::vector<double> trace;
    if (s.polymer) {
      trace.resize(p.fluid_count);
      for (std::size_t i = 0; i < p.fluid_count; ++i) {
        trace[i] = p.conformation[i].trace();
        trace_c_pdf_.add(std::log10(trace[i]));
      }
      values.push_back(&trace);
      values.push_back(&fields_.elastic_dissipation);
    }
    maps_.add(p.position, values);
  }
  if (spheres_) {
    const RigidSpheres& sp = *s.spheres;
    SphereRecord& r = *spheres_;
    r.time.push_back(s.time);
    double spin_far = 0.0, spin_all = 0.0;
    std::size_t far = 0;
    for (std::size_t k = 0; k < sp.count(); ++k) {
      const Vec3 x = s.box().wrap(sp.centre[k]);
      for (int d = 0; d < 3; ++d) {
        r.position.push_back(x[d]);
        r.velocity.push_back(sp.velocity[k][d]);
        r.spin.push_back(sp.spin[k][d]);
        r.hydrodynamic_force.push_back(sp.force[k][d]);
        r.hydrodynamic_torque.push_back(sp.torque[k][d]);
      }
      spin_all += sp.spin[k].y();
      const bool is_far = spec.boundaries == Boundaries::periodic ||
                          std::min(x.z(), spec.box.length.z() - x.z()) >= kFarFromWall * sp.radius;
      if (is_far) { spin_far += sp.spin[k].y(); ++far; }
    }
    if (gamma > 0.0) {
      double mean_spin = spin_all / sp.count();
      if (far_spheres_exist_) {
        if (far > 0) mean_spin = spin_far / far;
        else ++r.samples_without_far;
      }
      row.push_back(mean_spin / gamma);
    }
    if (sp.count() > 1) row.push_back(sp.smallest_gap);
    r.smallest_gap_seen = sp.smallest_gap_seen;
    r.smallest_wall_gap_seen = sp.smallest_wall_gap_seen;
  }
  for (const auto& [name, member] : budget_columns_) row.push_back(budget_.*member);
  return row;
}

namespace {
void save_histogram(BinaryWriter& out, const Histogram& h) {
  out.vector(h.counts());
  out.value(h.below());
  out.value(h.above());
}
void load_histogram(BinaryReader& in, Histogram& h) {
  auto counts = in.vector<std::uint64_t>();
  const auto below = in.value<std::uint64_t>(), above = in.value<std::uint64_t>();
  h.restore(std::move(counts), below, above);
}
}  // namespace

void Microstructure::save(BinaryWriter& out) const {
  save_histogram(out, trace_c_pdf_);
  maps_.save(out);
  out.value<std::uint8_t>(spheres_ ? 1 : 0);
  if (spheres_) {
    out.vector(spheres_->position);
    out.vector(spheres_->velocity);
    out.vector(spheres_->spin);
    out.vector(spheres_->hydrodynamic_force);
    out.vector(spheres_->hydrodynamic_torque);
    out.vector(spheres_->time);
    out.value<std::uint64_t>(spheres_->samples_without_far);
  }
}

void Microstructure::load(BinaryReader& in) {
  load_histogram(in, trace_c_pdf_);
  maps_.load(in);
  const bool has = in.value<std::uint8_t>() != 0;
  if (has != spheres_.has_value()) throw std::runtime_error("checkpoint does not match the scene's spheres");
  if (spheres_) {
    spheres_->position = in.vector<double>();
    spheres_->velocity = in.vector<double>();
    spheres_->spin = in.vector<double>();
    spheres_->hydrodynamic_force = in.vector<double>();
    spheres_->hydrodynamic_torque = in.vector<double>();
    spheres_->time = in.vector<double>();
    spheres_->samples_without_far = in.value<std::uint64_t>();
  }
}

void Microstructure::finish(const System& s, double window_begin) {
  if (!spheres_) return;
  SphereRecord& r = *spheres_;
  const double gamma = s.spec.shear_rate;
  // Window means per sphere and component of a [sample][sphere][3] record.
  auto window_means = [&](const std::vector<double>& record) {
    std::vector<MeanError> means;
    for (std::size_t k = 0; k < r.count; ++k)
      for (std::size_t d = 0; d < 3; ++d) {
        std::vector<double> series;
        for (std::size_t t = 0; t < r.time.size(); ++t)
          if (r.time[t] >= window_begin) series.push_back(record[3 * (t * r.count + k) + d]);
        means.push_back(block_average(series));
      }
    return means;
  };
  r.mean_hydrodynamic_force = window_means(r.hydrodynamic_force);
  r.mean_hydrodynamic_torque = window_means(r.hydrodynamic_torque);
  for (std::size_t t = 0; t < r.time.size(); ++t) {
    if (r.time[t] < window_begin) continue;
    for (std::size_t k = 0; k < r.count; ++k) {
      const std::size_t at = 3 * (t * r.count + k);
      const double z = r.position[at + 2];
      r.height_pdf.add(z);
      const bool is_far = s.spec.boundaries == Boundaries::periodic ||
                          std::min(z, s.spec.box.length.z() - z) >= kFarFromWall * s.spheres->radius;
      if (gamma > 0.0 && (is_far || !far_spheres_exist_)) r.spin_pdf.add(r.spin[at + 1] / gamma);
    }
  }
}

}  // namespace vesph
