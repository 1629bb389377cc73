#pragma once
// Statistics over the members of one sweep point: for every summary quantity the
// mean of the members' time means, the member-to-member standard deviation
// (n − 1), the standard error of the ensemble mean (std/√n; with one member its
// own block-averaging error), and the member values.
#include <map>
#include <string>
#include <vector>

namespace vesph::studies {

struct EnsembleStatistic {
  double mean = 0.0, std = 0.0, stderr_ = 0.0;
  std::size_t n = 0;
  std::vector<double> members;
};

// member_means[m], member_errors[m]: one quantity's time mean and its error in member m.
EnsembleStatistic ensemble_statistic(const std::vector<double>& member_means, const std::vector<double>& member_errors);

}  // namespace vesph::studies
