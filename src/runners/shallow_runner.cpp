#include "src/runners/shallow_runner.hpp"

#include <chrono>
#include <cmath>

#include "control_volume/momentum_balance.hpp"
#include "core/error.hpp"

namespace wallforce {

ShallowWallRun run_shallow_case(const ShallowCase& c, const shallow::ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  ShallowWallRun out;
  out.result = shallow::scene_run(c.scene, progress);
  out.mean = *out.result.mean_wall_force;
  require_pushing_wall_force({out.mean.dynamic, out.mean.pressure, out.mean.weight_friction, out.mean.total},
                             c.scene.model.theta, "finite-volume solver");
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < out.result.wall_force_history.size(); ++k)
    if (out.result.run.snapshots[k].t >= c.scene.average_from) {
      const double f = out.result.wall_force_history[k].total;
      sum += f;
      sum2 += f * f;
      ++n;
    }
  if (n > 0) {
    const double mean = sum / static_cast<double>(n);
    out.force_relative_spread = std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean * mean)) / std::abs(mean);
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

SteadyWallRun run_steady_case(const ShallowCase& c) {
  if (c.obstacle().kind != shallow::ObstacleKind::dead_zone_closure)
    throw ModelDomainError("the steady-profile path needs shallow.obstacle = 'dead_zone_closure'");
  const auto start = std::chrono::steady_clock::now();
  SteadyWallRun out;
  // The profile starts from the incoming state itself, whatever the finite-volume boundary imposes.
  shallow::SceneConfig steady = c.scene;
  steady.upstream.kind = shallow::BoundaryKind::inflow;
  try {
    out.prediction = shallow::scene_steady_profile(steady);
  } catch (const std::exception& e) {
    throw ModelDomainError(std::string("the steady-profile path has no answer here (") + e.what() +
                           "); the finite-volume solver (--models shallow) does");
  }
  const shallow::WallForce& f = out.prediction.force;
  require_pushing_wall_force({f.dynamic, f.pressure, f.weight_friction, f.total}, c.scene.model.theta, "steady profile");
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace wallforce
