// Control-volume wall force from computed fields; see wall_force.hpp.
#include "shallow/wall_force.hpp"

#include <algorithm>
#include <stdexcept>

#include "control_volume/momentum_balance.hpp"
#include "core/inertial_number.hpp"
#include "calib/rheology_law.hpp"

namespace wallforce::shallow {

namespace {
/// Linear interpolation of cell-centred values at x (clamped to the first/last centre).
double at(const Grid& g, const std::vector<double>& w, double x) {
  const double s = std::clamp((x - g.x_left) / g.dx() - 0.5, 0.0, static_cast<double>(g.n - 1));
  const auto i = std::min(static_cast<std::size_t>(s), g.n - 2);
  const double f = s - static_cast<double>(i);
  return (1.0 - f) * w[i] + f * w[i + 1];
}
}  // namespace

WallForce wall_force_balance(const SolverConfig& c, const std::vector<double>& h, const std::vector<double>& q,
                             const ObstacleConfig& o, const WallForceParams& p, double face_momentum_flux) {
  const Grid& g = c.grid;
  if (h.size() != g.n || q.size() != g.n) throw std::invalid_argument("wall_force: field size != n");
  if (!(p.x_section1 >= g.x_left && p.x_section1 < o.x_wall))
    throw std::invalid_argument("wall_force: S1 must lie upstream of the wall inside the grid");
  const ModelParams& m = c.model;
  const double gc = m.g_cos();
  WallForce F;
  F.h1 = at(g, h, p.x_section1);
  const double q1 = at(g, q, p.x_section1);
  F.u1 = F.h1 > m.h_dry ? q1 / F.h1 : 0.0;
  F.I1 = F.h1 > m.h_dry ? inertial_number(std::abs(F.u1), F.h1, c.friction.grain_diameter, gc,
                                                 c.friction.inertial)
                        : 0.0;
  // Eq. (6) is linear in I and leaves [phi_min, phi_max] beyond I = 1 (thin or fast sections): hold it
  // at the end of its range rather than letting the density go to zero or negative. A scene that
  // gives the incoming density (p.rho1 > 0) uses it instead, as the control-volume model does.
  const auto& law = c.friction.law;
  const double phi = std::clamp(calib::volume_fraction_phi(F.I1, law), std::min(law.phi_min, law.phi_max),
                                std::max(law.phi_min, law.phi_max));
  F.rho1 = p.rho1 > 0.0 ? p.rho1 : phi * p.rho_p;

  // S2: the last cell at the wall top (a, c) or on the crest of the step (b)
  std::size_t i2 = g.n - 1;
  if (o.kind == ObstacleKind::overflowable_step)
    while (i2 > 0 && g.x_center(i2) > o.x_wall + o.step_width) --i2;
  // The depth at the brink leaves the critical depth like a square root (steady_profile_jump.hpp), so
  // the last cell centre, dx/2 upstream, is an O(sqrt(dx)) estimate of it; a caller that knows it says so.
  F.h2 = p.h_section2 > 0.0 ? p.h_section2 : h[i2];
  const double q2 = q[i2];
  F.u2 = F.h2 > m.h_dry ? q2 / F.h2 : 0.0;
  F.alpha = 0.0;
  if (o.kind == ObstacleKind::dead_zone_closure) F.alpha = m.theta - o.theta_min;

  // V0 = int_{x1}^{x_wall} (h + b) dx over (parts of) cells
  const std::vector<double> bed = c.bed.empty() ? std::vector<double>(g.n, 0.0) : c.bed;
  for (std::size_t i = 0; i < g.n; ++i) {
    const double xl = g.x_face(i), xr = xl + g.dx();
    const double overlap = std::max(0.0, std::min(xr, o.x_wall) - std::max(xl, p.x_section1));
    F.V0 += (h[i] + bed[i]) * overlap;
  }
  const MomentumBalance balance = control_volume_momentum_balance(
      {F.rho1, m.g, m.theta, F.h1, q1, F.u1, q2, F.u2, F.alpha, F.V0}, {m.beta, m.k, p.mu_zm});
  F.dynamic = balance.F_dyn;
  F.pressure = balance.F_pressure;
  F.weight_friction = balance.F_weight_friction;
  F.total = balance.Fn;
  if (o.kind == ObstacleKind::reflective_wall) F.face = F.rho1 * face_momentum_flux;
  return F;
}

}  // namespace wallforce::shallow
