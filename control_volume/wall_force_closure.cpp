#include "control_volume/wall_force_closure.hpp"

#include <fmt/format.h>

#include "calib/dead_zone_closure.hpp"
#include "core/error.hpp"
#include "core/root_bracketed.hpp"
#include "control_volume/control_volume_geometry.hpp"

namespace wallforce {
namespace {
double deg(double rad) { return rad * 180.0 / M_PI; }

void finish_velocity_ratios(ClosureState& s, const ClosureParameters& p) {
  s.alpha = 0.5 * (s.alpha_sl + s.alpha_zm);                 // Eq. (19)
  s.delta_u = 1.0 - p.kappa * s.alpha;                       // Eq. (21)
  if (!(s.delta_u > 0.0))
    throw ModelDomainError(fmt::format(
        "closure gives delta_u = 1 - kappa alpha = {:.4g} <= 0 (kappa = {:.4g}, alpha = {:.4g} deg): the "
        "outgoing flow would stop or reverse; allowed: kappa < 1/alpha = {:.4g}",
        s.delta_u, p.kappa, deg(s.alpha), 1.0 / s.alpha));
  s.delta_h = 1.0 / s.delta_u;                               // Eq. (22), mass conservation at equal density
}
}  // namespace

double free_surface_angle(double theta, const ClosureParameters& p) {
  if (!(theta > p.theta_min))
    throw ModelDomainError(fmt::format(
        "slope theta = {:.4g} deg is at or below theta_min = {:.4g} deg: no steady flow exists and the dead "
        "zone grows without bound (Sec. IV A); allowed: theta_min < theta < 90 deg",
        deg(theta), deg(p.theta_min)));
  if (!(theta < p.theta_c))
    throw ModelDomainError(fmt::format(
        "slope theta = {:.4g} deg is at or above theta_c = {:.4g} deg, where the free-surface angle of "
        "Eq. (18) reaches 90 deg; allowed: theta < theta_c",
        deg(theta), deg(p.theta_c)));
  return calib::free_surface_angle_law(theta, p.theta_min, p.theta_max, p.alpha_sl_c, p.theta_c);  // Eqs. (17)-(18)
}

bool closure_extrapolates(double theta, const ClosureParameters& p) {
  if (theta >= p.theta_valid_min && theta <= p.theta_valid_max) return false;
  if (p.extrapolate) return true;
  throw ModelDomainError(fmt::format(
      "slope theta = {:.4g} deg is outside the slopes [{:.4g}, {:.4g}] deg the closure was calibrated on; "
      "set closure.outside_range = \"extrapolate\" to use it there anyway (docs/closure.md)",
      deg(theta), deg(p.theta_valid_min), deg(p.theta_valid_max)));
}

double eq20_tan_alpha_zm(double alpha_zm, double alpha_sl, double h1, double H, const ClosureParameters& p) {
  const double alpha = 0.5 * (alpha_sl + alpha_zm);
  const double delta_h = 1.0 / (1.0 - p.kappa * alpha);
  const double offset = p.eq20_form == Eq20Form::geometric ? -1.0 : 1.0;
  return std::tan(alpha_sl) / (1.0 + h1 / H * (delta_h / std::cos(alpha) + offset));
}

ClosureState solve_closure(double theta, double h1, double H, const ClosureParameters& p) {
  ClosureState s;
  s.extrapolated = closure_extrapolates(theta, p);
  s.alpha_sl = free_surface_angle(theta, p);
  if (p.kind != ClosureKind::implicit_sec3) {  // final and influence-zone closures
    const double dead_zone = dead_zone_angle_to_horizontal(p);  // (theta - alpha_zm) ~ theta_min, Fig. 6(b)
    if (!(theta > dead_zone))
      throw ModelDomainError(fmt::format(
          "slope theta = {:.4g} deg is at or below the dead-zone angle theta - alpha_zm = {:.4g} deg of the "
          "closure: the dead zone grows without bound; allowed: theta > {:.4g} deg",
          deg(theta), deg(dead_zone), deg(dead_zone)));
    s.alpha_zm = theta - dead_zone;
    finish_velocity_ratios(s, p);
    s.L = H / std::tan(theta - dead_zone);
    return s;
  }
  // Eq. (20) is implicit because delta_h depends on alpha = (alpha_sl + alpha_zm)/2. Its left side
  // rises from 0 to infinity on (0, pi/2); the right side stays finite while delta_u > 0, so a root is
  // bracketed on (0, alpha_max) with alpha_max the smaller of pi/2 and the angle where delta_u -> 0.
  const double alpha_zm_cap = std::min(M_PI / 2.0, 2.0 / p.kappa - s.alpha_sl);
  const double hi = alpha_zm_cap * (1.0 - 1e-9);
  if (!(hi > 0.0))
    throw ModelDomainError(fmt::format(
        "Eq. (20) has no admissible alpha_zm: kappa = {:.4g} makes delta_u <= 0 already at alpha_sl = {:.4g} "
        "deg; allowed: kappa < 2/alpha_sl",
        p.kappa, deg(s.alpha_sl)));
  const auto residual = [&](double a) { return std::tan(a) - eq20_tan_alpha_zm(a, s.alpha_sl, h1, H, p); };
  const std::optional<RootResult> root = find_root_bracketed(residual, 0.0, hi, p.root_tolerance);
  if (!root)
    throw ModelDomainError(fmt::format(
        "Eq. (20) root not bracketed in alpha_zm in (0, {:.4g}) deg (theta = {:.4g} deg, h1/H = {:.4g})",
        deg(hi), deg(theta), h1 / H));
  s.alpha_zm = root->x;
  s.eq20_residual = root->residual;
  s.iterations = root->iterations;
  finish_velocity_ratios(s, p);
  // Positive for every H: h2 / cos(alpha) >= h1 because delta_h >= 1.
  s.L = influence_length_from_free_surface(h1, H, s.delta_h * h1, s.alpha, s.alpha_sl);
  return s;
}

}  // namespace wallforce
