#pragma once
// Scene-level physical parameters of the depth-averaged (Savage-Hutter type) model
//   d_t h + d_x(hu) = 0
//   d_t(hu) + d_x(beta h u^2 + 1/2 k g cos(theta) h^2) = g h (sin(theta) - mu cos(theta) u/|u|) - k g cos(theta) h d_x b
// in slope-aligned coordinates (x down-slope, h normal to the bed). The steady form is Eq. (4) of
// Faug, Beguin & Chanut, PRE 80, 021305 (2009). Fixed for a run.
#include <cmath>

namespace wallforce::shallow {

struct ModelParams {
  double g = 9.81;       // m s^-2, gravity magnitude
  double theta = 0.0;    // rad, slope angle, (-pi/2, pi/2)
  double beta = 1.25;    // momentum-flux profile factor (Bagnold profile: 5/4), >= 1
  // m, >= 0: below about this depth the profile factor relaxes to plug flow (beta_eff -> 1, see
  // beta_effective). A Bagnold profile needs a layer many grains thick, and a constant beta > 1 makes
  // both characteristics faster than u at a dry front, so that each newly wetted cell receives the
  // velocity beta u and fronts accelerate without bound. 0 keeps beta constant. Default: 1 mm = d.
  double h_beta = 1e-3;
  double k = 1.0;        // earth-pressure coefficient sigma_xx / sigma_yy, > 0
  // m, depth below which a cell is dry (velocity zero, no momentum), > 0. Thinner films only produce
  // ill-defined velocities q/h at fronts that throttle the CFL step; 1e-6 m is 1e-3 grain diameters.
  double h_dry = 1e-6;
  // m, films thinner than this have their velocity damped by 2h^2/(h^2 + h_thin^2) in the source step
  // (Kurganov-Petrova desingularisation; default 10 h_dry); 0 switches it off, >= 0. Without it a film a few h_dry thick
  // races ahead of granular fronts at spurious speeds (AvalancheImpact test).
  double h_thin = 1e-5;

  double g_cos() const { return g * std::cos(theta); }
  double g_sin() const { return g * std::sin(theta); }
};

/// The subset the numerical fluxes need; built once from ModelParams.
struct FluxParams {
  double g_cos = 9.81;  // g cos(theta)
  double beta = 1.0;
  double k = 1.0;
  double h_dry = 1e-10;
  double h_beta = 0.0;
};

inline FluxParams flux_params(const ModelParams& m) { return {m.g_cos(), m.beta, m.k, m.h_dry, m.h_beta}; }

/// beta_eff(h) = 1 + (beta - 1) h^2 / (h^2 + h_beta^2) and h d(beta_eff)/dh.
struct BetaEffective {
  double value;
  double h_derivative;  // h * d beta_eff / dh
};

inline BetaEffective beta_effective(double h, double beta, double h_beta) {
  if (!(h_beta > 0.0)) return {beta, 0.0};
  const double h2 = h * h, s = h2 + h_beta * h_beta;
  return {1.0 + (beta - 1.0) * h2 / s, (beta - 1.0) * 2.0 * h2 * h_beta * h_beta / (s * s)};
}

}  // namespace wallforce::shallow
