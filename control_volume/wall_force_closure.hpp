#pragma once
// Closures of the control-volume model (Faug et al. 2009, Sec. III B-D and IV A): the angles of the
// free surface (alpha_sl), of the dead zone (alpha_zm) and of the outgoing flow (alpha), the velocity
// and depth ratios delta_u, delta_h and the influence length L.
//   Eqs. (17)-(18): alpha_sl piecewise linear in theta through (theta_min, 0), (theta_max, alpha_sl_c)
//                   and (theta_c, pi/2); Eqs. (23)-(24) are alpha_sl_c = theta_min, theta_c = pi/2.
//   Eq. (19): alpha = (alpha_sl + alpha_zm) / 2
//   Eq. (21): delta_u = 1 - kappa alpha;  Eq. (22): delta_h = 1 / delta_u;  kappa_e = (1 - e) / (pi/2)
//   final closure (Sec. IV A): alpha_zm = theta - theta_min, L = H / tan(theta - theta_min); a closure
//                   file (calib/closure_file.hpp) may give the dead-zone angle theta - alpha_zm apart
//                   from theta_min, and the slopes it was calibrated on
//   implicit closure (Sec. III B): alpha_zm solves Eq. (20) and L follows Eq. (11), both generalised
//   to H != h1 (docs/control_volume_model.md).
//   influence-zone closure (issue 16, docs/control_volume_model.md): the final closure's angles, L and
//   V0, with S1 moved upstream into undisturbed flow: the weight less friction of the whole influence
//   zone is Pi times Eq. (16)'s over V0, one Pi in the dense regime (theta <= theta_max) and one above,
//   fitted to the DEM wall reference (calibrate-closure), the friction acts on the bed-normal load R_y of Eq. (13), and
//   beta is the DEM's measured beta(I) at S1 in place of Bagnold's 5/4; above theta_max, where the flow
//   accelerates, the flow at S1 is the wall-free flow influence_length_factor L upstream of the wall.
#include <cmath>
#include <optional>

namespace wallforce {

enum class ClosureKind { final_sec4, implicit_sec3, influence_zone };

/// Eq. (20) as it follows from the geometry of Eqs. (10)-(11) (denominator 1 + (h1/H)(delta_h/cos(alpha) - 1)),
/// or as printed in the paper (+ 1 in place of - 1; see docs/control_volume_model.md).
enum class Eq20Form { geometric, as_printed };

struct ClosureParameters {
  ClosureKind kind = ClosureKind::final_sec4;
  double theta_min = 14.0 * M_PI / 180.0;   // rad
  double theta_max = 24.0 * M_PI / 180.0;   // rad
  double alpha_sl_c = 14.0 * M_PI / 180.0;  // rad, alpha_sl at theta_max; Eq. (23): theta_min
  double theta_c = M_PI / 2.0;              // rad, slope where alpha_sl reaches pi/2; Eq. (24): pi/2
  double beta = 1.25;                       // momentum-flux profile factor (Bagnold: 5/4)
  double k = 1.0;                           // earth-pressure coefficient sigma_xx / sigma_yy
  double kappa = (1.0 - 0.5) / (M_PI / 2.0);  // Eq. (21); kappa_e with e = 0.5
  double mu_zm = 0.24932800284318071;       // basal friction in the dead zone; tan(theta_min)
  Eq20Form eq20_form = Eq20Form::geometric;
  double root_tolerance = 1e-12;            // rad, on alpha_zm (implicit closure)
  std::optional<double> theta_dead_zone;    // rad, theta - alpha_zm of the final closure; empty: theta_min (Fig. 6b)
  // Slopes the constants were calibrated on (a closure file); outside them a slope is refused
  // (ModelDomainError) or, with extrapolate, computed and flagged in ClosureState::extrapolated.
  double theta_valid_min = 0.0;             // rad
  double theta_valid_max = M_PI / 2.0;      // rad
  bool extrapolate = false;
  // Pi of the influence-zone closure: influence_factor in the dense regime (theta <= theta_max, the boundary
  // Eqs. 17-18 use), influence_factor_dilute above it
  double influence_factor = 1.0;
  double influence_factor_dilute = 1.0;
  // Above theta_max the incoming flow accelerates, so the one given at the wall's place is brought upstream to
  // S1, influence_length_factor L upstream of the wall (L of Eq. 11), along its wall-free acceleration
  // (wall_free_inflow.hpp); 0: S1 takes the flow given
  double influence_length_factor = 0.0;
  // beta(I) = 1 + (beta_law_0 - 1) / (1 + I / beta_law_I) in place of beta (influence-zone closure with a
  // measured law; beta_law_I = 0: none, beta stays)
  double beta_law_0 = 1.25;
  double beta_law_I = 0.0;
};

/// The momentum-flux factor the balance uses for an incoming flow of inertial number I: beta, or the
/// influence-zone closure's measured beta(I).
inline double momentum_flux_factor(double I, const ClosureParameters& p) {
  if (p.kind != ClosureKind::influence_zone || !(p.beta_law_I > 0.0)) return p.beta;
  return 1.0 + (p.beta_law_0 - 1.0) / (1.0 + I / p.beta_law_I);
}

/// The scene's word for a kind: "final", "implicit", "influence_zone".
inline const char* closure_kind_name(ClosureKind kind) {
  return kind == ClosureKind::final_sec4 ? "final" : kind == ClosureKind::implicit_sec3 ? "implicit" : "influence_zone";
}

/// Whether slope theta [rad] lies in the paper's dense regime (theta <= theta_max), where the influence-zone
/// closure takes its dense Pi.
inline bool in_dense_regime(double theta, const ClosureParameters& p) { return theta <= p.theta_max; }

/// Pi of the influence-zone closure at slope theta [rad]: one constant per regime of the paper's closure,
/// dense and dilute (above theta_max); 1 (Eq. 16 as printed) for the paper's closures.
inline double influence_zone_factor(double theta, const ClosureParameters& p) {
  if (p.kind != ClosureKind::influence_zone) return 1.0;
  return in_dense_regime(theta, p) ? p.influence_factor : p.influence_factor_dilute;
}

/// The dead zone's surface angle to the horizontal, theta - alpha_zm, of the final closure.
inline double dead_zone_angle_to_horizontal(const ClosureParameters& p) { return p.theta_dead_zone.value_or(p.theta_min); }

/// Whether theta lies outside the closure's calibrated slopes: false inside; true outside with
/// extrapolate; throws ModelDomainError outside without it.
bool closure_extrapolates(double theta, const ClosureParameters& p);

struct ClosureState {
  double alpha_sl = 0;  // rad
  double alpha_zm = 0;  // rad
  double alpha = 0;     // rad
  double delta_u = 0;   // u2 / u1
  double delta_h = 0;   // h2 / h1
  double L = 0;         // m, influence length
  double eq20_residual = 0;  // tan(alpha_zm) minus the right side of Eq. (20) (implicit closure)
  int iterations = 0;        // root-finder iterations (implicit closure)
  bool extrapolated = false; // theta outside the closure's calibrated slopes (ClosureParameters::extrapolate)
};

/// Restitution-based kappa_e = (1 - e) / (pi/2) (Sec. IV A).
inline double kappa_from_restitution(double e) { return (1.0 - e) / (M_PI / 2.0); }

/// Eqs. (17)-(18); throws ModelDomainError outside theta_min < theta < theta_c.
double free_surface_angle(double theta, const ClosureParameters& p);

/// Right-hand side of Eq. (20) for a trial alpha_zm.
double eq20_tan_alpha_zm(double alpha_zm, double alpha_sl, double h1, double H, const ClosureParameters& p);

/// Both closures; throws ModelDomainError where they have no answer (delta_u <= 0, no bracket, L <= 0).
ClosureState solve_closure(double theta, double h1, double H, const ClosureParameters& p);

}  // namespace wallforce
