#pragma once
#include <string>
// x-momentum balance (along the bed) of the control volume V0 between the upstream section S1 and the
// outgoing section S2 at the wall top (Faug et al. 2009, Sec. III A, Fig. 5), steady, per unit width:
//   Fn = F_dyn + F_pressure + F_weight-friction                                   (12)
//   F_dyn             = beta rho1 (q1 u1 - q2 u2 cos(alpha))                       (14)
//   F_pressure        = k rho1 g h1^2 cos(theta) / 2                               (15)
//   F_weight-friction = rho1 g V0 (sin(theta) - mu_zm cos(theta))                  (16)
// The influence-zone closure (docs/control_volume_model.md, issue 16) generalises Eq. (16) to
//   F_weight-friction = Pi rho1 g V0 (sin(theta) - mu_zm cos(theta)) - mu_zm N_jet
// with Pi the weight less friction of the whole influence zone (S1 in undisturbed flow) in units of the
// dead-zone volume's, and N_jet the bed-normal momentum flux of the outgoing jet, which Eq. (13) adds to the
// bed-normal load R_y that the friction acts on (Pi = 1, N_jet = 0: the paper's Eq. 16).
// with q = u h the volume flux through a section. Eq. (14) is written here with both fluxes so that an
// unsteady field (the shallow solver's time average) keeps its own q2; a steady section has q2 = q1 and
// u2 = delta_u u1, which is the paper's F_dyn = beta rho1 u1^2 h1 (1 - delta_u cos(alpha)). No stress acts
// on S2 (the paper's free outflow) and k is the earth-pressure coefficient at S1 (k = 1: lithostatic).
// Every model (the analytic model, the shallow and steady paths, the DEM row of the comparator) evaluates
// the balance through this one function.

#include <cmath>

namespace wallforce {

/// What crosses the two sections, and the area between them.
struct ControlVolumeFlow {
  double rho1 = 0;   // kg/m^3, bulk density (constant through V0: the paper's incompressible balance)
  double g = 9.81;   // m/s^2
  double theta = 0;  // rad, bed slope
  double h1 = 0;     // m, depth at S1 normal to the bed
  double q1 = 0;     // m^2/s, volume flux through S1 (u1 h1)
  double u1 = 0;     // m/s, depth-averaged velocity at S1
  double q2 = 0;     // m^2/s, volume flux through S2
  double u2 = 0;     // m/s, velocity at S2
  double alpha = 0;  // rad, angle of u2 to the bed
  double V0 = 0;     // m^2, area of the control volume
};

/// The closure coefficients the balance needs: momentum-flux shape factor beta = <u^2>/u^2 at the
/// sections, earth-pressure coefficient k = sigma_xx / sigma_zz at S1, basal friction mu_zm under V0.
struct MomentumBalanceCoefficients {
  double beta = 1.0;
  double k = 1.0;
  double mu_zm = 0.0;
  double influence_factor = 1.0;  // Pi (influence-zone closure); 1: Eq. (16)
  double jet_normal_momentum = 0.0;  // N/m, N_jet (influence-zone closure); 0: Eq. (16)
};

/// Eqs. (12), (14)-(16), N/m.
struct MomentumBalance {
  double F_dyn = 0;
  double F_pressure = 0;
  double F_weight_friction = 0;
  double Fn = 0;
};

/// Lithostatic force on a section of depth h normal to the bed, rho g h^2 cos(theta) / 2: Eq. (15) with
/// k = 1, the paper's reference force F0_hydro (Sec. IV B).
inline double hydrostatic_force(double rho, double g, double h, double theta) {
  return 0.5 * rho * g * h * h * std::cos(theta);
}

MomentumBalance control_volume_momentum_balance(const ControlVolumeFlow& flow, const MomentumBalanceCoefficients& c);

/// The domain every model of the wall force shares: a dense flow pushes on the wall, so a balance with a
/// non-finite term or Fn < 0 (a wall pulled upstream: no granular flow has tension) is outside the model's
/// validity, wherever it came from (the closure far from its slopes, an incoming flow no dense rheology
/// describes). ModelDomainError naming `model`, the slope (rad) and the terms of Eq. 12.
void require_pushing_wall_force(const MomentumBalance& balance, double theta, const std::string& model);

}  // namespace wallforce
