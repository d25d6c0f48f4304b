#include "dem/contact_parameters.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "dem/grain_shape.hpp"

namespace wallforce::dem {

namespace {
double x_of_zeta(double zeta) { return zeta / std::sqrt(1.0 - zeta * zeta); }

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}
}  // namespace

const ParameterTable<ContactTargets>& contact_target_parameters() {
  static const ParameterTable<ContactTargets> table = [] {
    ParameterTable<ContactTargets> t;
    t.real("material.kn_N_m", "N/m", [](auto& c) -> auto& { return c.normal_stiffness; }, Range::positive(),
           "DEM normal contact stiffness k_n")
        .real("material.kt_over_kn", "1", [](auto& c) -> auto& { return c.tangential_ratio; }, Range::closed(0.0, 10.0),
              "DEM tangential to normal stiffness k_t/k_n")
        .real("material.restitution", "1", [](auto& c) -> auto& { return c.restitution; }, Range::left_open(0.0, 1.0),
              "restitution coefficient e of a binary collision (DEM; kappa_e of the closure)")
        .real("material.friction_coefficient", "1", [](auto& c) -> auto& { return c.friction; },
              Range::closed(0.0, 10.0), "DEM inter-grain friction mu")
        .choice("dem.damping", [](auto& c) -> auto& { return c.damping; },
                std::vector<std::pair<std::string, DampingCalibration>>{
                    {"exact_no_tension", DampingCalibration::exact_no_tension},
                    {"tensile_formula", DampingCalibration::tensile_formula}},
                "how the dashpot is set from e: exact for the no-tension law, or the classic tensile formula")
        .choice("dem.coulomb_normal", [](auto& c) -> auto& { return c.coulomb_normal; },
                std::vector<std::pair<std::string, CoulombNormal>>{{"elastic", CoulombNormal::elastic},
                                                                   {"total", CoulombNormal::total}},
                "normal force of the Coulomb cap mu N: its elastic part kn delta (the paper), or the total one with "
                "the dashpot (as LAMMPS)");
    return t;
  }();
  return table;
}

double damping_ratio_tensile(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

double restitution_tensile(double zeta) { return std::exp(-x_of_zeta(zeta) * M_PI); }

double restitution_no_tension(double zeta) {
  const double x = x_of_zeta(zeta);
  return std::exp(-x * (M_PI - 2.0 * std::atan(x)));
}

double damping_ratio_no_tension(double e) {
  require(e > std::exp(-2.0) && e <= 1.0,
          fmt::format("key 'material.restitution' = {} is outside (exp(-2) = 0.1353, 1], the range reachable by a "
                      "no-tension linear dashpot; use dem.damping = \"tensile_formula\" below it",
                      e));
  if (e == 1.0) return 0.0;
  // x (pi - 2 atan x) grows monotonically from 0 to 2; bisection on x, then zeta = x / sqrt(1 + x^2).
  const double target = -std::log(e);
  double lo = 0.0, hi = 1.0;
  while (hi * (M_PI - 2.0 * std::atan(hi)) < target) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mid * (M_PI - 2.0 * std::atan(mid)) < target ? lo : hi) = mid;
  }
  const double x = 0.5 * (lo + hi);
  return x / std::sqrt(1.0 + x * x);
}

double collision_time_no_tension(double kn, double m_eff, double zeta) {
  const double omega = std::sqrt(kn / m_eff * (1.0 - zeta * zeta));
  return (M_PI - 2.0 * std::atan(x_of_zeta(zeta))) / omega;
}

double collision_time_tensile(double kn, double m_eff, double zeta) {
  return M_PI / std::sqrt(kn / m_eff * (1.0 - zeta * zeta));
}

double normal_stiffness_for_collision_time(double t_c, double m_eff, double zeta) {
  const double phase = M_PI - 2.0 * std::atan(x_of_zeta(zeta));
  return m_eff * phase * phase / (t_c * t_c * (1.0 - zeta * zeta));
}

ContactLaw make_contact_law(const ContactTargets& t) {
  contact_target_parameters().check(t);
  ContactLaw law;
  law.kn = t.normal_stiffness;
  law.kt = t.tangential_ratio * t.normal_stiffness;
  law.mu = t.friction;
  law.zeta = t.damping == DampingCalibration::exact_no_tension ? damping_ratio_no_tension(t.restitution)
                                                                : damping_ratio_tensile(t.restitution);
  law.coulomb_on_total = t.coulomb_normal == CoulombNormal::total;
  return law;
}

CollisionFigures collision_figures(const ContactLaw& law, double m_eff) {
  return {collision_time_no_tension(law.kn, m_eff, law.zeta), restitution_no_tension(law.zeta),
          2.0 * law.zeta * std::sqrt(law.kn * m_eff)};
}

double stable_time_step(const ContactLaw& law, double m_min, double r_min, GrainShape shape) {
  const double inertia = grain_inertia(m_min, 2.0 * r_min, shape);
  const double omega_n2 = 2.0 * law.kn / m_min;
  const double omega_t2 = law.kt * (2.0 / m_min + 2.0 * r_min * r_min / inertia);
  const double omega_max = std::sqrt(std::max(omega_n2, omega_t2));
  constexpr double contacts_per_grain = 4.0;
  return 2.0 / (std::sqrt(contacts_per_grain) * omega_max);
}

void check_time_step(double dt, const ContactLaw& law, double m_min, double r_min, GrainShape shape) {
  const double dt_max = stable_time_step(law, m_min, r_min, shape);
  require(dt > 0.0 && dt <= dt_max,
          fmt::format("key 'dem.time_step_s' = {:.4g} s must be in (0, {:.4g}] s: the velocity-Verlet stability limit "
                      "2/(2 omega_max) for the smallest grains (mass {:.4g} kg, kn = {:.4g} N/m, kt = {:.4g} N/m)",
                      dt, dt_max, m_min, law.kn, law.kt));
}

}  // namespace wallforce::dem
