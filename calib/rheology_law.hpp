#pragma once
// Fitted rheology laws of dense granular flows on rough inclines (Faug, Beguin & Chanut,
// Phys. Rev. E 80, 021305 (2009), Sec. II B 1):
//   Eq. (2)  mu*(I) = mu_min + b I                                  (linear, plane shear)
//   Eq. (3)  mu*(I) = mu_min + (mu_max - mu_min) / (I0 / I + 1)      (saturating, inclined planes)
//   Eq. (6)  phi(I) = phi_max + (phi_min - phi_max) I                (3D-equivalent volume fraction)
//   h_stop(theta) / d = B (theta_max - theta) / (theta - theta_min)   (Fig. 1a)
// with mu_min = tan(theta_min), mu_max = tan(theta_max). Angles are radians here.
// Steady uniform flow balances mu*(I) = tan(theta); the inverses below give the I of that balance.
#include <cmath>
#include <optional>

namespace wallforce::calib {

enum class FrictionLaw { linear_eq2, saturating_eq3 };

struct RheologyLaw {
  double theta_min = 14.0 * M_PI / 180.0;  // rad, tan(theta_min) = mu_min
  double theta_max = 24.0 * M_PI / 180.0;  // rad, tan(theta_max) = mu_max (Eq. 3)
  double b = 0.5;                          // slope of Eq. 2
  double I0 = 0.3;                         // Eq. 3
  double phi_max = 0.55;                   // Eq. 6, 3D-equivalent
  double phi_min = 0.40;                   // Eq. 6, 3D-equivalent
  double B = 2.3;                          // h_stop law
  FrictionLaw friction = FrictionLaw::saturating_eq3;
};

/// Effective friction mu*(I) of the chosen law; I >= 0.
inline double friction_mu(double I, const RheologyLaw& law) {
  const double mu_min = std::tan(law.theta_min);
  if (law.friction == FrictionLaw::linear_eq2) return mu_min + law.b * I;
  const double dmu = std::tan(law.theta_max) - mu_min;
  return mu_min + dmu * I / (law.I0 + I);  // Eq. 3 written to stay finite at I = 0
}

/// d mu* / d I of the chosen law (used by implicit friction and Newton steps).
inline double friction_mu_derivative(double I, const RheologyLaw& law) {
  if (law.friction == FrictionLaw::linear_eq2) return law.b;
  const double dmu = std::tan(law.theta_max) - std::tan(law.theta_min);
  return dmu * law.I0 / ((law.I0 + I) * (law.I0 + I));
}

/// The inertial number of steady uniform flow at slope theta: mu*(I) = tan(theta).
/// Empty where no such flow exists (theta <= theta_min; theta >= theta_max for Eq. 3).
inline std::optional<double> uniform_flow_inertial_number(double theta, const RheologyLaw& law) {
  const double excess = std::tan(theta) - std::tan(law.theta_min);
  if (!(excess > 0.0)) return std::nullopt;
  if (law.friction == FrictionLaw::linear_eq2) return excess / law.b;
  const double room = std::tan(law.theta_max) - std::tan(theta);
  if (!(room > 0.0)) return std::nullopt;
  return law.I0 * excess / room;
}

/// Eq. (6): depth-averaged volume fraction against I (3D-equivalent).
inline double volume_fraction_phi(double I, const RheologyLaw& law) {
  return law.phi_max + (law.phi_min - law.phi_max) * I;
}

/// h_stop(theta) in units of d; empty outside (theta_min, theta_max).
inline std::optional<double> hstop_over_d(double theta, const RheologyLaw& law) {
  if (!(theta > law.theta_min && theta < law.theta_max)) return std::nullopt;
  return law.B * (law.theta_max - theta) / (theta - law.theta_min);
}

}  // namespace wallforce::calib
