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
// grain count pass the steady test in windows of control_steady_window (or after control_max_transient), S1's u1, h1, phi1, I are block averaged
// over control_averaging_time from a window section_width_over_d wide (the chute's own frame measures):
// the incoming flow "without obstacle" of the paper, measured where the wall will stand. (2) wall: the wall
// (H = h1 by default) is inserted, grains it cuts are removed (counted out), and the run goes on exactly as
// the minimal domain's wall phase. Fields span [X_gate, X_wall + downstream_over_d d].
//
// Measurements: dem/wall/wall_measures.hpp. Feeds: feed_periodic_cell.cpp, feed_reservoir.cpp.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/block_average.hpp"
#include "dem/chute_scene.hpp"
#include "dem/dem_engine.hpp"
#include "dem/wall/lammps_wall_frames.hpp"
#include "dem/wall/wall_geometry.hpp"
#include "dem/wall/momentum_budget.hpp"
#include "dem/wall/wall_measures.hpp"
#include "dem/wall/wall_records.hpp"
#include "dem/wall/wall_config.hpp"

namespace wallforce::dem {

enum class WallPhase { control, transient, averaging, finished };

struct WallProgress {
  WallPhase phase = WallPhase::control;
  IncomingFlow incoming;
  std::vector<std::int8_t> crossed;        // per periodic flowing grain: net wraps of its ghost since the last
                                           // hand-over, +1 past the inlet, -1 back upstream of the cell
  std::uint64_t initial_grains = 0, grains_in = 0, grains_out = 0;
  std::uint64_t grains_absorbed = 0;       // of grains_out: pressed by the feed's ghosts (absorb_crushed())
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
  // Reservoir feed: the channel's fields over the control phase's averaging, before the wall stands (the
  // same grid as `fields`); their free surface is the wall-free surface the influence zone is measured
  // against (empty with the periodic cell, whose wall-free flow is uniform at h1).
  WallFieldSums wall_free_fields;
  // The coarse-grained stress fields of the averaging phase (grid_fields.hpp), one sum per block of
  // grid_block_time seconds (averaging_time / blocks when it began), for the intervals of every field and
  // every integral of them (the momentum budget).
  std::vector<GridFieldSums> grid_blocks;
  double grid_block_time = 0.0;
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
  std::uint64_t grains_absorbed = 0;        // of grains_out, at the inlet (WallProgress)
  std::uint64_t inflow_grains = 0, base_grains = 0;
  double collision_time_over_dt = 0.0;
  WallFields fields;
  WallSeries series;
  WallSamples samples;
  double particle_steps_per_second = 0.0;

  // The measured momentum budget (issue 15, momentum_budget.hpp) and the geometry the models need.
  FieldGrid grid;                           // the stress grid (engine coordinates)
  GridFields grid_fields;                   // means over the averaging
  GridFields grid_fields_ci;                // 95 % half-widths over the blocks (sigma, tau, momentum fluxes)
  std::vector<double> grid_surface;         // per column, m above the bed, from grid_fields.phi_2d
  std::vector<double> wall_free_surface;    // per column of `fields`, m: the reservoir channel's without the wall
  double h_undisturbed = 0.0;               // m: the depth L_infl is measured against (the control h1, or the
                                            // channel's own uniform flow: channel_uniform_depth; 0 where the
                                            // reservoir's wall-free surface is the reference)
  InfluenceZone influence;                  // L_infl and S1 (grid line)
  double s1_x = 0.0, s1_paper_x = 0.0;      // m, S1 of the two control volumes, relative to the wall
  double s1_first_x = 0.0;                  // m: the budget averages S1 over the lines from here to s1_x
  MomentumBudget budget, budget_paper;      // S1 in undisturbed flow (averaged over 10 d of lines); S1 = -L
  MomentumBudget budget_term_ci;            // 95 % half-width of each of budget's terms over the blocks
  double budget_paper_ci = 0.0;             // 95 % half-width of budget_paper's wall_force over the blocks
  std::size_t budget_blocks = 0;
  ChannelFlow channel_flow;                 // measured over the 10 d upstream of S1 in the wall phase
  double mu_dead_zone = 0.0, mu_influence_zone = 0.0;  // load-weighted basal friction over [-L, 0), [-L_infl, 0)
  double h2_normal = 0.0;                   // m, width of S2 normal to u2: h2 cos(alpha)
};

// The reservoir feed's fill and wall insertion rules (feed_reservoir.cpp), for the LAMMPS wall deck:
/// The reservoir's lattice: `columns` sites a row at x(k) = x0 + (k + 1/2) dx, dx = (x_gate - x0) / columns
/// >= pitch = 1.05 d_max, rows at z(j) = z_first + j pitch, z_first = z_base + 0.7 d. The initial fill takes
/// its first reservoir_target sites row by row. The refill ("constantly fed", Sec. II B): at every exchange,
/// every site of the rows j < kept_rows (at or below the kept fill's top z_base + fill_over_d d) with no grain centre, base grains
/// included, nearer than free_distance = 0.99 pitch (> d_max: a grain there overlaps nothing) gets a fresh
/// grain at rest, row by row from the bottom, each row from k = 0.
struct ReservoirLattice {
  std::uint64_t columns = 0, kept_rows = 0;
  double x0 = 0.0, dx = 0.0, z_first = 0.0, pitch = 0.0, free_distance = 0.0;  // m
  double x(std::uint64_t k) const { return x0 + (static_cast<double>(k) + 0.5) * dx; }
  double z(std::uint64_t j) const { return z_first + static_cast<double>(j) * pitch; }
};
ReservoirLattice reservoir_lattice(const WallConfig& config, const WallGeometry& geometry);
/// A grain whose surface is closer than this to the wall segment when it is inserted is removed (m, 0.05 d).
double wall_cut_clearance(const GrainMaterial& material);

/// The incoming flow from the control flow's block averages (steady_reached: its own steady test).
IncomingFlow incoming_flow(const ChuteResult& control, bool steady_reached);

using WallProgressCallback = std::function<void(double fraction_done, double particle_steps_per_second)>;

/// What the scene samples at one sampling step, as it samples it (before that step's exchange of grains):
/// the channel's grains (base first), its touching pairs with their forces where `pairs_current` (the
/// averaging phase; otherwise the engine's last recorded ones), the wall's contacts. For writing a run out
/// in another code's format, e.g. to check the replay (tests).
struct WallSampleView {
  std::uint64_t step = 0;
  WallPhase phase = WallPhase::control;
  const Grains& grains;
  std::size_t base_grains = 0;
  const NeighborList& neighbors;
  const PairForces& pairs;
  bool pairs_current = false;
  const std::vector<SegmentContactRecord>* wall_contacts = nullptr;  // null before the wall
};
using WallSampleObserver = std::function<void(const WallSampleView&)>;

/// The periodic-cell feed's ghosts (moved by the cell alone, so infinitely heavy to the channel) ploughed into
/// a channel grain at the inlet: the channel's flow there is slower than the feed's, because the flow the wall
/// holds back has reached the inlet (the channel is too short) or, near theta_min, because the open channel
/// does not carry the cell's flow (docs/dem_wall.md, 16 and 17 deg). `channel_upstream` is the inlet-to-wall
/// length of the run, m.
class InletJam : public std::runtime_error {
 public:
  InletJam(const std::string& what, double channel_upstream) : std::runtime_error(what), channel_upstream(channel_upstream) {}
  double channel_upstream;
};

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

  // Replay (wall_replay.cpp): a run made by another code -- a LAMMPS run of lammps_wall_deck's deck, read by
  // lammps_wall_frames.hpp -- put through this scene's own phases, steady tests and measures, as if the
  // channel had stepped to each recorded instant. Reservoir feed only, on a fresh runner (WallRunner(config),
  // whose built state is the deck's); records and frames in time order, a record before the frame of the
  // same step; `wall_step`: the step after which that run inserted the wall. std::invalid_argument when the
  // run does not fit the scene (another base, a wall inserted before the control phase could end).
  void replay_force_record(const WallForceRecord& record, std::uint64_t wall_step);
  void replay_frame(const WallFrame& frame, std::uint64_t wall_step);
  std::uint64_t steps_per_record() const { return steps_per_record_; }
  std::uint64_t steps_per_sample() const { return steps_per_sample_; }
  /// Called at every sampling step of run() (not kept in checkpoints).
  void set_sample_observer(WallSampleObserver observer) { sample_observer_ = std::move(observer); }

 private:
  // Orchestration (wall_runner.cpp).
  void set_step_counts();
  /// The wall-phase steps up to the next sample, force record or exchange, at most `at_most`; returns how many.
  std::uint64_t step_wall(std::uint64_t at_most);
  void exchange();
  void record_force();
  void add_force_record(double t, double fn, double ft, double max_ratio, double contacts);
  /// The base's force on the flow at one instant, for the budget (averaging phase).
  void add_bed_forces(const Grains& grains, double t);
  void sample(const Grains& grains, std::size_t held, const NeighborList& neighbors, const PairForces& pairs,
              const std::vector<SegmentContactRecord>& wall_contacts, double t);
  void replay_wall_phase_from(std::uint64_t wall_step, std::uint64_t now);
  // Periodic-cell feed (feed_periodic_cell.cpp).
  void start_wall_phase();
  /// `n` steps of the periodic cell and of the channel, the cell's ghosts moved along.
  void step_with_inflow(std::uint64_t n, bool record_pairs);
  /// The stress grid of the averaging phase: the field grid's cells (wall on a line), engine coordinates.
  FieldGrid field_grid() const;
  /// Zero field sums on the grid of field_grid() (inlet to outlet), rows up to `top` (m above z = 0).
  WallFieldSums empty_fields(double top) const;
  /// The stress-field block of the averaging that time t falls in (made as needed).
  GridFieldSums& grid_block(double t);
  void measure_budget(WallResult& r) const;
  /// The cell's engine in the wall phase: one thread, since it steps beside the channel's (a side task).
  DemSetup inflow_setup() const;
  void hand_over_ghosts(DemState& state, bool& changed);
  /// The channel grains a ghost presses into beyond half of max_overlap_ratio, marked in `keep` (absorbed into
  /// the feed); throws InletJam when too many were (WallConfig::inlet_absorbed_max_fraction).
  void absorb_crushed(const DemState& state, std::vector<std::uint8_t>& keep);
  // Reservoir feed (feed_reservoir.cpp).
  void build_reservoir();
  void refill_reservoir(DemState& state, bool& changed);
  void sample_section(const Grains& grains, std::size_t held, double t);
  /// The control phase's end: the incoming flow, H, the wall phase's start (its bookkeeping only).
  void begin_wall_phase(double start_time);
  void insert_wall();
  WallConfig config_;
  std::optional<ChuteRunner> control_;
  std::optional<DemEngine> inflow_, channel_;
  WallGeometry geometry_;
  WallProgress progress_;
  std::uint64_t steps_per_exchange_ = 1, steps_per_record_ = 1, steps_per_sample_ = 1;
  double speed_ = 0.0;
  WallSampleObserver sample_observer_;
  std::optional<std::size_t> replay_held_;  // grains held at the last replayed frame
  std::uint64_t replay_last_step_ = 0;
  std::vector<std::uint64_t> replay_ids_;  // the last replayed frame's atom ids (increasing); empty: the built ones
  struct {
    std::vector<double> x, z, omega;  // the cell's flowing grains at the step the channel takes (scratch)
  } ghost_scratch_;
};

/// A whole run of lammps_wall_deck's deck replayed through `runner` (fresh, WallRunner(config)): the force
/// records merged with the frames in time order, up to the scene's end or the run's. The wall went in one
/// record interval before the first record. Returns the last frame read (the final snapshot).
/// std::invalid_argument as the replay methods, or for no record or no frame at all.
WallFrame replay_lammps_wall(WallRunner& runner, LammpsWallFrameReader& frames, const std::vector<WallForceRecord>& records);

}  // namespace wallforce::dem
