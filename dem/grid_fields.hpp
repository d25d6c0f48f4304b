#pragma once
// Coarse-grained fields on an x-z grid of square cells, for flows that are not uniform along x (the wall
// scene). The kernels are the chute profiles' (coarse_graining.hpp): a grain lies in the column of its centre
// and is spread over the rows by the exact area of its disk in each; a contact's branch is split over the cells
// it crosses by length. Per cell, summed over samples (divide by the samples for means):
//   area, mass, mom_x, mom_z          sum of w A, w m, w m v_x, w m v_z (w: the grain's fraction in the cell)
//   mvv_xx, mvv_zz, mvv_xz            sum of w m v_a v_b (momentum flux; minus rho u_a u_b: kinetic stress)
//   fr_xx, fr_zz, fr_xz               sum over contacts of f F_a r_b (F on the second grain, r = second - first,
//                                     f the branch's fraction in the cell): minus the contact stress times V
// and across each vertical grid line x_j (j = 0..nx), per row of the crossing point:
//   line_fx, line_fz                  the force the material upstream of x_j exerts on the material downstream
//                                     through the contacts whose branch crosses it (the method of planes:
//                                     Todd, Evans & Daivis, Phys. Rev. E 52, 1627 (1995)); line_fx = the
//                                     integral of the compressive normal stress P_xx over the line
// and per column, from the contacts of free grains with the base (fixed grains), at the free grain's column:
//   base_fx, base_fz                  the force of the base on the flow (base_fx < 0 resists a downslope flow)
//   bed_fx, bed_fz                    the same at many more instants, by the base grain's column
// A control volume made of whole columns, the grains with their centre in it, then balances exactly at each
// sampled instant: its momentum changes by the forces across its two lines, the base's, gravity's, any wall's
// and the momentum the grains crossing its lines carry (the latter estimated from mvv_xx next to the line).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/coarse_graining.hpp"
#include "dem/dem_engine.hpp"
#include "dem/grains.hpp"
#include "dem/neighbor_list.hpp"

namespace wallforce::dem {

struct FieldGrid {
  Bins x, z;                // m; x.width == z.width (square cells)
  double thickness = 0.0;   // m, out-of-plane thickness (stresses, forces per unit width)
  std::size_t cells() const { return x.count * z.count; }
  bool operator==(const FieldGrid&) const = default;
};

/// Time sums over the samples of one stretch of time (a block of the averaging).
struct GridFieldSums {
  std::uint64_t samples = 0;
  double first_time = 0.0, last_time = 0.0;  // s, of the first and last sample
  std::vector<double> area, mass, mom_x, mom_z, mvv_xx, mvv_zz, mvv_xz, fr_xx, fr_zz, fr_xz;  // [iz * nx + ix]
  std::vector<double> line_fx, line_fz;                   // [iz * (nx + 1) + j]
  std::vector<double> base_fx, base_fz;                   // [ix]
  std::vector<double> column_px_first, column_px_last;    // [ix], sum of m v_x at the first and last sample
  // The base's force on the flow summed over `bed_records` instants far denser than the samples (the scene's
  // force records: grid_add_bed_forces), by the base grain's column: the budget's basal term, whose
  // instantaneous fluctuations would otherwise dominate its interval.
  std::uint64_t bed_records = 0;
  std::vector<double> bed_fx, bed_fz;                     // [ix]
  double wall_fx = 0.0;  // sum over samples of the x force of a wall on the grains (the scene adds it)
  void resize(const FieldGrid& grid);
  bool operator==(const GridFieldSums&) const = default;
};

/// Adds one sample of the free grains [first_free, N) (grains below it are fixed base grains or prescribed ones;
/// contacts with grains below `base_end` count as the base's). `pairs` are the forces of the current step.
void grid_accumulate(GridFieldSums& sums, const FieldGrid& grid, const Grains& grains, std::size_t base_end,
                     std::size_t first_free, const NeighborList& neighbors, const PairForces& pairs, double time);

/// Adds the base's force on the flow at one instant: minus the force on each base grain [0, base_end), in
/// the column of its centre.
void grid_add_bed_forces(GridFieldSums& sums, const FieldGrid& grid, const Grains& grains, std::size_t base_end);

/// Means over samples (the sums of several blocks added first, if wanted), per unit volume or width.
struct GridFields {
  std::vector<double> phi_2d;                                   // 1
  std::vector<double> density;                                  // kg/m^3, mass / (cell area * thickness)
  std::vector<double> velocity_x, velocity_z;                   // m/s, mass-weighted
  std::vector<double> sigma_xx, sigma_zz, tau_xz;               // Pa, compressive positive, contact + kinetic
  std::vector<double> momentum_flux_xx, momentum_flux_xz;       // Pa, <rho v_x v_x>, <rho v_x v_z> (with fluctuations)
};
GridFields grid_means(const GridFieldSums& sums, const FieldGrid& grid);

/// The sums of several blocks as one (first and last times, snapshots from the first and the last block).
GridFieldSums grid_sum(const std::vector<GridFieldSums>& blocks);

}  // namespace wallforce::dem
