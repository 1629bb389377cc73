#include "studies/study/ensemble_statistics.hpp"

#include <cmath>
#include <numeric>

namespace vesph::studies {

EnsembleStatistic ensemble_statistic(const std::vector<double>& means, const std::vector<double>& errors) {
  EnsembleStatistic s;
  s.n = means.size();
  s.members = means;
  if (s.n == 0) return s;
  s.mean = std::accumulate(means.begin(), means.end(), 0.0) / s.n;
  if (s.n == 1) {
    s.stderr_ = errors.empty() ? 0.0 : errors[0];
    return s;
  }
  double ss = 0.0;
  for (double x : means) ss += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(ss / (s.n - 1));
  s.stderr_ = s.std / std::sqrt(static_cast<double>(s.n));
  return s;
}

}  // namespace vesph::studies
