#include "src/compare/prediction_band.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace wallforce {
namespace {

// sum_k ((f(x0 + s_k) - f(x0 - s_k)) / 2)^2 over the principal axes s_k = sqrt(lambda_k) v_k of C; f throws
// where it has no answer.
double principal_axis_variance(const Eigen::VectorXd& x0, const Eigen::MatrixXd& C,
                               const std::function<double(const Eigen::VectorXd&)>& f, int& evaluations) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(C);
  double variance = 0.0;
  for (Eigen::Index k = 0; k < eigen.eigenvalues().size(); ++k) {
    const double lambda = eigen.eigenvalues()[k];
    if (!(lambda > 0.0)) continue;  // a direction the fits fix exactly
    const Eigen::VectorXd step = std::sqrt(lambda) * eigen.eigenvectors().col(k);
    const double plus = f(x0 + step), minus = f(x0 - step);
    evaluations += 2;
    variance += 0.25 * (plus - minus) * (plus - minus);
  }
  return variance;
}

Eigen::MatrixXd symmetric_2x2(double c00, double c01, double c11) {
  Eigen::MatrixXd C(2, 2);
  C << c00, c01, c01, c11;
  return C;
}

}  // namespace

PredictionBand prediction_band(const calib::RheologyUncertainty& u, const calib::Rheology& nominal,
                               const std::function<double(const calib::Rheology&)>& fn) {
  PredictionBand band;
  try {
    const double variance = principal_axis_variance(u.values, u.covariance, [&](const Eigen::VectorXd& x) {
      return fn(calib::perturbed_rheology(nominal, calib::law_with_parameters(nominal.law(), u.names, x)));
    }, band.evaluations);
    band.half_width = 1.96 * std::sqrt(variance);
  } catch (const std::invalid_argument& e) {
    band.note = fmt::format("no band: a one-sigma rheology leaves the law's domain ({})", e.what());
    return band;
  } catch (const ModelDomainError& e) {
    band.note = fmt::format("no band: for a one-sigma rheology the model has no answer ({})", e.what());
    return band;
  }
  band.note = fmt::format("95 % band from the rheology fit covariance ({} runs on its principal axes)", band.evaluations);
  return band;
}

PredictionBand influence_zone_law_band(const calib::DeadZoneClosure& file, const ClosureParameters& nominal,
                                       const std::function<double(const ClosureParameters&)>& fn) {
  PredictionBand band;
  try {
    Eigen::VectorXd pi(2), beta(2);
    pi << nominal.influence_factor, nominal.influence_factor_dilute;
    beta << nominal.beta_law_0, nominal.beta_law_I;
    double variance = principal_axis_variance(
        pi, symmetric_2x2(file.influence_cov_00, file.influence_cov_01, file.influence_cov_11),
        [&](const Eigen::VectorXd& x) {
          ClosureParameters p = nominal;
          p.influence_factor = x[0], p.influence_factor_dilute = x[1];
          return fn(p);
        }, band.evaluations);
    if (nominal.beta_law_I > 0.0)
      variance += principal_axis_variance(beta, symmetric_2x2(file.beta_cov_00, file.beta_cov_01, file.beta_cov_11),
                                          [&](const Eigen::VectorXd& x) {
                                            ClosureParameters p = nominal;
                                            p.beta_law_0 = x[0], p.beta_law_I = x[1];
                                            return fn(p);
                                          }, band.evaluations);
    if (nominal.influence_length_factor > 0.0) {
      Eigen::VectorXd length(1);
      length << nominal.influence_length_factor;
      Eigen::MatrixXd C(1, 1);
      C << file.influence_length_factor_se * file.influence_length_factor_se;
      variance += principal_axis_variance(length, C, [&](const Eigen::VectorXd& x) {
        ClosureParameters p = nominal;
        p.influence_length_factor = x[0];
        return fn(p);
      }, band.evaluations);
    }
    band.half_width = 1.96 * std::sqrt(variance);
  } catch (const ModelDomainError& e) {
    band.note = fmt::format("no band: for one-sigma influence-zone laws the model has no answer ({})", e.what());
    return band;
  }
  band.note = fmt::format("influence-zone laws' fit covariance ({} runs)", band.evaluations);
  return band;
}

}  // namespace wallforce
