#include "core/root_bracketed.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <memory>

namespace wallforce {
namespace {
double call_function(double x, void* params) {
  return (*static_cast<const std::function<double(double)>*>(params))(x);
}
}  // namespace

std::optional<RootResult> find_root_bracketed(const std::function<double(double)>& f, double lo, double hi,
                                              double x_tolerance, int max_iterations) {
  const double f_lo = f(lo);
  const double f_hi = f(hi);
  if (!std::isfinite(f_lo) || !std::isfinite(f_hi)) return std::nullopt;
  if (f_lo == 0.0) return RootResult{lo, 0.0, 0};
  if (f_hi == 0.0) return RootResult{hi, 0.0, 0};
  if ((f_lo > 0.0) == (f_hi > 0.0)) return std::nullopt;

  gsl_set_error_handler_off();  // errors come back as status codes, reported by the caller
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  gsl_function function{&call_function, const_cast<std::function<double(double)>*>(&f)};
  if (gsl_root_fsolver_set(solver.get(), &function, lo, hi) != GSL_SUCCESS) return std::nullopt;
  for (int i = 1; i <= max_iterations; ++i) {
    if (gsl_root_fsolver_iterate(solver.get()) != GSL_SUCCESS) return std::nullopt;
    const double a = gsl_root_fsolver_x_lower(solver.get());
    const double b = gsl_root_fsolver_x_upper(solver.get());
    if (gsl_root_test_interval(a, b, x_tolerance, 0.0) == GSL_SUCCESS) {
      const double x = gsl_root_fsolver_root(solver.get());
      return RootResult{x, f(x), i};
    }
  }
  return std::nullopt;
}

}  // namespace wallforce
