#include "engine/observe/sphere_observer.hpp"

#include <algorithm>

#include "engine/io/binary_stream.hpp"

namespace vesph {
namespace {
constexpr double kFarFromWall = 6.0;  // spins are averaged over spheres ≥ 6a from the walls (§3.6)
}

SphereObserver::SphereObserver(const System& s)
    : sheared_(s.shear_rate > 0.0),
      walls_(s.walls.present),
      box_height_(s.box().length.z()),
      bulk_distance_(kFarFromWall * s.spheres->radius),
      bulk_exists_(!walls_ || box_height_ > 2.0 * bulk_distance_) {
  record_.count = s.spheres->count();
  record_.spin_average_over =
      bulk_exists_ ? "spheres at least 6a from the walls" : "all spheres (the walls are less than 12a apart)";
  record_.spin_pdf = Histogram(-1.0, 2.0, 120);
  record_.height_pdf = Histogram(0.0, box_height_, 48);
}

bool SphereObserver::in_bulk(double z) const {
  return !walls_ || std::min(z, box_height_ - z) >= bulk_distance_;
}

std::vector<std::string> SphereObserver::columns() const {
  std::vector<std::string> names;
  if (sheared_) names.emplace_back("mean_spin_over_shear_rate");
  if (record_.count > 1) names.emplace_back("sample_min_gap");
  return names;
}

void SphereObserver::sample(const SampleState& state, std::vector<double>& row) {
  const System& s = state.system;
  const RigidSpheres& sp = *s.spheres;
  SphereRecord& r = record_;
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
    if (in_bulk(x.z())) {
      spin_far += sp.spin[k].y();
      ++far;
    }
  }
  if (sheared_) {
    double mean_spin = spin_all / sp.count();
    if (bulk_exists_) {
      if (far > 0) mean_spin = spin_far / far;
      else ++r.samples_without_far;
    }
    row.push_back(mean_spin / s.shear_rate);
  }
  if (sp.count() > 1) row.push_back(sp.smallest_gap);
  r.smallest_gap_seen = sp.smallest_gap_seen;
  r.smallest_wall_gap_seen = sp.smallest_wall_gap_seen;
}

void SphereObserver::finish(const System& s, double window_begin) {
  SphereRecord& r = record_;
  const double gamma = s.shear_rate;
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
      if (sheared_ && (in_bulk(z) || !bulk_exists_)) r.spin_pdf.add(r.spin[at + 1] / gamma);
    }
  }
}

void SphereObserver::save(BinaryWriter& out) const { checkpoint_fields(out, record_); }

void SphereObserver::load(BinaryReader& in) { checkpoint_fields(in, record_); }

}  // namespace vesph
