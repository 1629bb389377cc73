#pragma once
// Everything a run samples beyond the wall force and the volume averages:
// dissipation viscosities (3.3)–(3.4) and the energy budget they come from, sphere trajectories and spins, gap
// statistics, p.d.f.s of Tr c, ω_y/γ̇ and sphere heights, and x–z maps of Tr c,
// θ^elast, Q. Only the parts the scene has are recorded.
#include <optional>
#include <string>
#include <vector>

#include "engine/observe/block_average.hpp"
#include "engine/observe/energy_budget.hpp"
#include "engine/observe/flow_fields.hpp"
#include "engine/observe/histogram.hpp"
#include "engine/observe/plane_map.hpp"
#include "engine/system/system.hpp"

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

class Microstructure {
 public:
  explicit Microstructure(const System& system);

  // Time-series columns this recorder appends (after the engine's own).
  [[nodiscard]] const std::vector<std::string>& columns() const { return columns_; }
  // Samples the state; in_window: whether the sample lies in the averaging window.
  std::vector<double> sample(const System& system, bool in_window);
  // Finalises the p.d.f.s of the sphere data over the window [from, to].
  void finish(const System& system, double window_begin);

  [[nodiscard]] const std::optional<SphereRecord>& spheres() const { return spheres_; }
  [[nodiscard]] const Histogram& trace_c_pdf() const { return trace_c_pdf_; }  // of log10 Tr c
  [[nodiscard]] const PlaneMap& maps() const { return maps_; }
  [[nodiscard]] const FlowFields& last_fields() const { return fields_; }
  [[nodiscard]] const EnergyBudget& last_budget() const { return budget_; }

  // Accumulated state for a checkpoint (the layout follows from the scene).
  void save(class BinaryWriter& out) const;
  void load(class BinaryReader& in);

 private:
  std::vector<std::string> columns_;
  std::optional<SphereRecord> spheres_;
  Histogram trace_c_pdf_;
  PlaneMap maps_;
  FlowFields fields_;
  EnergyBudget budget_;
  std::vector<std::pair<std::string, double EnergyBudget::*>> budget_columns_;
  bool far_spheres_exist_ = false;
};

}  // namespace vesph
