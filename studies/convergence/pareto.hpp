#pragma once
// Cost–accuracy trade-off of a set of runs.
#include <optional>
#include <vector>

namespace vesph::studies {

struct CostError {
  double cost = 0.0;   // wall seconds (or particle-steps)
  double error = 0.0;  // relative error
};

// Indices of the runs no other run beats on both: none cheaper-or-equal and
// more-accurate-or-equal with one of them strict. NaN errors are never on it.
std::vector<std::size_t> pareto_front(const std::vector<CostError>& runs);

// The cheapest run whose error is at most `tolerance`, if any.
std::optional<std::size_t> cheapest_within(const std::vector<CostError>& runs, double tolerance);

}  // namespace vesph::studies
