#include "src/runners/shallow_runner.hpp"

#include <chrono>
#include <cmath>

namespace wallforce {
namespace {

void accumulate(shallow::WallForce& sum, const shallow::WallForce& f, double w) {
  sum.total += w * f.total;
  sum.dynamic += w * f.dynamic;
  sum.pressure += w * f.pressure;
  sum.weight_friction += w * f.weight_friction;
  sum.h1 += w * f.h1;
  sum.u1 += w * f.u1;
  sum.I1 += w * f.I1;
  sum.rho1 += w * f.rho1;
  sum.h2 += w * f.h2;
  sum.u2 += w * f.u2;
  sum.alpha += w * f.alpha;
  sum.V0 += w * f.V0;
}

}  // namespace

ShallowWallRun run_shallow_case(const ShallowCase& c, const shallow::ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  ShallowWallRun out;
  shallow::Solver solver(c.solver, c.h0, c.q0);
  shallow::RunOptions options;
  options.t_end = c.t_end;
  options.output_interval = c.t_end / static_cast<double>(c.snapshots);
  options.progress = progress;
  out.run = solver.run(options);
  out.bed = solver.bed();
  for (std::size_t i = 0; i < c.solver.grid.n; ++i) out.x.push_back(c.solver.grid.x_center(i));

  // The reflective wall's face force comes from the per-step boundary flux: averaged over each window.
  const std::size_t n = out.run.snapshots.size();
  const std::size_t first = n - std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(c.averaging_fraction * n)));
  out.window_start = out.run.snapshots[first].t;
  double face_sum = 0.0, face_time = 0.0;
  for (std::size_t k = 1; k < out.run.wall_time.size(); ++k)
    if (out.run.wall_time[k] >= out.window_start) {
      const double dt = out.run.wall_time[k] - out.run.wall_time[k - 1];
      face_sum += out.run.wall_force_right[k] * dt;
      face_time += dt;
    }
  const double face_mean = face_time > 0.0 ? face_sum / face_time : std::nan("");

  for (const shallow::Snapshot& s : out.run.snapshots) {
    out.snapshot_time.push_back(s.t);
    out.force.push_back(shallow::wall_force_balance(c.solver, s.h, s.q, c.obstacle, c.force, face_mean));
  }
  const double w = 1.0 / static_cast<double>(n - first);
  for (std::size_t k = first; k < n; ++k) accumulate(out.mean, out.force[k], w);
  out.mean.face = out.force.back().face;
  double var = 0.0;
  for (std::size_t k = first; k < n; ++k) var += w * std::pow(out.force[k].total - out.mean.total, 2);
  out.force_relative_spread = std::sqrt(var) / std::abs(out.mean.total);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace wallforce
