#pragma once
// The wall scene: a dense flow down a rough incline overflowing a wall of height H normal to the bed
// (Faug, Beguin, Chanut, PRE 80, 021305 (2009), Sec. II B 2, Figs. 3, 4, 6, 7), fed one of two ways
// (WallFeed): a minimal domain fed by a periodic control-flow cell (default, below), or the paper's own
// geometry, a reservoir feeding a long channel (further below, "Reservoir feed").
//
// Domain (x along the bed, z normal to it; engine coordinates, docs/dem_wall.md has the sketch):
//   [X0, X_in)      the inflow cell: ghosts of a periodic steady chute cell (the control flow itself) of
//                   length L_p, run alongside in its own periodic engine. Ghosts are prescribed-motion grains
//                   (inv_mass = 0) that follow the periodic grains step by step; channel grains feel them,
//                   they do not feel the channel (one-way, as MercuryDPM's ChuteWithPeriodicInflow). A periodic
//                   grain leaving its cell at x = L_p keeps its ghost going on into the channel until the
//                   next exchange, where it becomes a free grain of the channel (grain in) and the ghost
//                   restarts at the cell's upstream end. A periodic grain that steps back across x = 0 moves
//                   its ghost upstream of the cell (never jumps onto channel grains) until it crosses again.
//   [X_in, X_wall)  the channel upstream of the wall: L_u = factor H / tan(theta - theta_min) + margin
//                   (first estimate of the influence zone, Sec. IV B), clamped to [min, max].
//   X_wall          the wall, a segment from the bed to z_base + H (segment_wall.hpp), H = h1 by default.
//   (X_wall, X_out] a short bed downstream; grains beyond X_out (or fallen below the bed) are removed.
// The rough base (fixed grains) runs from X0 to X_out: the periodic cell's own base row, tiled. Mass accounting: initial + in = out + held, checked at every exchange (in-run invariant).
//
// Run: (1) control: the periodic cell runs as a ChuteRunner to its steady state and averages: u1, h1, phi1,
// I, Fr of the incoming flow (section S1 without obstacle). (2) wall: the channel starts filled with tiled
// copies of the cell (grains cut by the wall left out) and runs until the window means of Fn and of the
// held grain count pass steady_state.hpp's test (both; the count with a fifth of the tolerance), or max_transient; then averages over averaging_time.
//
// Reservoir feed (the paper's geometry (a), Sec. II B): x from the reservoir's back wall (a plane wall):
//   [X0, X_gate)    the reservoir, L_r = 150 d long, kept filled to fill_over_d by rows of fresh grains
//                   dropped in at its top whenever its grain count falls a row below the initial fill ("the
//                   channel was constantly fed by releasing grains into the reservoir"); a gate (segment wall)
//                   at X_gate from z_base + H_r (aperture H_r = 35 d) upwards.
//   [X_gate, X_end] the channel, L_c = 1700 d, bed of fixed grains throughout; grains beyond X_end removed.
//   X_wall          the wall at 900 d from the gate. S1 is the section there.
// Run: (1) control: no wall yet; the flow fills the channel and, once the flux h u through S1 and the held
// grain count pass the steady test in windows of chute.steady_window (or after control_max_transient), S1's u1, h1, phi1, I are block averaged
// over control_averaging_time from a window section_width_over_d wide (the chute's own frame measures):
// the incoming flow "without obstacle" of the paper, measured where the wall will stand. (2) wall: the wall
// (H = h1 by default) is inserted, grains it cuts are removed (counted out), and the run goes on exactly as
// the minimal domain's wall phase. Fields span [X_gate, X_wall + downstream_over_d d].
//
// Measurements: Fn, Ft (force of the grains on the wall per unit width, the sum of per-contact forces,
// Eq. 7) as interval means from the wall impulse; per-contact f_max / Fn(t); time-averaged fields on an x-z
// grid (volume fraction, velocity) giving the dead zone (|<v>| < v_t = 0.05 u_bar), the free surface and
// the flow over the wall; basal tau/sigma from the forces on the base grains binned along x (definitions in
// docs/dem_wall.md: L from the columns with a dead cell, tan alpha_zm = h_dz(wall) / L, mu_zm = P_mu(-L/3)).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/block_average.hpp"
#include "dem/chute_scene.hpp"
#include "dem/dem_engine.hpp"

namespace wallforce::dem {

enum class WallFeed { periodic_cell, reservoir };

/// The paper's geometry (a): defaults are the paper's (Sec. II B).
struct ReservoirFeedConfig {
  double length_over_d = 150.0;            // L_r / d, >= 10
  double aperture_over_d = 35.0;           // H_r / d, >= 2
  double fill_over_d = 70.0;               // reservoir fill height / d, > aperture_over_d
  double channel_over_d = 1700.0;          // L_c / d from the gate, > wall_at_over_d + downstream_over_d
  double wall_at_over_d = 900.0;           // wall position from the gate / d, >= 50
  double section_width_over_d = 20.0;      // S1 measuring window / d, >= 4
  double control_max_transient = 10.0;     // s, >= 0: control phase gives up waiting for steady state
  double control_averaging_time = 0.5;     // s, >= sample_interval: S1 averages
};

/// Every key of the wall scene beyond the control flow's (ChuteConfig), with unit, default and range.
/// With the reservoir feed, `control` gives the material, contact law, dt, slope, seed, skin, threads and
/// blocks; its cell length, depth and windows are not used.
struct WallConfig {
  WallFeed feed = WallFeed::periodic_cell;
  ReservoirFeedConfig reservoir;
  ChuteConfig control;                  // the periodic inflow cell: material, contact, dt, slope, L_p, depth
  double wall_height_over_d = 0.0;      // H/d, >= 0; 0: H = h1 of the control flow (paper)
  double theta_min_deg = 14.0;          // deg, (0, slope): angle of the dead zone with the horizontal
  double upstream_factor = 1.5;         // L_u = factor H / tan(theta - theta_min) + margin, >= 1
  double upstream_margin_over_d = 20.0; // >= 0
  double upstream_min_over_d = 30.0;    // >= 5
  double upstream_max_over_d = 300.0;   // >= upstream_min_over_d
  double downstream_over_d = 10.0;      // bed beyond the wall, >= 2
  double exchange_interval = 2e-4;      // s, inflow hand-over and outflow removal, >= time_step
  double force_interval = 2e-4;         // s, wall force record, >= time_step
  double sample_interval = 0.005;       // s, field sample, >= force_interval
  double steady_window = 0.1;           // s, >= sample_interval
  double steady_tolerance = 0.05;       // > 0, relative drift allowed (steady_state.hpp)
  double max_transient = 3.0;           // s, >= 0
  double averaging_time = 1.0;          // s, >= sample_interval
  std::uint64_t blocks = 10;            // >= 2
  double dead_velocity_ratio = 0.05;    // v_t / u_bar, (0, 1)
  double cell_over_d = 1.0;             // field grid cell / d, > 0
  double basal_bin_over_d = 2.0;        // basal friction bin / d, > 0
  int friction_fit_degree = 3;          // polynomial P_mu, [0, 6]
};

/// The scene keys of ReservoirFeedConfig (wall_reservoir.*) and of WallConfig (wall_dem.*, the reservoir's and
/// the control cell's, chute_parameters()); defined in wall_parameters.cpp.
const ParameterTable<ReservoirFeedConfig>& reservoir_feed_parameters();
const ParameterTable<WallConfig>& wall_parameters();

enum class WallPhase { control, transient, averaging, finished };

/// Lengths of the domain, in engine coordinates (m).
struct WallGeometry {
  double x0 = 0.0, x_inlet = 0.0, x_wall = 0.0, x_outlet = 0.0;
  double x_end = 0.0;             // grains beyond are removed (x_outlet for the periodic cell feed)
  double x_gate = 0.0;            // reservoir feed: the gate (= x_inlet); 0 otherwise
  double cell_length = 0.0;       // L_p
  double wall_height = 0.0;       // H
  double z_base = 0.0;            // bed level (tops of base grains)
  double upstream_estimate = 0.0; // H / tan(theta - theta_min)
  double thickness = 0.0;         // out-of-plane thickness (d for spheres)
  std::uint64_t reservoir_target = 0;  // reservoir feed: grains kept in the reservoir (the initial fill)
  std::uint64_t base_grains = 0, ghost_grains = 0;  // channel indices [0, base) base, [base, base+ghost) ghosts
  std::uint64_t inflow_base_grains = 0;              // periodic cell: base grains first
  bool operator==(const WallGeometry&) const = default;
};

/// The incoming flow (control flow) at S1, from the periodic cell's own averages.
struct IncomingFlow {
  bool steady_reached = false;
  double u1 = 0.0, u1_se = 0.0;    // m/s
  double h1 = 0.0, h1_se = 0.0;    // m
  double phi1 = 0.0, phi1_se = 0.0;
  double inertial_number = 0.0, inertial_number_se = 0.0;
  double averaging_time = 0.0;     // s
  bool operator==(const IncomingFlow&) const = default;
};

struct WallSeries {
  std::vector<double> time;          // s, end of each force interval
  std::vector<double> normal;        // Fn [N/m], mean over the interval
  std::vector<double> tangential;    // Ft [N/m], mean over the interval, + away from the bed
  std::vector<double> max_ratio;     // f_max / Fn(t) at the record instant (0 if Fn(t) <= 0)
  std::vector<double> contacts;      // wall contacts at the record instant
  bool operator==(const WallSeries&) const = default;
};

struct WallSamples {
  std::vector<double> time;          // s
  std::vector<double> held;          // free grains in the channel
  std::vector<double> kinetic_energy;  // J per held grain
  bool operator==(const WallSamples&) const = default;
};

/// Time sums on the x-z grid and along the base (averaging phase).
struct WallFieldSums {
  std::uint64_t samples = 0;
  std::size_t nx = 0, nz = 0;
  std::vector<double> area, mass, mom_x, mom_z;  // per cell, row-major [iz * nx + ix]
  std::size_t basal_bins = 0;
  std::vector<double> basal_fx, basal_fz;        // force of the flow on the base, per bin
  bool operator==(const WallFieldSums&) const = default;
};

struct WallProgress {
  WallPhase phase = WallPhase::control;
  IncomingFlow incoming;
  std::vector<std::int8_t> crossed;        // per periodic flowing grain: net wraps of its ghost since the last
                                           // hand-over, +1 past the inlet, -1 back upstream of the cell
  std::uint64_t initial_grains = 0, grains_in = 0, grains_out = 0;
  Eigen::Vector2d impulse_at_last_record = Eigen::Vector2d::Zero();
  std::vector<double> window_force, window_held;  // steady-test window means
  double window_force_sum = 0.0, window_held_sum = 0.0;
  std::uint64_t window_records = 0, window_samples = 0;
  bool steady_reached = false;
  double wall_start_time = 0.0;            // s, channel time when the wall phase began (reservoir: its insertion)
  double steady_time = 0.0;                // s, channel time at the end of the transient
  std::uint64_t averaging_first_record = 0;
  WallSeries series;
  WallSamples samples;
  WallFieldSums fields;
  // Reservoir feed, control phase: S1 frame measures (time, kinetic energy, u, h, phi, basal stresses).
  ChuteProgress section;
  std::uint64_t rng_state = 0;             // sizes of the grains dropped into the reservoir
  bool operator==(const WallProgress&) const = default;
};

/// Everything a bitwise restart of the wall phase needs (the control phase restarts from a ChuteCheckpoint).
struct WallCheckpoint {
  WallConfig config;
  WallGeometry geometry;
  DemState inflow;   // the periodic cell (empty with the reservoir feed)
  DemState channel;
  WallProgress progress;
};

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

struct WallResult {
  bool finished = false;
  IncomingFlow incoming;
  double theta_deg = 0.0;
  double wall_height = 0.0;                 // H [m]
  double channel_upstream = 0.0;            // L_u [m]
  double upstream_estimate = 0.0;           // H / tan(theta - theta_min) [m]
  bool steady_reached = false;
  double steady_time = 0.0, averaging_time = 0.0;  // s
  MeanWithError normal_force, tangential_force;   // N/m
  double normal_force_ci = 0.0, tangential_force_ci = 0.0;  // half-width of the 95 % CI
  double max_ratio_mean = 0.0, max_ratio_std = 0.0, max_ratio_median = 0.0, max_ratio_p95 = 0.0;
  double dead_zone_length = 0.0;            // L [m]
  double dead_zone_area = 0.0;              // m^2
  double dead_zone_height = 0.0;            // m, dead height in the column at the wall
  double alpha_zm_area_deg = 0.0;           // angle of the triangle of length L and the dead zone's area
  double alpha_zm_deg = 0.0, alpha_sl_deg = 0.0, alpha_deg = 0.0;
  double h2 = 0.0;                          // m
  double mu_zm = 0.0;
  bool influence_reached_inlet = false;
  std::uint64_t initial_grains = 0, grains_in = 0, grains_out = 0, grains_held = 0;
  std::uint64_t inflow_grains = 0, base_grains = 0;
  double collision_time_over_dt = 0.0;
  WallFields fields;
  WallSeries series;
  WallSamples samples;
  double particle_steps_per_second = 0.0;
};

using WallProgressCallback = std::function<void(double fraction_done, double particle_steps_per_second)>;

/// Throws std::invalid_argument naming the first key out of range (control keys: chute_validate).
void wall_validate(const WallConfig& config);

/// The channel engine's setup (non-periodic: a periodic length beyond twice the domain).
DemSetup wall_channel_setup(const WallConfig& config, const WallGeometry& geometry);

/// 95 % two-sided Student quantile t_{0.975, nu} (nu >= 1).
double student_t_975(std::size_t nu);

class WallRunner {
 public:
  /// Starts afresh (control phase).
  explicit WallRunner(const WallConfig& config);
  /// Resumes the control phase.
  WallRunner(const WallConfig& config, ChuteCheckpoint control);
  /// Resumes the wall phase.
  explicit WallRunner(WallCheckpoint checkpoint);

  WallPhase phase() const { return progress_.phase; }
  bool finished() const { return progress_.phase == WallPhase::finished; }
  /// Advances until finished or about max_steps more steps (0: no limit).
  void run(std::uint64_t max_steps = 0, const WallProgressCallback& callback = {});
  /// Valid in the control phase.
  ChuteCheckpoint control_checkpoint() const;
  /// Valid after the control phase, and throughout with the reservoir feed.
  WallCheckpoint checkpoint() const;
  /// Whether the control phase runs in a periodic cell (checkpointed as a chute: control_checkpoint()).
  bool control_in_cell() const { return control_.has_value(); }
  WallResult result() const;
  const DemEngine* channel() const { return channel_ ? &*channel_ : nullptr; }
  const WallGeometry& geometry() const { return geometry_; }
  std::size_t grains_held() const;

 private:
  void set_step_counts();
  void start_wall_phase();
  void build_reservoir();
  void insert_wall();
  /// One wall-phase step, or without a periodic inflow up to `at_most` steps to the next event; returns how many.
  std::uint64_t step_wall(std::uint64_t at_most);
  void exchange();
  void refill_reservoir(DemState& state, bool& changed);
  void sample_section();
  void record_force();
  void sample();
  WallConfig config_;
  std::optional<ChuteRunner> control_;
  std::optional<DemEngine> inflow_, channel_;
  WallGeometry geometry_;
  WallProgress progress_;
  std::uint64_t steps_per_exchange_ = 1, steps_per_record_ = 1, steps_per_sample_ = 1;
  double speed_ = 0.0;
};

}  // namespace wallforce::dem
