#pragma once
// Mean force per unit width on the obstacle from computed fields, by the control-volume momentum balance
// of Faug, Beguin & Chanut (2009), Eqs. (9)-(16), between the upstream section S1 (x = x1) and the
// outgoing section S2 at the wall top:
//   F_dyn             = beta rho1 (q1 u1 - q2 u2 cos(alpha))       Eq. (14), with q2 u2 = h1 u1^2 delta_u
//                                                                  in the paper's notation
//   F_pressure        = 1/2 k rho1 g h1^2 cos(theta)               Eq. (15)
//   F_weight-friction = rho1 g V0 (sin(theta) - mu_zm cos(theta))  Eq. (16), V0 = int_{x1}^{x_wall} (h + b) dx
//   F_n               = F_dyn + F_pressure + F_weight-friction      Eq. (12)
// rho1 = phi(I1) rho_p (Eq. 6, held within [phi_min, phi_max]) with I1 the inflow inertial number (Eq. 1 or
// its general form); alpha is
// the angle of the outgoing flow to the bed: the dead-zone angle for closure (a), 0 for the step (b).
// For the reflective wall (c) the pressure force on the wall face is also returned, rho1 times the
// solver's boundary momentum flux there (RunResult::wall_force_right).
#include <cmath>
#include <limits>
#include <vector>

#include "shallow/obstacle.hpp"
#include "shallow/solver.hpp"

namespace wallforce::shallow {

struct WallForceParams {
  double rho_p = 2450.0;                      // kg/m^3, particle density (glass beads in the paper)
  double mu_zm = 0.24932800284318068;         // tan(14 deg), basal friction of the dead zone (Sec. IV A)
  double x_section1 = 0.0;                    // m, position of S1 (upstream end of the control volume)
  double rho1 = 0.0;                          // kg/m^3; > 0: the incoming density given by the scene,
                                              // else phi(I1) rho_p from Eq. (6)
  double h_section2 = 0.0;                    // m; > 0: the depth at S2 itself (the steady path's
                                              // control depth at the wall top), else the last cell's
};

struct WallForce {
  double total = 0.0;            // N/m
  double dynamic = 0.0;          // N/m
  double pressure = 0.0;         // N/m
  double weight_friction = 0.0;  // N/m
  double face = std::numeric_limits<double>::quiet_NaN();  // N/m, (c) only
  double h1 = 0.0, u1 = 0.0, I1 = 0.0, rho1 = 0.0;  // section S1
  double h2 = 0.0, u2 = 0.0, alpha = 0.0;            // section S2
  double V0 = 0.0;                                   // m^2, material volume in the control volume
};

/// face_momentum_flux: the solver's momentum flux at the wall (m^3/s^2), used for (c) only.
WallForce wall_force_balance(const SolverConfig& config, const std::vector<double>& h, const std::vector<double>& q,
                             const ObstacleConfig& obstacle, const WallForceParams& params,
                             double face_momentum_flux = std::numeric_limits<double>::quiet_NaN());

}  // namespace wallforce::shallow
