#pragma once
// One small interface for what a run samples: each observer names the time-series
// columns it appends, takes what it needs from every sample, finalises its statistics
// over the averaging window, and carries what it has accumulated through a checkpoint.
// The run evaluates what several observers read (volume averages, flow fields, the
// energy budget) once per sample and hands it to all of them in a SampleState.
#include <functional>
#include <string>
#include <vector>

#include "engine/observe/energy_budget.hpp"
#include "engine/observe/flow_fields.hpp"
#include "engine/observe/state_averages.hpp"
#include "engine/solids/wall_forces.hpp"
#include "engine/system/system.hpp"

namespace vesph {

class BinaryWriter;
class BinaryReader;

struct SampleState {
  const System& system;
  const WallForces& mean_wall_forces;  // over the sample's steps
  const StateAverages& averages;
  const FlowFields& fields;
  const EnergyBudget& budget;
  bool in_window;  // the sample lies in the averaging window
};

class Observer {
 public:
  virtual ~Observer() = default;
  // The columns this observer appends to every time-series row, in order.
  [[nodiscard]] virtual std::vector<std::string> columns() const { return {}; }
  // Appends exactly columns().size() values to row.
  virtual void sample(const SampleState& state, std::vector<double>& row) = 0;
  // The averaging window starts at window_begin (time); called once, after the last sample.
  virtual void finish(const System& system, double window_begin) {
    (void)system;
    (void)window_begin;
  }
  // What sample() accumulated, for a checkpoint: load reads exactly what save wrote.
  virtual void save(BinaryWriter& out) const { (void)out; }
  virtual void load(BinaryReader& in) { (void)in; }
};

// A time-series column: its name and its value at a sample.
struct Column {
  std::string name;
  std::function<double(const SampleState&)> value;
};

// Columns that are functions of the sample alone, as a table chosen from the scene: a new
// observable of that kind is one entry.
class ColumnObserver final : public Observer {
 public:
  explicit ColumnObserver(std::vector<Column> table) : table_(std::move(table)) {}
  [[nodiscard]] std::vector<std::string> columns() const override {
    std::vector<std::string> names;
    for (const Column& c : table_) names.push_back(c.name);
    return names;
  }
  void sample(const SampleState& state, std::vector<double>& row) override {
    for (const Column& c : table_) row.push_back(c.value(state));
  }

 private:
  std::vector<Column> table_;
};

}  // namespace vesph
