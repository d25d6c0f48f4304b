#pragma once
// Depth-averaged inertial number of a flow of depth h and mean velocity u on a slope theta.
//
// Bagnold solution of the mu(I) rheology (docs/inertial_number.md): with constant I through the depth
// and lithostatic pressure P(z) = phi rho_p g cos(theta) (h - z), the shear rate is
// I sqrt(phi g cos(theta) (h - z)) / d, whose depth average gives
//     I = 5 u d / (2 h^{3/2} sqrt(phi g cos(theta)))                        (general form)
// The paper's Eq. (1), I = 5 u d / (h^{3/2} sqrt(2 g cos(theta))), is this form with phi = 1/2.
#include <cmath>

namespace wallforce {

enum class InertialNumberForm { paper_eq1, bagnold_phi };

struct InertialNumberDefinition {
  InertialNumberForm form = InertialNumberForm::paper_eq1;
  double phi = 0.55;  // volume fraction used by the general form only
};

/// Factor c in I = c * u d / h^{3/2} / sqrt(g cos(theta)).
inline double inertial_number_factor(const InertialNumberDefinition& def) {
  if (def.form == InertialNumberForm::paper_eq1) return 5.0 / std::sqrt(2.0);
  return 5.0 / (2.0 * std::sqrt(def.phi));
}

inline double inertial_number(double u, double h, double d, double g_cos_theta,
                              const InertialNumberDefinition& def) {
  return inertial_number_factor(def) * u * d / (h * std::sqrt(h * g_cos_theta));
}

/// Inverse of inertial_number for u.
inline double velocity_from_inertial_number(double I, double h, double d, double g_cos_theta,
                                            const InertialNumberDefinition& def) {
  return I * h * std::sqrt(h * g_cos_theta) / (d * inertial_number_factor(def));
}

}  // namespace wallforce
