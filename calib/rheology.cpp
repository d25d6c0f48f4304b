#include "calib/rheology.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/root_bracketed.hpp"

namespace wallforce::calib {

Rheology Rheology::from_law(const RheologyLaw& law) {
  Rheology r;
  r.law_ = law;
  return r;
}

Rheology Rheology::from_table(const RheologyLaw& law, std::vector<double> I, std::vector<double> mu,
                              std::vector<double> phi) {
  for (std::size_t i = 1; i < mu.size(); ++i)
    if (mu[i] < mu[i - 1]) throw InputError("rheology table: mu*(I) must not decrease with I");
  Rheology r;
  r.law_ = law;
  std::vector<double> I_copy = I;
  r.mu_table_.emplace(std::move(I), std::move(mu), InterpolationKind::steffen_monotone);
  r.phi_table_.emplace(std::move(I_copy), std::move(phi), InterpolationKind::steffen_monotone);
  return r;
}

double Rheology::mu(double I) const { return mu_table_ ? (*mu_table_)(I) : friction_mu(I, law_); }

double Rheology::phi(double I) const { return phi_table_ ? (*phi_table_)(I) : volume_fraction_phi(I, law_); }

bool Rheology::covers(double I) const {
  return !mu_table_ || (I >= mu_table_->x_min() && I <= mu_table_->x_max());
}

std::optional<double> Rheology::uniform_flow_inertial_number(double theta) const {
  if (!mu_table_) return calib::uniform_flow_inertial_number(theta, law_);
  const double target = std::tan(theta);
  const auto root = find_root_bracketed([&](double I) { return mu(I) - target; }, mu_table_->x_min(),
                                        mu_table_->x_max(), 1e-12);
  if (!root) return std::nullopt;
  return root->x;
}

std::string Rheology::describe() const {
  if (mu_table_)
    return fmt::format("table ({} points, I in [{:.4g}, {:.4g}])", mu_table_->x().size(), mu_table_->x_min(),
                       mu_table_->x_max());
  return law_.friction == FrictionLaw::linear_eq2 ? "law Eq. 2 (mu_min + b I)" : "law Eq. 3 (mu_min + dmu/(I0/I + 1))";
}

}  // namespace wallforce::calib
