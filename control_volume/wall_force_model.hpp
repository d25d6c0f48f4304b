#pragma once
// Mean steady force per unit width of a dense granular flow on a wall it overflows: momentum balance
// on the control volume V0 between the undisturbed section S1 and the outgoing section S2 at the wall
// top (Faug et al. 2009, Sec. III A, Eqs. 9-16):
//   Fn = F_dyn + F_pressure + F_weight-friction                                         (12)
//   F_dyn             = beta rho1 u1^2 h1 (1 - delta_u cos(alpha))                       (14)
//   F_pressure        = k rho1 g h1^2 cos(theta) / 2                                     (15)
//   F_weight-friction = rho1 g V0 (sin(theta) - mu_zm cos(theta))                        (16)
//   Ft = -beta rho1 u1^2 h1 delta_u sin(alpha) - rho1 g V0 cos(theta) + R_y              (13)
// The model does not determine Ft and R_y separately; the paper closes Eq. (13) with its DEM finding
// Ft ~ 0, so R_y = beta rho1 u1^2 h1 delta_u sin(alpha) + rho1 g V0 cos(theta) is reported.
// The reference forces are F0_hydro = rho1 g h1^2 cos(theta) / 2 and F0_dyn = rho1 u1^2 h1 / 2.
#include <cmath>

#include "core/inertial_number.hpp"
#include "control_volume/wall_force_closure.hpp"
#include "control_volume/wall_free_inflow.hpp"

namespace wallforce {

/// The undisturbed incoming flow at S1 and the wall.
struct ApproachFlow {
  double theta = 0;        // rad, bed slope
  double h1 = 0;           // m, flow depth normal to the bed
  double u1 = 0;           // m/s, depth-averaged velocity
  double rho1 = 0;         // kg/m^3, bulk density phi rho_p
  double wall_height = 0;  // m, H, normal to the bed
  double d = 1e-3;         // m, grain diameter (for I only)
  double g = 9.81;         // m/s^2
  InertialNumberDefinition inertial_number;  // which definition of I is reported
  // mu*(I) of the rheology at this flow: the influence-zone closure's wall-free acceleration above theta_max
  // (wall_free_inflow.hpp) needs it; NaN: not given (refused where it is needed)
  double mu1 = NAN;
};

/// The largest inertial number (Eq. 1) of an incoming flow the wall-force models describe. They are models
/// of dense flows (Sec. I: the "granular liquid" regime between quasistatic and dilute); their rheology
/// mu*(I) (Eqs. 2, 3) and closure were measured over the paper's 16-32 deg (Fig. 8), which our DEM
/// reference covers up to I = 2.28 (data/dem_wall_reference at 32 deg, the paper's reservoir feed: a flow
/// 7.6 d deep at 1.23 m/s; docs/dem_wall.md). I is the ratio of the
/// confinement time d sqrt(rho/P) to the shear time 1/gamma_dot: well past 1, grains are sheared apart
/// faster than pressure rearranges them and the flow turns collisional, which the dense balance
/// (lithostatic k, Bagnold beta) is not made for. The bound is ours: a margin above the measured range,
/// not a measured transition. Beyond it every model refuses (issue 18: I = 1145 at 89.9 deg gave
/// Fn = 3.7e5 N/m for a 2 cm flow).
inline constexpr double kDenseFlowMaxInertialNumber = 2.5;

/// ModelDomainError unless the incoming flow is a dense flow (I <= kDenseFlowMaxInertialNumber), naming I,
/// u1 and h1.
void require_dense_approach_flow(const ApproachFlow& flow);

struct WallForcePrediction {
  ClosureState closure;
  double V0 = 0;                 // m^2 (per unit width)
  double mass = 0;               // kg/m, rho1 V0: the control volume's material
  double F_dyn = 0;              // N/m
  double F_pressure = 0;         // N/m
  double F_weight_friction = 0;  // N/m
  double Fn = 0;                 // N/m
  double Ft = 0;                 // N/m (closure assumption Ft = 0, see header)
  double R_y = 0;                // N/m
  double P_y = 0;                // N/m, weight of V0 normal to the bed, -rho1 g V0 cos(theta) (Fig. 8c)
  double momentum_y = 0;         // N/m, -beta rho1 u1^2 h1 delta_u sin(alpha) (Fig. 8c)
  double F0_hydro = 0;           // N/m
  double F0_dyn = 0;             // N/m
  double I = 0;                  // inertial number of the incoming flow
  double Fr = 0;                 // u1 / sqrt(g h1 cos(theta))
  FlowSection S1;                // the flow through S1, where Eqs. (14)-(15) are evaluated (wall_free_inflow.hpp)
};

/// Throws InputError for impossible inputs (h1 <= 0, H <= 0, u1 <= 0, theta >= 90 deg, rho1 <= 0) and
/// ModelDomainError outside the model's domain; every returned field is finite.
WallForcePrediction predict_wall_force(const ApproachFlow& flow, const ClosureParameters& closure);

}  // namespace wallforce
