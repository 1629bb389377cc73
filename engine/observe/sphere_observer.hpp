#pragma once
// The spheres of a run: trajectories, spins and the fluid's force and torque on each at
// every sample; ⟨ω_y⟩/γ̇ over the bulk spheres and the smallest gap as columns; over the
// averaging window the p.d.f.s of sphere height and of ω_y/γ̇ and each sphere's mean force
// and torque (§3.6).
#include <concepts>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/observe/block_average.hpp"
#include "engine/observe/histogram.hpp"
#include "engine/observe/observer.hpp"

namespace vesph {

struct SphereRecord {
  std::size_t count = 0;
  std::vector<double> position, velocity, spin;  // [sample][sphere][3]
  // The fluid's (SPH) force and torque on each sphere, without lubrication or repulsion:
  // for a held sphere, what holds it. [sample][sphere][3]
  std::vector<double> hydrodynamic_force, hydrodynamic_torque;
  std::vector<double> time;
  std::string spin_average_over;       // which spheres ⟨ω_y⟩/γ̇ averages
  std::size_t samples_without_far = 0;  // samples where no sphere was ≥ 6a from the walls
  double smallest_gap_seen = 0.0, smallest_wall_gap_seen = 0.0;
  Histogram spin_pdf, height_pdf;      // over the averaging window
  // Per sphere and component, over the averaging window: [sphere][3]
  std::vector<MeanError> mean_hydrodynamic_force, mean_hydrodynamic_torque;
};

// What a checkpoint carries of the record: the per-sample series (the window statistics
// are made from them at the end).
template <class Archive, class Self>
  requires std::same_as<std::remove_const_t<Self>, SphereRecord>
void checkpoint_fields(Archive& a, Self& r) {
  a(r.position)(r.velocity)(r.spin)(r.hydrodynamic_force)(r.hydrodynamic_torque)(r.time)(r.samples_without_far);
}

class SphereObserver final : public Observer {
 public:
  explicit SphereObserver(const System& system);

  [[nodiscard]] std::vector<std::string> columns() const override;
  void sample(const SampleState& state, std::vector<double>& row) override;
  void finish(const System& system, double window_begin) override;
  void save(BinaryWriter& out) const override;
  void load(BinaryReader& in) override;

  [[nodiscard]] const SphereRecord& record() const { return record_; }

 private:
  // In the bulk, whose spins the paper averages: at least 6a from both walls (any height
  // in a box periodic in z).
  [[nodiscard]] bool in_bulk(double z) const;

  SphereRecord record_;
  bool sheared_ = false, walls_ = false;
  double box_height_ = 0.0, bulk_distance_ = 0.0;  // L_z, 6a
  bool bulk_exists_ = false;  // the walls are more than 12a apart (or absent)
};

}  // namespace vesph
