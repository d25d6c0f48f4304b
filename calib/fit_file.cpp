#include "calib/fit_file.hpp"

namespace wallforce::calib {

void write_fit_group(Hdf5Writer& file, const std::string& group, const FitResult& fit, const std::string& parameters,
                     const std::string& unit) {
  const std::size_t p = fit.parameters.size();
  file.write_dataset(group + "/parameters", fit.parameters, unit, parameters);
  file.write_matrix(group + "/covariance", p, p, fit.covariance, unit.empty() ? "1" : "(" + unit + ")^2",
                    "parameter covariance");
  std::vector<double> se, scaled;
  for (std::size_t k = 0; k < p; ++k) {
    se.push_back(fit.standard_error(k));
    scaled.push_back(fit.standard_error_scaled(k));
  }
  file.write_dataset(group + "/standard_error", se, unit, "square roots of the covariance diagonal");
  file.write_dataset(group + "/standard_error_scaled", scaled, unit, "standard_error times the Birge ratio (if > 1)");
  file.set_attribute(group, "birge_ratio", fit.birge_ratio());
  file.set_attribute(group, "chi2", fit.chi2);
  file.set_attribute(group, "dof", static_cast<long long>(fit.dof));
  file.set_attribute(group, "reduced_chi2", fit.chi2 / fit.dof);
  file.set_attribute(group, "p_value", fit.p_value);
  file.set_attribute(group, "errors_given", static_cast<long long>(fit.errors_given));
}

}  // namespace wallforce::calib
