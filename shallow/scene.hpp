#pragma once
// One shallow-flow scene from plain structs: the entry point the CLI (`wallforce shallow`) wires to its
// TOML reader and HDF5 writer, which live in src/ (this library does no I/O). A scene is a channel on a
// slope with an upstream boundary, an optional obstacle at its downstream end, an initial state and a
// run length; the result carries the fields over time, the invariant diagnostics and the wall force.
#include <optional>
#include <string>
#include <vector>

#include "shallow/obstacle.hpp"
#include "shallow/solver.hpp"
#include "shallow/steady_profile_jump.hpp"
#include "shallow/wall_force.hpp"

namespace wallforce::shallow {

enum class InitialKind {
  inflow_state,  // every cell holds the upstream boundary state (h, q) (steady-inflow scenes)
  dry,           // empty channel
  block,         // a finite avalanche: depth block_h on [block_x_begin, block_x_end], velocity block_u
};

struct InitialState {
  InitialKind kind = InitialKind::inflow_state;
  double block_h = 0.0;        // m, block only, > 0
  double block_x_begin = 0.0;  // m
  double block_x_end = 0.0;    // m, > block_x_begin
  double block_u = 0.0;        // m/s, block only: its initial velocity (0: released at rest)
};

struct SceneConfig {
  ModelParams model{};
  NumericsConfig numerics{};
  FrictionModel friction{};
  Grid grid{};
  BoundarySpec upstream{BoundaryKind::inflow, 0.02, 0.02};  // left boundary
  BoundarySpec downstream{};                                // right boundary when there is no obstacle
  std::optional<ObstacleConfig> obstacle{};                 // sets the bed and the right boundary
  InitialState initial{};
  double t_end = 2.0;               // s, > 0
  double output_interval = 0.1;     // s, field snapshots; <= 0: final state only
  double average_from = 1.0;        // s, start of the window of the mean wall force, in [0, t_end)
  WallForceParams wall{2450.0, 0.24932800284318068, -1.0};  // x_section1 < 0: x_wall - L of the closure
};

struct SceneResult {
  std::vector<double> x;    // m, cell centres
  std::vector<double> bed;  // m, effective bed
  RunResult run;            // snapshots (t, h, q), wall-force series, steps, max CFL, mass ledger
  std::optional<WallForce> mean_wall_force;  // from fields averaged over [average_from, t_end]
  double mean_face_force = 0.0;              // N/m, (c): time-averaged wall-face force over the window
  std::vector<WallForce> wall_force_history;  // the same balance at every snapshot (transient scenes)
};

/// Runs the scene; `progress(fraction_done, cell_stage_updates_per_second)` is called about every 1 %.
SceneResult scene_run(const SceneConfig& scene, const ProgressCallback& progress = {});

/// Fastest prediction path: the steady profile of a steady inflow over the dead-zone closure (a)
/// (steady_profile_jump.hpp): the supercritical branch from the inflow if it reaches the wall top;
/// else the branch controlled by critical flow at the wall top, joined to the supercritical one by a
/// standing jump placed where the two are conjugate (mass and momentum conserved); then the wall force
/// of the same control-volume balance.
struct SteadyPrediction {
  std::vector<double> x;  // m, cell centres of the scene's grid
  std::vector<double> h;  // m, steady depth there
  double q = 0.0;         // m^2/s
  bool supercritical_inflow = false;
  ControlledProfile profile;  // regime, jump position and depths, control section
  WallForce force;
  long rhs_evaluations = 0;
};

/// Needs an inflow upstream boundary and obstacle kind dead_zone_closure.
SteadyPrediction scene_steady_profile(const SceneConfig& scene);

}  // namespace wallforce::shallow
