#pragma once
// The measured x-momentum budget of a control volume of the wall scene (issue 15), term by term, from the
// coarse-grained sums of grid_fields.hpp. The control volume is the material between two vertical grid lines:
// S1 (line_in) upstream and S2 (line_out, the wall's line) with the wall below z_top = its top and the free
// flow above; its grains are those with their centre between the lines. Its steady balance along the slope
// (the integral form of the momentum equation the paper's Eqs. 9-16 write for a model of it):
//   Fn = (flux_in + stress_in) - (flux_out + stress_out) + weight + basal_shear - momentum_change
// with, per unit width (N/m):
//   flux_*     the momentum flux through the line, the integral of <rho v_x v_x> over its height (the grains'
//              m v_x^2 in the columns on either side, per unit length: the flux of grains crossing it)
//   stress_*   the force across the line by the contacts crossing it (the integral of P_xx, compressive positive)
//   weight     g sin(theta) times the mass between the lines
//   basal_shear the force of the base on that mass along x (negative: it resists), from the dense bed records
//              where the sums have them (by the base grain's column), else from the samples' contacts
//   momentum_change  d/dt of the mass's x momentum over the sampled time (0 in a steady state)
// and Fn the force of the grains on the wall. Beside them: the bed-normal load (base force along z) against
// g cos(theta) times the mass, and at each line k = int P_xx dz / int P_zz dz and beta = <u^2>/u_bar^2 (the
// depth-averaged momentum-flux factor: int rho <v_x^2> dz int rho dz / (int rho v_x dz)^2).
#include <cstddef>

#include "dem/grid_fields.hpp"

namespace wallforce::dem {

struct MomentumBudget {
  double flux_in = 0.0, stress_in = 0.0, flux_out = 0.0, stress_out = 0.0;  // N/m
  double weight = 0.0, basal_shear = 0.0, momentum_change = 0.0;           // N/m
  double bed_normal_load = 0.0, weight_normal = 0.0;                      // N/m
  double mass = 0.0;                                                       // kg/m between the lines
  double wall_force = 0.0;          // N/m: Fn as the budget gives it (the sum above)
  double wall_force_sampled = 0.0;  // N/m: the wall's force from the grains between the lines at the same samples
  double basal_shear_sampled = 0.0; // N/m: the base's force on them from the samples' contacts (by their column)
  double k_in = 0.0, beta_in = 0.0, k_out = 0.0, beta_out = 0.0;
};

/// The budget between lines line_in < line_out of `grid` (indices 0..nx) from the sums of one or more blocks;
/// at S2 only the rows whose centre lies above z_top count for the flux and for k, beta (the wall is below).
MomentumBudget momentum_budget(const GridFieldSums& sums, const FieldGrid& grid, std::size_t line_in,
                               std::size_t line_out, double z_top, double gravity, double theta);

/// The budget averaged over every S1 on lines [first_in, last_in] (same S2): each is a whole balance of its
/// own control volume, and their mean has less of the noise of a single section's few crossing contacts.
MomentumBudget momentum_budget_over_lines(const GridFieldSums& sums, const FieldGrid& grid, std::size_t first_in,
                                          std::size_t last_in, std::size_t line_out, double z_top, double gravity,
                                          double theta);

}  // namespace wallforce::dem
