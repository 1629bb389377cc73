#pragma once
#include <cstddef>
#include <vector>

namespace vesph {

struct MeanError {
  double mean = 0.0;
  double stderr_ = 0.0;  // standard error of the mean, correlations accounted for
  std::size_t samples = 0;
};

// Mean of a correlated series with its standard error by block averaging
// (Flyvbjerg & Petersen 1989): the samples are paired repeatedly and the error
// of the block means is taken at the level where it is largest among levels
// that still have at least `min_blocks` blocks (the plateau, conservatively).
inline constexpr std::size_t kMinErrorBlocks = 8;  // fewer samples than this: no error estimate (stderr 0)
MeanError block_average(const std::vector<double>& samples, std::size_t min_blocks = kMinErrorBlocks);

}  // namespace vesph
