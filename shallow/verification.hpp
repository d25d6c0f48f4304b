#pragma once
// Verification cases of the shallow solver as plain data -> run -> figures, so that a scene under
// examples/ (`wallforce verify SCENE`) and the work-precision benchmark run the same thing the tests do.
// Each case runs the solver over a refinement ladder and measures it against an independent reference:
//   ritter              dam break on a dry flat frictionless bed, L1(h) against Ritter (1892)
//   stoker              dam break on a wet flat frictionless bed, unnormalised L1(h) against the exact cell
//                       averages of Stoker (1957), the case peer codes run (Clawpack's figures: docs/shallow.md)
//   mangeney            dam break on an incline with Coulomb friction, L1(h) against Mangeney et al. (2000)
//   parabolic_cap       Savage & Hutter (1989) parabolic cap sliding and spreading, L1(h)
//   uniform_flow        steady uniform mu*(I) flow (periodic): max relative drift of h and q
//   uniform_relaxation  inflow 30 % thicker than uniform: FV steady state against the CVODE profile
//   pile_at_rest        pile with faces static friction can hold: largest change of h and q (exactly 0)
//   pile_sliding        block on a slope steeper than its friction angle: plateau velocity against
//                       m t, m = g cos(theta)(tan(theta) - tan(delta))
//   bore_reflection     inflow reflected by a wall: bore depth, position and wall-face force against the
//                       Rankine-Hugoniot conditions with beta and k
//   avalanche_impact    a frictionless block released at rest on the slope slides into a reflective wall:
//                       the flow's momentum change against the impulse of the recorded wall forces plus
//                       gravity's, g sin(theta) M t; the wall-face force history is returned
//   steady_vs_fv        steady inflow over the dead-zone closure: FV steady state against the steady path
//                       (jump position where the inflow is choked, wall force)
// Formulas and their sources: reference_solutions.hpp, hydraulic_jump.hpp, the tests in tests/shallow.
#include <string>
#include <utility>
#include <vector>

#include "shallow/solver.hpp"

namespace wallforce::shallow {

enum class VerificationCase {
  ritter, stoker, mangeney, parabolic_cap, uniform_flow, uniform_relaxation, pile_at_rest, pile_sliding,
  bore_reflection, avalanche_impact, steady_vs_fv,
};

/// The names used in scenes, in enum order.
const std::vector<std::pair<const char*, VerificationCase>>& verification_case_names();

struct VerificationConfig {
  VerificationCase kind = VerificationCase::ritter;
  NumericsConfig numerics{};
  double theta = 0.0;          // rad, slope
  double delta = 0.0;          // rad, Coulomb friction angle (mangeney, parabolic_cap, piles)
  double k = 1.0;              // earth-pressure coefficient
  double beta = 1.25;          // profile factor where the reference allows it (bore, uniform, steady cases)
  double h0 = 0.0;             // m, depth scale of the case; <= 0: the case's default
  double h_right = 0.0;        // m, depth ahead of the dam (stoker); <= 0: the case's default (1 m)
  double u0 = 0.0;             // m/s, speed of the bore case's inflow; <= 0: the case's default
  double t_end = 0.0;          // s; <= 0: the case's default
  // m, the thin-front regularisations of ModelParams (film damping below h_thin, rest below h_dry);
  // < 0 (h_thin) or <= 0 (h_dry): the model's defaults. They hold back fronts spreading onto a dry bed
  // by a little per newly wetted cell, which the exact references do not have (docs/shallow.md).
  double h_thin = -1.0;
  double h_dry = 0.0;
  std::vector<std::size_t> cells{200, 400};  // refinement ladder, increasing
};

struct VerificationLevel {
  std::size_t cells = 0;
  double error = 0.0;        // the case's error measure (header)
  double cpu_seconds = 0.0;  // solver run only
  double mass_error = 0.0;   // largest in-run mass-balance defect (relative)
};

struct VerificationResult {
  std::string name;
  std::string error_measure;  // what `error` is
  std::vector<VerificationLevel> levels;
  double order = 0.0;         // log2(e_coarse / e_fine) / log2(n_fine / n_coarse) of the last two levels
  std::vector<std::pair<std::string, double>> figures;  // case-specific figures on the finest grid
  // avalanche_impact: (t in s, wall-face force per unit density in m^3/s^2) on the finest grid, about
  // 200 samples (multiply by the bulk density for N/m)
  std::vector<std::pair<double, double>> wall_force_history;
};

/// Empty, or why the case cannot be measured against its reference as configured: its exact solution's
/// waves (a fan's head, a front, a shock, a cap's edge, a bore) reach the ends of its fixed domain by
/// t_end, where the reference of an infinite domain no longer holds (issue 20: verify_mangeney at 15 s
/// passed with an L1 error of 0.10). Names the longest t_end that fits. verification_run refuses such a case.
std::string verification_domain_refusal(const VerificationConfig& config);

VerificationResult verification_run(const VerificationConfig& config);

}  // namespace wallforce::shallow
