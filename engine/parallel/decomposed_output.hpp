#pragma once
// A run decomposed over ranks as one process would hold it, for the single-process writers
// (run.h5, summary.json, snapshots), which rank 0 then calls: the ranks' fluid in stable-id
// order with every array, the spheres and the time, and the last sample's per-particle
// flow fields in the same order (their means are the ranks' sums already). Collective;
// every rank gets it (an all-gather), at the end of a run and at snapshots only.
#include <functional>

#include "engine/observe/flow_fields.hpp"
#include "engine/run/simulation.hpp"
#include "engine/system/system.hpp"

namespace vesph {

struct WholeState {
  System system;  // no neighbour list, no domain
  FlowFields fields;
};

[[nodiscard]] WholeState gather_whole(const System& system, const FlowFields& fields);

// Calls write(system, result) as one process would: directly when the system is not
// decomposed; else on rank 0 alone with the whole state (the result's microstructure then
// holds the whole fluid's fields). Collective; rank 0's error is thrown on every rank.
void write_whole_run(const System& system, RunResult& result,
                     const std::function<void(const System&, const RunResult&)>& write);
// The same for a snapshot: write(system, fields).
void write_whole_snapshot(const System& system, const FlowFields& fields,
                          const std::function<void(const System&, const FlowFields&)>& write);

}  // namespace vesph
