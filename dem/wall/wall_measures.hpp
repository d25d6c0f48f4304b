#pragma once
// The wall scene's measures, each a plain function of what the runner recorded (wall_records.hpp):
// Fn, Ft (force of the grains on the wall per unit width, the sum of per-contact forces,
// Eq. 7) as interval means from the wall impulse; per-contact f_max / Fn(t); time-averaged fields on an x-z
// grid (volume fraction, velocity) giving the dead zone (|<v>| < v_t = 0.05 u_bar), the free surface and
// the flow over the wall; basal tau/sigma from the forces on the base grains binned along x (definitions in
// docs/dem_wall.md: L from the columns with a dead cell, tan alpha_zm = h_dz(wall) / L, mu_zm = P_mu(-L/3)).
// Positions are relative to the wall foot (x < 0 upstream) and the bed (z above z_base); the field grid
// and the basal bins start a whole number of cells (bins) upstream of the wall, so the wall is a boundary.
#include <cstddef>
#include <vector>

#include "core/block_average.hpp"
#include "dem/grid_fields.hpp"
#include "dem/wall/wall_records.hpp"

namespace wallforce::dem {

struct WallFields {
  std::size_t nx = 0, nz = 0;
  double cell = 0.0;                       // m
  std::vector<double> x;                   // m, cell centres relative to the wall (negative upstream)
  std::vector<double> z;                   // m, cell centres above the bed
  std::vector<double> phi_2d, velocity_x, velocity_z;  // row-major [iz * nx + ix]
  std::vector<double> dead;                // 1 in the dead zone
  std::vector<double> surface_height;      // per column, m above the bed (0 if empty)
  std::vector<double> dead_height;         // per column, m above the bed
  std::vector<double> basal_x, basal_friction, basal_normal_stress, basal_shear_stress;  // per bin
  std::vector<double> friction_fit;        // P_mu coefficients, lowest power first, in xi = x / L
};

/// Fn and Ft over the averaging phase (records from first_record on), block averaged with a 95 % Student
/// interval, and the statistics of f_max / Fn(t) over the records with a wall contact.
struct ForceStatistics {
  MeanWithError normal, tangential;          // N/m
  double normal_ci = 0.0, tangential_ci = 0.0;  // half-width of the 95 % CI
  double max_ratio_mean = 0.0, max_ratio_std = 0.0, max_ratio_median = 0.0, max_ratio_p95 = 0.0;
};
ForceStatistics force_statistics(const WallSeries& series, std::size_t first_record, std::size_t blocks);

/// Adds one sample of the grains [first, size) to the cells of `sums` (area, mass, momentum; cells of `cell`
/// with their first column at x_grid, rows from z = 0); grains outside the grid are left out.
void add_grain_fields(WallFieldSums& sums, const Grains& grains, std::size_t first, double x_grid, double cell);

/// Time averages of the grid sums: phi_2D, the mass-weighted velocity, each column's free-surface height
/// (flow_depth's), and the cell centres. Leaves the dead zone and the basal fields empty.
WallFields average_fields(const WallFieldSums& sums, double cell, std::size_t columns_upstream, double z_base);

struct DeadZone {
  std::vector<double> dead;         // per cell, 1 in the dead zone
  std::vector<double> dead_height;  // per column, m above the bed
  std::size_t columns = 0;          // columns upstream of the wall it spans
  double length = 0.0;              // L [m]
  double area = 0.0;                // m^2
  double height = 0.0;              // h_dz, dead height at the wall [m]
  double alpha_zm_deg = 0.0;        // tan alpha_zm = h_dz / L (Fig. 5)
  double alpha_zm_area_deg = 0.0;   // the triangle of length L and the dead zone's area
};
/// The dead zone of averaged fields: occupied cells slower than dead_velocity (v_t).
DeadZone measure_dead_zone(const WallFields& fields, double dead_velocity, std::size_t columns_upstream, double z_base);

struct FreeSurface {
  double alpha_sl_deg = 0.0;  // angle of the free surface over the influence zone
  double h2 = 0.0;            // m, flow depth over the wall
  double alpha_deg = 0.0;     // direction of the mean momentum over the wall
};
/// The free surface over the influence zone (the dead zone's columns, at least 3) and the flow over the
/// wall (momentum above the wall's top in the two columns next to it).
FreeSurface measure_free_surface(const WallFields& fields, const WallFieldSums& sums, std::size_t columns_upstream,
                                 std::size_t dead_columns, double wall_height);

struct BasalFriction {
  std::vector<double> x, friction, normal_stress, shear_stress;  // per bin
  std::vector<double> fit;  // P_mu coefficients, lowest power first, in xi = x / L
  double mu_zm = 0.0;       // P_mu(-1/3): mu at x = -L/3
};
/// tau / sigma on the base from the force sums per bin (bin width `bin`, out-of-plane `thickness`), its
/// least-squares polynomial of degree `degree` over the dead zone [-L, 0) in xi = x / L, and mu_zm.
BasalFriction measure_basal_friction(const WallFieldSums& sums, double bin, std::size_t bins_upstream, double thickness,
                                     double dead_zone_length, int degree);

/// Mean free-surface height 10 d to 20 d downstream of the inlet (channel_upstream from the wall); 0 if no
/// column lies there. The inflow pins h1 at the inlet itself, so the obstacle's reach shows further in.
double surface_height_near_inlet(const WallFields& fields, std::size_t columns_upstream, double channel_upstream,
                                 double d);

/// Each column's free-surface height above the bed from the grid's phi_2D (flow_depth's definition).
std::vector<double> column_surface_heights(const GridFields& fields, const FieldGrid& grid, double z_base);

/// How close to the undisturbed surface a column must come to lie outside the influence zone (2 %), and how
/// little a uniform stretch may change across its window: one tolerance for both tests.
inline constexpr double kUndisturbedTolerance = 0.02;

/// The depth of a uniform flow the channel carries upstream of the obstacle's reach, over the columns
/// [first, first + count): their mean surface, when a straight line fitted to them changes by less than
/// `flat_tolerance` of that mean over the window; 0 when it does not (the raised surface reaches into the
/// window, or the flow there still adjusts) or when the channel has fewer columns. Near theta_min the open
/// channel's subcritical flow (Fr ~ 0.3) settles at its own normal depth for the flux the periodic cell feeds
/// it, which need not be the 40 d cell's: then this depth, not the control h1, is the undisturbed one.
double channel_uniform_depth(const std::vector<double>& surface, std::size_t first, std::size_t count,
                             double flat_tolerance);

/// The influence zone (the paper's, Sec. IV B: where the obstacle raises the free surface): from the wall
/// upstream, the first column where the surface, in a running mean over 9 columns, is back within 2 % of the
/// wall-free surface there (the same running mean of `wall_free`, per column; empty: a uniform flow at depth
/// `h1`, the undisturbed one). S1 of the measured budget is the grid line `margin_columns` further upstream, in undisturbed
/// flow; if that would come within `inlet_columns` of the inlet (column 0), the influence reached the inlet
/// and S1 stays at that distance from it.
struct InfluenceZone {
  double length = 0.0;          // L_infl [m], wall to the first undisturbed column's downstream edge
  std::size_t line_in = 0;      // grid line of S1
  bool inlet_reached = false;
};
InfluenceZone measure_influence_zone(const std::vector<double>& surface, std::size_t columns_upstream, double cell,
                                     double h1, std::size_t margin_columns, std::size_t inlet_columns,
                                     const std::vector<double>& wall_free = {});

/// The flow reaching the wall, measured in the channel over the columns [col_begin, col_end): depth (mean
/// surface), mass flux per unit width int rho v_x dz, and u = flux / int rho dz.
struct ChannelFlow {
  double h = 0.0, mass_flux = 0.0, u = 0.0;  // m, kg/(m s), m/s
};
ChannelFlow measure_channel_flow(const GridFieldSums& sums, const FieldGrid& grid, const std::vector<double>& surface,
                                 std::size_t col_begin, std::size_t col_end);

/// The load-weighted basal friction over the columns [col_begin, col_end): -int base_fx / int base_fz (the
/// base's resistance over its normal load), 0 without load.
double load_weighted_friction(const GridFieldSums& sums, std::size_t col_begin, std::size_t col_end);

/// Mean and 95 % Student half-width of per-block values (B - 1 degrees of freedom; 0 width below 2 blocks).
struct BlockInterval {
  double mean = 0.0, ci = 0.0;
};
BlockInterval block_interval(const std::vector<double>& per_block);

}  // namespace wallforce::dem
