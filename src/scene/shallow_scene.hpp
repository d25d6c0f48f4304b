#pragma once
// The shallow-solver case of a wall scene: the same material, slope, incoming flow, rheology and
// closure as the control-volume model (wall_scene.hpp), plus the [shallow] table (grid, scheme,
// obstacle, run length). The incoming flow enters at the left boundary; the obstacle stands at the
// right end of a channel `upstream_length_over_L` dead-zone lengths long.
#include "shallow/obstacle.hpp"
#include "shallow/solver.hpp"
#include "shallow/wall_force.hpp"
#include "src/scene/wall_scene.hpp"

namespace wallforce {

struct ShallowCase {
  WallScene wall;
  IncomingFlow inflow;               // at the scene's slope (the left boundary state)
  shallow::SolverConfig solver;
  shallow::ObstacleConfig obstacle;
  shallow::WallForceParams force;    // S1 at x_wall - L
  double influence_length = 0.0;     // m, L = H / tan(theta - theta_min)
  std::vector<double> h0, q0;        // initial state: the incoming flow everywhere
  double t_end = 0.0;                // s
  std::size_t snapshots = 0;
  double averaging_fraction = 0.25;  // of the snapshots, from the end, averaged for the mean force
};

void declare_shallow_scene_keys(SceneSchema& schema);

/// InputError names the key at fault; ModelDomainError where no dead zone exists (theta <= theta_min).
ShallowCase build_shallow_case(const Scene& scene);

}  // namespace wallforce
