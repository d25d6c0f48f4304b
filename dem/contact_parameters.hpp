#pragma once
// Contact parameters of the linear spring-dashpot law, derived from physical targets.
//
// Equations (two grains of effective mass m_eff = m_i m_j / (m_i + m_j), m_eff = m_i against a fixed
// grain or a wall):
//   omega0^2 = kn / m_eff,  Cn = 2 zeta sqrt(kn m_eff),  omega = omega0 sqrt(1 - zeta^2),  x = zeta / sqrt(1 - zeta^2)
//   tensile law (force may pull):      e = exp(-x pi),                 t_c = pi / omega
//   no-tension law (force >= 0, ours): e = exp(-x (pi - 2 atan x)),    t_c = (pi - 2 atan x) / omega
// The no-tension values follow from delta(t) = (v0/omega) e^{-beta t} sin(omega t): the force
// kn delta + Cn delta' vanishes at omega t = pi - 2 atan x, earlier than delta = 0, and the exit speed there
// is v0 e^{-beta t} (Schwager & Poeschel, Phys. Rev. E 78, 051304 (2008), Eqs. 12-13 and 19).
// zeta depends only on e, so every pair, whatever its masses, has the same restitution.
//
// Stability of velocity Verlet (documented in docs/dem.md): a single undamped mode is stable for
// omega dt < 2. The stiffest single-contact mode is the larger of the normal mode of the two smallest grains,
// omega_n^2 = 2 kn / m_min, and their coupled tangential-rotational mode,
// omega_t^2 = kt (2/m_min + 2 R_min^2/I_min); a grain held by z = 4 contacts (dense 2D packing) raises the top
// frequency by up to sqrt(z) (Gershgorin bound on the stiffness matrix). Hence dt_max = 2 / (sqrt(4) omega_max).
#include <string>

#include "core/parameter_table.hpp"
#include "dem/grain_shape.hpp"

namespace wallforce::dem {

/// How the damping ratio zeta is set from the target restitution.
enum class DampingCalibration {
  exact_no_tension,  // zeta solves e_no_tension(zeta) = e: an isolated collision returns exactly e (default)
  tensile_formula,   // classic zeta = -ln e / sqrt(pi^2 + ln^2 e) (exact only if the force could pull)
};

/// Which normal force caps the tangential force at mu N.
enum class CoulombNormal {
  elastic,  // mu N_e = mu kn delta, the elastic part only (the paper; default)
  total,    // mu N, N = max(0, kn delta + Cn delta') with the dashpot (LAMMPS's pair gran and granular styles)
};

/// Contact targets as a physicist states them. Units SI.
struct ContactTargets {
  double normal_stiffness = 1e4;      // kn [N/m], > 0 (disks: N/m per metre of thickness)
  double tangential_ratio = 0.5;      // kt / kn [-], >= 0
  double restitution = 0.5;           // e [-], in (0, 1] (exact_no_tension: in (exp(-2), 1])
  double friction = 0.5;              // mu [-], >= 0
  DampingCalibration damping = DampingCalibration::exact_no_tension;
  CoulombNormal coulomb_normal = CoulombNormal::elastic;
};

/// The derived law constants used in the hot loop.
struct ContactLaw {
  double kn = 0.0;    // N/m
  double kt = 0.0;    // N/m
  double mu = 0.0;    // Coulomb coefficient on the elastic normal force (on the total one with coulomb_on_total)
  double zeta = 0.0;  // damping ratio; Cn = 2 zeta sqrt(kn m_eff) per pair
  bool coulomb_on_total = false;  // CoulombNormal::total
};

/// Binary-collision figures of one pair.
struct CollisionFigures {
  double collision_time = 0.0;   // s, duration of a contact with non-negative force
  double restitution = 0.0;      // normal restitution of that contact
  double damping = 0.0;          // Cn [N s/m]
};

double damping_ratio_tensile(double e);
double restitution_tensile(double zeta);
double restitution_no_tension(double zeta);
/// Inverse of restitution_no_tension; e in (exp(-2), 1].
double damping_ratio_no_tension(double e);
double collision_time_no_tension(double kn, double m_eff, double zeta);
double collision_time_tensile(double kn, double m_eff, double zeta);

/// Validates the targets (std::invalid_argument naming the parameter and its range) and derives the law.
/// The scene keys of ContactTargets (material.kn_N_m, ..., dem.damping, dem.coulomb_normal).
const ParameterTable<ContactTargets>& contact_target_parameters();

ContactLaw make_contact_law(const ContactTargets& targets);

/// kn that gives the collision time t_c (no-tension law) to a pair of effective mass m_eff.
double normal_stiffness_for_collision_time(double t_c, double m_eff, double zeta);

CollisionFigures collision_figures(const ContactLaw& law, double m_eff);

/// Velocity-Verlet stability limit (header) for grains of smallest mass m_min and radius r_min.
double stable_time_step(const ContactLaw& law, double m_min, double r_min, GrainShape shape);

/// Throws std::invalid_argument with the limit in the message when dt is not in (0, dt_max].
void check_time_step(double dt, const ContactLaw& law, double m_min, double r_min, GrainShape shape);

}  // namespace wallforce::dem
