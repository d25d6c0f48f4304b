#include "src/compare/prediction_band.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace wallforce {

PredictionBand prediction_band(const calib::RheologyUncertainty& u, const calib::Rheology& nominal,
                               const std::function<double(const calib::Rheology&)>& fn) {
  PredictionBand band;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(u.covariance);
  double variance = 0.0;
  for (Eigen::Index k = 0; k < eigen.eigenvalues().size(); ++k) {
    const double lambda = eigen.eigenvalues()[k];
    if (!(lambda > 0.0)) continue;  // a direction the fits fix exactly
    const Eigen::VectorXd step = std::sqrt(lambda) * eigen.eigenvectors().col(k);
    double f[2];
    for (int side = 0; side < 2; ++side) {
      const Eigen::VectorXd x = side == 0 ? Eigen::VectorXd(u.values + step) : Eigen::VectorXd(u.values - step);
      try {
        f[side] = fn(calib::perturbed_rheology(nominal, calib::law_with_parameters(nominal.law(), u.names, x)));
      } catch (const std::invalid_argument& e) {
        band.note = fmt::format("no band: a one-sigma rheology leaves the law's domain ({})", e.what());
        return band;
      } catch (const ModelDomainError& e) {
        band.note = fmt::format("no band: for a one-sigma rheology the model has no answer ({})", e.what());
        return band;
      }
      ++band.evaluations;
    }
    variance += 0.25 * (f[0] - f[1]) * (f[0] - f[1]);
  }
  band.half_width = 1.96 * std::sqrt(variance);
  band.note = fmt::format("95 % band from the rheology fit covariance ({} runs on its principal axes)", band.evaluations);
  return band;
}

}  // namespace wallforce
