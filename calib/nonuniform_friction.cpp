#include "calib/nonuniform_friction.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/interpolation_1d.hpp"

namespace wallforce::calib {

double eq5_mu_star(double theta, double h_up, double u_up, double h_down, double u_down, double h_centre,
                   const Eq5Parameters& p) {
  const double sign = p.differences == Eq5Differences::consistent_with_eq4 ? 1.0 : -1.0;
  const double dh = sign * (h_down - h_up) / p.window;
  const double dhu2 = sign * (h_down * u_down * u_down - h_up * u_up * u_up) / p.window;
  return std::tan(theta) - p.k * dh - p.beta / (p.g * h_centre * std::cos(theta)) * dhu2;
}

NonuniformPoint nonuniform_point(const ChannelProfile& profile, double x0, double theta, double d,
                                 const InertialNumberDefinition& definition, const Eq5Parameters& p) {
  if (profile.x.size() < 2 || profile.h.size() != profile.x.size() || profile.u.size() != profile.x.size())
    throw InputError("Eq. 5: the channel profile needs at least 2 points with as many h and u values");
  const double lo = x0 - 0.5 * p.window, hi = x0 + 0.5 * p.window;
  if (!(p.window > 0.0) || lo < profile.x.front() || hi > profile.x.back())
    throw InputError(fmt::format("Eq. 5: the window [{:.4g}, {:.4g}] m around x0 = {:.4g} m must lie inside the "
                                 "profile [{:.4g}, {:.4g}] m", lo, hi, x0, profile.x.front(), profile.x.back()));
  const Interpolation1D h(profile.x, profile.h, InterpolationKind::linear);
  const Interpolation1D u(profile.x, profile.u, InterpolationKind::linear);
  NonuniformPoint point;
  point.x0 = x0;
  point.h = h(x0);
  point.u = u(x0);
  point.I = inertial_number(point.u, point.h, d, p.g * std::cos(theta), definition);
  point.mu_star = eq5_mu_star(theta, h(lo), u(lo), h(hi), u(hi), point.h, p);
  return point;
}

}  // namespace wallforce::calib
