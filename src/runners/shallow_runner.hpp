#pragma once
// Runs the shallow solver on a wall scene and turns its fields into the mean wall force: the
// control-volume balance (shallow/wall_force.hpp) at every snapshot, averaged over the last
// `averaging_fraction` of the run, with the spread over that window as a steadiness measure.
#include <vector>

#include "shallow/solver.hpp"
#include "shallow/wall_force.hpp"
#include "src/scene/shallow_scene.hpp"

namespace wallforce {

struct ShallowWallRun {
  shallow::RunResult run;
  std::vector<double> x, bed;                    // m, cell centres and effective bed
  std::vector<double> snapshot_time;             // s
  std::vector<shallow::WallForce> force;         // per snapshot
  shallow::WallForce mean;                       // component-wise mean over the averaging window
  double window_start = 0.0;                     // s
  double force_relative_spread = 0.0;            // std(Fn) / mean(Fn) over the window
  double wall_seconds = 0.0;
};

ShallowWallRun run_shallow_case(const ShallowCase& scene, const shallow::ProgressCallback& progress = {});

}  // namespace wallforce
