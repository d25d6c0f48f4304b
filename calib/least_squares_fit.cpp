#include "calib/least_squares_fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/error.hpp"

namespace wallforce::calib {
namespace {

struct Problem {
  const std::function<double(double, const std::vector<double>&)>* model;
  const std::vector<double>* x;
  const std::vector<double>* y;
  std::vector<double> trial;
};

int residuals(const gsl_vector* p, void* data, gsl_vector* f) {
  auto* problem = static_cast<Problem*>(data);
  for (std::size_t k = 0; k < problem->trial.size(); ++k) problem->trial[k] = gsl_vector_get(p, k);
  for (std::size_t i = 0; i < problem->x->size(); ++i) {
    const double r = (*problem->model)((*problem->x)[i], problem->trial) - (*problem->y)[i];
    if (!std::isfinite(r)) return GSL_EDOM;
    gsl_vector_set(f, i, r);
  }
  return GSL_SUCCESS;
}

}  // namespace

double FitResult::standard_error(std::size_t k) const {
  return std::sqrt(covariance[k * parameters.size() + k]);
}

double FitResult::birge_ratio() const {
  if (!errors_given || dof <= 0) return 1.0;
  return std::sqrt(std::max(1.0, chi2 / dof));
}

FitResult fit_least_squares(const std::function<double(double, const std::vector<double>&)>& model,
                            const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& sigma, std::vector<double> start, const std::string& what) {
  const std::size_t n = x.size(), p = start.size();
  if (y.size() != n || sigma.size() != n) throw InputError(what + ": x, y and sigma differ in length");
  if (n <= p)
    throw InputError(what + ": " + std::to_string(n) + " points cannot fit " + std::to_string(p) +
                     " parameters with an error estimate; need at least " + std::to_string(p + 1));
  bool errors_given = true;
  for (double s : sigma) errors_given = errors_given && s > 0.0 && std::isfinite(s);

  gsl_set_error_handler_off();
  Problem problem{&model, &x, &y, start};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residuals;
  fdf.df = nullptr;   // finite differences
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &problem;
  gsl_multifit_nlinear_parameters settings = gsl_multifit_nlinear_default_parameters();
  std::unique_ptr<gsl_multifit_nlinear_workspace, decltype(&gsl_multifit_nlinear_free)> work(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &settings, n, p), &gsl_multifit_nlinear_free);
  std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> x0(gsl_vector_alloc(p), &gsl_vector_free);
  std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> weights(gsl_vector_alloc(n), &gsl_vector_free);
  for (std::size_t k = 0; k < p; ++k) gsl_vector_set(x0.get(), k, start[k]);
  for (std::size_t i = 0; i < n; ++i) gsl_vector_set(weights.get(), i, errors_given ? 1.0 / (sigma[i] * sigma[i]) : 1.0);
  if (gsl_multifit_nlinear_winit(x0.get(), weights.get(), &fdf, work.get()) != GSL_SUCCESS)
    throw InputError(what + ": the model cannot be evaluated at the starting parameters");
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(200, 1e-12, 1e-12, 1e-12, nullptr, nullptr, &info, work.get());
  if (status != GSL_SUCCESS && status != GSL_EMAXITER)
    throw InputError(what + ": the fit did not converge (" + std::string(gsl_strerror(status)) + ")");

  FitResult r;
  r.errors_given = errors_given;
  r.iterations = static_cast<int>(gsl_multifit_nlinear_niter(work.get()));
  const gsl_vector* best = gsl_multifit_nlinear_position(work.get());
  for (std::size_t k = 0; k < p; ++k) r.parameters.push_back(gsl_vector_get(best, k));
  const double chi = gsl_blas_dnrm2(gsl_multifit_nlinear_residual(work.get()));  // weighted residual
  r.chi2 = chi * chi;
  r.dof = static_cast<int>(n - p);
  std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)> covariance(gsl_matrix_alloc(p, p), &gsl_matrix_free);
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(work.get()), 0.0, covariance.get());
  const double scale = errors_given ? 1.0 : r.chi2 / r.dof;
  for (std::size_t a = 0; a < p; ++a)
    for (std::size_t b = 0; b < p; ++b) r.covariance.push_back(scale * gsl_matrix_get(covariance.get(), a, b));
  r.p_value = errors_given ? gsl_cdf_chisq_Q(r.chi2, r.dof) : 1.0;
  for (double v : r.covariance)
    if (!std::isfinite(v)) throw InputError(what + ": the fit's covariance is not finite (parameters not determined by the data)");
  return r;
}

}  // namespace wallforce::calib
