#pragma once
// The shallow models of a wall scene: the finite-volume run (shallow::scene_run) with its mean wall
// force over the last `averaging_fraction` of the run and the spread of the per-snapshot force there
// as a steadiness measure; and the steady-profile path (shallow::scene_steady_profile, CVODE), the
// fastest continuum prediction.
#include <vector>

#include "shallow/scene.hpp"
#include "src/scene/shallow_scene.hpp"

namespace wallforce {

struct ShallowWallRun {
  shallow::SceneResult result;
  shallow::WallForce mean;                // = *result.mean_wall_force
  double force_relative_spread = 0.0;     // std(Fn) / mean(Fn) over the snapshots in the window
  double wall_seconds = 0.0;
};

ShallowWallRun run_shallow_case(const ShallowCase& scene, const shallow::ProgressCallback& progress = {});

struct SteadyWallRun {
  shallow::SteadyPrediction prediction;
  double wall_seconds = 0.0;
};

/// ModelDomainError where the path has no answer (not the dead-zone closure).
SteadyWallRun run_steady_case(const ShallowCase& scene);

}  // namespace wallforce
