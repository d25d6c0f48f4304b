#pragma once
// Mean and standard error of a correlated time series by block averaging (Flyvbjerg & Petersen,
// J. Chem. Phys. 91, 461 (1989)): the series is cut into B equal blocks; if blocks are longer than the
// correlation time their means are independent and SE = std(block means) / sqrt(B). Samples left over at the
// end (fewer than B) are dropped.
#include <cmath>
#include <cstddef>
#include <vector>

namespace wallforce {

struct MeanWithError {
  double mean = 0.0;
  double standard_error = 0.0;
  bool operator==(const MeanWithError&) const = default;
};

inline MeanWithError block_average(const std::vector<double>& series, std::size_t blocks) {
  MeanWithError out;
  const std::size_t per_block = blocks > 0 ? series.size() / blocks : 0;
  if (per_block == 0) return out;
  std::vector<double> means(blocks, 0.0);
  for (std::size_t b = 0; b < blocks; ++b) {
    for (std::size_t k = 0; k < per_block; ++k) means[b] += series[b * per_block + k];
    means[b] /= static_cast<double>(per_block);
    out.mean += means[b];
  }
  out.mean /= static_cast<double>(blocks);
  if (blocks < 2) return out;
  double var = 0.0;
  for (double m : means) var += (m - out.mean) * (m - out.mean);
  var /= static_cast<double>(blocks - 1);
  out.standard_error = std::sqrt(var / static_cast<double>(blocks));
  return out;
}

}  // namespace wallforce
