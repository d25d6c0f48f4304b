#pragma once
// Automatic detection of a steady state from a monitored scalar (the chute uses the kinetic energy per
// flowing grain). The run is cut into windows of fixed duration with means W_1..W_k. At the end of window k
// (k >= 6) the last six windows are split into halves A = W_{k-5..k-3} and B = W_{k-2..k}; the flow is
// steady when the halves differ by no more than the larger of a relative tolerance and twice their
// statistical error:
//     |mean B - mean A| <= max(tol mean B, 2 sqrt(var A / 3 + var B / 3)),
// i.e. no drift is detectable above the window-to-window noise (which, in small systems, exceeds any useful
// fixed tolerance). A layer whose W_k falls below `arrest_level` has stopped (h_stop) and counts as steady.
#include <cmath>
#include <cstddef>
#include <vector>

namespace wallforce {

enum class SteadyVerdict { not_yet, steady, arrested };

inline SteadyVerdict steady_verdict(const std::vector<double>& window_means, double tolerance,
                                    double arrest_level) {
  const std::size_t k = window_means.size();
  if (k >= 1 && window_means[k - 1] < arrest_level) return SteadyVerdict::arrested;
  if (k < 6) return SteadyVerdict::not_yet;
  auto mean_var = [&](std::size_t from, double& mean, double& var) {
    mean = (window_means[from] + window_means[from + 1] + window_means[from + 2]) / 3.0;
    var = 0.0;
    for (std::size_t i = from; i < from + 3; ++i) var += (window_means[i] - mean) * (window_means[i] - mean);
    var /= 2.0;
  };
  double mean_a, var_a, mean_b, var_b;
  mean_var(k - 6, mean_a, var_a);
  mean_var(k - 3, mean_b, var_b);
  const double allowed = std::max(tolerance * mean_b, 2.0 * std::sqrt(var_a / 3.0 + var_b / 3.0));
  return std::abs(mean_b - mean_a) <= allowed ? SteadyVerdict::steady : SteadyVerdict::not_yet;
}

}  // namespace wallforce
