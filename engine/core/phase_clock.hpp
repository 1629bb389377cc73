#pragma once
// Where a run's wall time goes: each phase of the step, its checks, the samples and the output, summed
// over the run (this invocation; a resumed run counts from its resume). A whole run costs more
// than its steps by the sampling passes, the list rebuilds under shear and the output; the
// clock says how much, per run, in summary.json "phase_seconds".
#include <array>
#include <chrono>
#include <cstddef>
#include <utility>

namespace vesph {

enum class Phase : std::size_t {
  neighbours,   // the rebuild test, wrapping, spatial reorder, migration and ghosts, the list build, halo moves
  density,      // the number-density pass and its halo exchange
  forces,       // the force pass (pressure, viscous, polymer stress, boundary pairs) and its reactions
  body_pairs,   // boundary particles of different bodies
  spheres,      // sphere contacts, lubrication and the spheres' drift
  integration,  // the half kicks (with the conformation update), the drift, particle shifting
  checks,       // the stability and force-limit checks after each step (over ranks: with the wait to agree)
  sampling,     // the observers' passes at each sample
  output,       // checkpoints and snapshots
};
inline constexpr std::size_t kPhaseCount = 9;

// The table of names summary.json writes, by phase.
inline constexpr std::array<std::pair<Phase, const char*>, kPhaseCount> kPhaseNames{{
    {Phase::neighbours, "neighbours"},
    {Phase::density, "density"},
    {Phase::forces, "forces"},
    {Phase::body_pairs, "body_pairs"},
    {Phase::spheres, "spheres"},
    {Phase::integration, "integration"},
    {Phase::checks, "checks"},
    {Phase::sampling, "sampling"},
    {Phase::output, "output"},
}};

class PhaseClock {
 public:
  // Adds the wall time from its construction to its destruction to one phase.
  class Scope {
   public:
    Scope(PhaseClock& clock, Phase phase) : clock_(clock), phase_(phase), start_(std::chrono::steady_clock::now()) {}
    ~Scope() {
      clock_.seconds_[static_cast<std::size_t>(phase_)] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseClock& clock_;
    Phase phase_;
    std::chrono::steady_clock::time_point start_;
  };

  [[nodiscard]] Scope time(Phase phase) { return Scope(*this, phase); }
  [[nodiscard]] double seconds(Phase phase) const { return seconds_[static_cast<std::size_t>(phase)]; }
  void reset() { seconds_.fill(0.0); }

 private:
  std::array<double, kPhaseCount> seconds_{};
};

}  // namespace vesph
