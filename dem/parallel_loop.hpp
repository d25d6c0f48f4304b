#pragma once
// Index loops that run under OpenMP only when more than one thread is asked for: entering a parallel region
// costs a futex round trip even with if(false), which dominates small systems. Static scheduling and
// per-index outputs keep results independent of the thread count.
#include <algorithm>
#include <cstddef>

namespace wallforce::dem {

template <class Body>
void for_each_index(std::size_t n, int threads, Body&& body) {
  if (threads > 1) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) body(i);
  } else {
    for (std::size_t i = 0; i < n; ++i) body(i);
  }
}

/// max over i of body(i) (and 0); max is exact, so the result does not depend on the thread count.
template <class Body>
double max_over_indices(std::size_t n, int threads, Body&& body) {
  double worst = 0.0;
  if (threads > 1) {
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : worst)
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, body(i));
  } else {
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, body(i));
  }
  return worst;
}

}  // namespace wallforce::dem
