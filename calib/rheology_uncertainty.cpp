#include "calib/rheology_uncertainty.hpp"

#include <cmath>
#include <stdexcept>

namespace wallforce::calib {

RheologyLaw law_with_parameters(const RheologyLaw& law, const std::vector<std::string>& names,
                                const Eigen::VectorXd& values) {
  RheologyLaw out = law;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double v = values[static_cast<Eigen::Index>(k)];
    if (names[k] == "mu_min")
      out.theta_min = std::atan(v);
    else if (names[k] == "mu_max")
      out.theta_max = std::atan(v);
    else if (names[k] == "I0")
      out.I0 = v;
    else if (names[k] == "b")
      out.b = v;
    else if (names[k] == "phi_max")
      out.phi_max = v;
    else if (names[k] == "phi_min")
      out.phi_min = v;
    else
      throw std::invalid_argument("unknown rheology parameter '" + names[k] + "'");
  }
  if (!(out.theta_min > 0.0)) throw std::invalid_argument("perturbed mu_min is not positive");
  if (!(out.theta_max > out.theta_min)) throw std::invalid_argument("perturbed mu_max does not exceed mu_min");
  if (!(out.I0 > 0.0) || !(out.b > 0.0)) throw std::invalid_argument("perturbed I0 or b is not positive");
  if (!(out.phi_max > 0.0 && out.phi_max < 1.0 && out.phi_min > 0.0 && out.phi_min < 1.0))
    throw std::invalid_argument("perturbed phi_max or phi_min leaves (0, 1)");
  return out;
}

Rheology perturbed_rheology(const Rheology& nominal, const RheologyLaw& perturbed) {
  const Interpolation1D* mu = nominal.mu_table();
  if (!mu) return Rheology::from_law(perturbed);
  const Interpolation1D* phi = nominal.phi_table();
  std::vector<double> I = mu->x(), mu_p = mu->y(), phi_p = phi->y();
  for (std::size_t i = 0; i < I.size(); ++i) {
    mu_p[i] += friction_mu(I[i], perturbed) - friction_mu(I[i], nominal.law());
    phi_p[i] += volume_fraction_phi(I[i], perturbed) - volume_fraction_phi(I[i], nominal.law());
  }
  return Rheology::from_table(perturbed, std::move(I), std::move(mu_p), std::move(phi_p));
}

}  // namespace wallforce::calib
