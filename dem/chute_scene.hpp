#pragma once
// The periodic chute: steady uniform flow of a layer of grains down a rough incline (Faug et al. 2009,
// Sec. II A 3 and II B 1, without the reservoir: periodic in x, free surface on top).
//
// Build: a rough base row (rough_base.hpp), then the flowing grains on a loose square lattice of pitch
// 1.05 d_max from z = 1.2 d with random velocities of +-0.1 sqrt(g d); gravity g (sin theta, -cos theta).
// Grain count: given, or from a target depth h/d as N = (h/d)(L/d) phi_2D / ((pi/4)(1 + p^2/3)) with
// phi_2D = 0.8 (dense sheared monolayer); <d^2> = d^2 (1 + p^2/3) for the uniform size law.
// Run: samples every sample_interval; transient until steady_state.hpp's criterion on the kinetic energy per
// grain (windows of steady_window), or until max_transient (then steady_reached = false); then averaging for
// averaging_time with block averages (block_average.hpp) and depth profiles (depth_profiles.hpp).
// Definitions: bed level z_base = d/2 (tops of the base grains, centres on z = 0); h from the phi profile
// (depth_profiles.hpp); u_bar = total x momentum / total mass of flowing grains; basal stresses from the
// impulse on the base grains over each sample interval divided by (L t); mu* = tau_b / sigma_b; I from Eq. 1
// (calib/inertial_number.hpp). In a steady uniform flow momentum balance gives mu* = tau/sigma = tan theta.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/block_average.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/dem_engine.hpp"
#include "dem/depth_profiles.hpp"
#include "dem/grain_sizes.hpp"
#include "dem/lammps_dump.hpp"
#include "dem/rough_base.hpp"
#include "core/steady_state.hpp"

namespace wallforce::dem {

/// A periodic chute run; each member is a scene key of chute_parameters(), which gives its unit and range.
struct ChuteConfig {
  GrainMaterial material;                 // see rough_base.hpp
  BaseRoughness base;                     // the rough base's arrangement (rough_base.hpp)
  ContactTargets contact;                 // see contact_parameters.hpp
  double time_step = 4e-6;                // s, (0, stability limit]
  double slope_deg = 22.0;                // theta [deg], (0, 90)
  double gravity = 9.81;                  // m/s^2, > 0
  double length_over_d = 40.0;            // periodic length L/d, >= 10
  double depth_over_d = 20.0;             // target h/d when grain_count = 0, > 0
  std::uint64_t grain_count = 0;          // flowing grains; 0: from depth_over_d
  std::uint64_t seed = 1;                 // grain sizes, positions and initial velocities
  double skin_over_d = 0.3;               // Verlet skin / d, > 0
  double max_overlap_ratio = 0.1;         // in-run abort threshold, (0, 1)
  int threads = 1;                        // OpenMP threads, >= 1 (results identical for any count)
  std::uint64_t reorder_interval = 0;     // steps between renumberings of the grains in space, 0: never (DemSetup)
  std::uint64_t min_grains_per_thread = DemSetup{}.min_grains_per_thread;  // DemSetup
  double sample_interval = 0.01;          // s, >= time_step
  double steady_window = 0.5;             // s, >= sample_interval
  double steady_tolerance = 0.02;         // relative drift allowed between window halves, > 0 (steady_state.hpp)
  double max_transient = 30.0;            // s, >= 0: give up waiting for steady state after this
  double averaging_time = 5.0;            // s, >= sample_interval
  std::uint64_t blocks = 10;              // block count for standard errors, >= 2
  double bin_width_over_d = 0.5;          // profile bin width / d, > 0
};

/// The scene keys of ChuteConfig: the material and contact tables, dem.* numerics and chute.*; the slope and
/// gravity are the scene's own keys (slope.theta_deg, slope.gravity_m_s2), read here, declared by the scene.
const ParameterTable<ChuteConfig>& chute_parameters();

enum class ChutePhase { transient, averaging, finished };

struct ChuteTimeSeries {
  std::vector<double> time;              // s
  std::vector<double> kinetic_energy;    // J per flowing grain
  std::vector<double> mean_velocity;     // u_bar [m/s]
  std::vector<double> flow_depth;        // h [m] (instantaneous profile)
  std::vector<double> phi_3d_bulk;       // phi_3D between 0.25 h and 0.75 h above z_base
  std::vector<double> basal_shear;       // tau_b [Pa], mean over the sample interval
  std::vector<double> basal_normal;      // sigma_b [Pa], mean over the sample interval
  std::vector<double> contact_count;     // touching pairs
  std::vector<double> bulk_shear;        // sum over bulk-band bins of tau_xz [Pa x bins] (averaging phase)
  std::vector<double> bulk_normal;       // sum over the same bins of sigma_zz [Pa x bins] (averaging phase)
  bool operator==(const ChuteTimeSeries&) const = default;
};

/// Run-control state between samples: part of the checkpoint.
struct ChuteProgress {
  ChutePhase phase = ChutePhase::transient;
  std::vector<double> window_means;      // kinetic energy per grain per steady window
  double window_sum = 0.0;
  std::uint64_t window_samples = 0;
  bool steady_reached = false;
  bool arrested = false;
  double steady_time = 0.0;              // s, end of the transient
  double bulk_band_depth = 0.0;          // m, mean h over the last steady window: bulk band [0.25, 0.75] of it
  std::uint64_t averaging_first_sample = 0;
  Eigen::Vector2d impulse_at_last_sample = Eigen::Vector2d::Zero();
  ChuteTimeSeries series;                // every sample, transient included
  ProfileSums profile_sums;              // averaging phase only
  bool operator==(const ChuteProgress&) const = default;
};

/// Everything a bitwise restart needs, as plain data (the lead's writer serializes it).
struct ChuteCheckpoint {
  ChuteConfig config;
  DemState dem;
  ChuteProgress progress;
  ProfileGrid grid;
  std::uint64_t flowing_grains = 0, base_grains = 0;
};

struct ChuteResult {
  bool finished = false;
  bool steady_reached = false;
  bool arrested = false;
  double steady_time = 0.0;                 // s
  double averaging_time = 0.0;              // s actually averaged
  std::uint64_t flowing_grains = 0, base_grains = 0;
  double collision_time = 0.0;              // s, two mean grains (no-tension law)
  double collision_time_over_dt = 0.0;
  double time_step_limit = 0.0;             // s, stability limit used by the check
  MeanWithError flow_depth;                 // h [m]
  MeanWithError mean_velocity;              // u_bar [m/s]
  MeanWithError basal_shear, basal_normal;  // Pa
  MeanWithError basal_friction;             // mu* = tau_b / sigma_b
  MeanWithError inertial_number;            // Eq. 1
  MeanWithError phi_3d_bulk;
  MeanWithError kinetic_energy;             // J per flowing grain
  MeanWithError contact_count;
  MeanWithError bulk_stress_ratio;          // sum tau_xz / sum sigma_zz (contact + kinetic) over bins whose
                                            // centres lie in [0.25, 0.75] of the depth at steady state
  DepthProfiles profiles;
  ChuteTimeSeries series;
  double particle_steps_per_second = 0.0;   // of the last run() call
};

/// Called after each sample: fraction of the run done (estimate while waiting for steady state), speed.
using ChuteProgressCallback = std::function<void(double fraction_done, double particle_steps_per_second)>;

/// Throws std::invalid_argument naming the first key out of range.
void chute_validate(const ChuteConfig& config);

/// Builds the initial state (validates first).
ChuteCheckpoint chute_build(const ChuteConfig& config);

/// Dynamic setup of a config (contact law, gravity, periodic length...).
DemSetup chute_setup(const ChuteConfig& config);

/// The per-sample measures of one configuration (docs/dem.md definitions); base grains are skipped.
struct ChuteFrameMeasures {
  double mean_velocity = 0.0;   // u_bar [m/s]
  double kinetic_energy = 0.0;  // J per flowing grain (translation + rotation)
  double flow_depth = 0.0;      // h [m]
  double phi_3d_bulk = 0.0;     // between 0.25 h and 0.75 h
};
ChuteFrameMeasures chute_measure_frame(const ChuteConfig& config, const ProfileGrid& grid, const Grains& grains,
                                       std::uint64_t flowing_grains);

/// The steady-state watch, after a transient sample has been appended to progress.series: closes a window
/// when it is full and ends the transient (steady, arrested, or max_transient reached).
void chute_watch_transient(const ChuteConfig& config, ChuteProgress& progress);

/// Block averages over the samples after progress.averaging_first_sample (every MeanWithError of
/// ChuteResult but bulk_stress_ratio), I per block from Eq. 1.
void chute_block_results(const ChuteConfig& config, const ChuteProgress& progress, ChuteResult& result);

/// A chute result from configurations recorded by another code (a LAMMPS dump of the deck exported from
/// `built`): the same measures per frame, steady-state watch and block averages as ChuteRunner; frames after
/// steady_time + averaging_time are ignored, so finished = false when the frames end before that. Basal
/// stresses, contact counts and the bulk stress ratio are not in a dump: NaN. Throws std::invalid_argument
/// for frames that do not belong to `built` (grain count) or are out of order.
ChuteResult chute_result_from_frames(const ChuteCheckpoint& built, const std::vector<LammpsDumpFrame>& frames);

class ChuteRunner {
 public:
  explicit ChuteRunner(ChuteCheckpoint checkpoint);
  bool finished() const { return progress_.phase == ChutePhase::finished; }
  /// Advances until the run is finished or max_steps more steps have been taken (0: no limit).
  void run(std::uint64_t max_steps = 0, const ChuteProgressCallback& callback = {});
  ChuteCheckpoint checkpoint() const;
  ChuteResult result() const;
  const DemEngine& engine() const { return engine_; }
  const ProfileGrid& profile_grid() const { return grid_; }
  /// Live run-control state and time series (read between run() calls or from the callback).
  const ChuteProgress& progress() const { return progress_; }

 private:
  void sample();
  ChuteConfig config_;
  DemEngine engine_;
  ChuteProgress progress_;
  ProfileGrid grid_;
  std::uint64_t flowing_ = 0, base_ = 0;
  std::uint64_t steps_per_sample_ = 1;
  double speed_ = 0.0;
};

}  // namespace wallforce::dem
