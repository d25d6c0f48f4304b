#pragma once
// What the calibration knows about its own rheology's uncertainty: the fitted parameters of the
// friction law (Eq. 2: mu_min, b; Eq. 3: mu_min, mu_max, I0) and of Eq. 6 (phi_max, phi_min) with
// their covariance, block-diagonal because the fits are independent. Covariances are scaled by the
// square of each fit's Birge ratio when its reduced chi^2 exceeds 1 (scatter beyond the block-average
// errors counts as model error; calib/rheology_file.hpp writes the same ratio).
// A perturbed rheology keeps the calibrated table's shape and shifts it by the change of the law:
//   mu_p(I) = mu_table(I) + mu_law_p(I) - mu_law(I), and likewise phi,
// which is exact for tables sampled from the best law (rheology_from_calibration).
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "calib/rheology.hpp"

namespace wallforce::calib {

struct RheologyUncertainty {
  std::vector<std::string> names;  // mu_min, b | mu_min, mu_max, I0; then phi_max, phi_min
  Eigen::VectorXd values;
  Eigen::MatrixXd covariance;
};

/// The law with the named parameters set (mu_min, mu_max as tangents of theta_min, theta_max).
/// std::invalid_argument for an unknown name or a value the law cannot take (mu_max <= mu_min, I0 <= 0).
RheologyLaw law_with_parameters(const RheologyLaw& law, const std::vector<std::string>& names,
                                const Eigen::VectorXd& values);

/// The nominal rheology moved to the perturbed law (see header): a law stays a law, a table is shifted.
Rheology perturbed_rheology(const Rheology& nominal, const RheologyLaw& perturbed);

}  // namespace wallforce::calib
