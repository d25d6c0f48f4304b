#pragma once
// Bracketed scalar root finding (GSL's Brent solver): the only place GSL root finding is called.
#include <functional>
#include <optional>

namespace wallforce {

struct RootResult {
  double x;         // the root
  double residual;  // f(x)
  int iterations;
};

/// Root of f in [lo, hi] to absolute tolerance `x_tolerance`; empty when f(lo) and f(hi) have the
/// same sign (no bracket) or the solver does not converge in `max_iterations`.
std::optional<RootResult> find_root_bracketed(const std::function<double(double)>& f, double lo, double hi,
                                              double x_tolerance = 1e-12, int max_iterations = 200);

}  // namespace wallforce
