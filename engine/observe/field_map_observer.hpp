#pragma once
// The fluid's fields over the averaging window: the p.d.f. of log10 Tr c and the x–z maps
// of Q, θ^visc, the squared extension rate and, for Oldroyd-B, Tr c and θ^elast (§3.6).
#include "engine/observe/histogram.hpp"
#include "engine/observe/observer.hpp"
#include "engine/observe/plane_map.hpp"

namespace vesph {

class FieldMapObserver final : public Observer {
 public:
  explicit FieldMapObserver(const System& system);

  void sample(const SampleState& state, std::vector<double>& row) override;
  // A decomposed run: each rank binned its own fluid; the ranks' shares are added here.
  void finish(const System& system, double window_begin) override;
  // Every rank's share added in rank order, the total on every rank (finish; checkpoints).
  void merge_over_ranks(SlabDomain& domain);
  // Back to nothing binned (a rank other than 0 after a checkpoint: rank 0 keeps the total).
  void clear(const System& system) { *this = FieldMapObserver(system); }
  void save(BinaryWriter& out) const override;
  void load(BinaryReader& in) override;

  [[nodiscard]] const Histogram& trace_c_pdf() const { return trace_c_pdf_; }  // of log10 Tr c
  [[nodiscard]] const PlaneMap& maps() const { return maps_; }

 private:
  Histogram trace_c_pdf_;
  PlaneMap maps_;
};

}  // namespace vesph
