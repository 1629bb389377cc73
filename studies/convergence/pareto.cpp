#include "studies/convergence/pareto.hpp"

#include <cmath>

namespace vesph::studies {

std::vector<std::size_t> pareto_front(const std::vector<CostError>& runs) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (std::isnan(runs[i].error)) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < runs.size() && !dominated; ++j) {
      if (j == i || std::isnan(runs[j].error)) continue;
      dominated = runs[j].cost <= runs[i].cost && runs[j].error <= runs[i].error &&
                  (runs[j].cost < runs[i].cost || runs[j].error < runs[i].error);
    }
    if (!dominated) front.push_back(i);
  }
  return front;
}

std::optional<std::size_t> cheapest_within(const std::vector<CostError>& runs, double tolerance) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (runs[i].error <= tolerance && (!best || runs[i].cost < runs[*best].cost)) best = i;
  return best;
}

}  // namespace vesph::studies
