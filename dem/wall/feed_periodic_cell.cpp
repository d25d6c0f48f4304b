// The wall scene's default feed: a periodic control-flow cell run alongside the channel, whose grains enter
// the channel as ghosts and become free grains at the inlet (layout: wall_runner.hpp, docs/dem_wall.md).
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <fmt/format.h>

#include "dem/wall/inlet_absorption.hpp"
#include "dem/wall/wall_runner.hpp"

namespace wallforce::dem {

namespace {

constexpr double kDeg = M_PI / 180.0;

// Why ghosts press into the channel's grains, for both ways an inlet jam is found.
constexpr const char* kInletJamCause =
    "the channel's flow at the inlet is slower than the feed's and jams against it, because the flow the wall holds "
    "back has reached the inlet (a longer channel helps) or, near theta_min, because the open channel does not "
    "carry the periodic cell's flow (docs/dem_wall.md)";

}  // namespace

void WallRunner::start_wall_phase() {
  const ChuteResult cr = control_->result();
  progress_.incoming = incoming_flow(cr, cr.steady_reached);
  const IncomingFlow& in = progress_.incoming;
  ChuteCheckpoint cp = control_->checkpoint();
  control_.reset();

  const GrainMaterial& mat = config_.control.material;
  const double d = mat.diameter;
  WallGeometry& g = geometry_;
  g.cell_length = config_.control.length_over_d * d;
  g.wall_height = config_.wall_height_over_d > 0.0 ? config_.wall_height_over_d * d : in.h1;
  if (!(g.wall_height > 0.0))
    throw std::runtime_error("wall: the control flow has no depth (h1 = 0: it stopped), so H = h1 is undefined; "
                             "set wall_height_over_d or a steeper slope");
  g.upstream_estimate = g.wall_height / std::tan((config_.control.slope_deg - config_.theta_min_deg) * kDeg);
  const double upstream = std::clamp(config_.upstream_factor * g.upstream_estimate + config_.upstream_margin_over_d * d,
                                     config_.upstream_min_over_d * d, config_.upstream_max_over_d * d);
  g.x0 = 5.0 * d;
  g.x_inlet = g.x0 + g.cell_length;
  g.x_wall = g.x_inlet + upstream;
  g.x_outlet = g.x_wall + config_.downstream_over_d * d;
  g.x_end = g.x_outlet;
  g.z_base = 0.5 * d;
  g.thickness = out_of_plane_thickness(d, mat.shape);
  g.inflow_base_grains = cp.base_grains;

  const Grains& pg = cp.dem.grains;
  DemState channel;
  Grains& cg = channel.grains;
  // The bed is the cell's own rough base tiled along the whole domain: the tiled initial flow then rests in
  // the hollows it was made on, and the inflow's grains meet the same bed in the channel as in the cell.
  for (int k = 0; g.x0 + k * g.cell_length < g.x_outlet; ++k)
    for (std::size_t i = 0; i < cp.base_grains; ++i) {
      const double x = g.x0 + pg.x[i] + k * g.cell_length;
      if (x - pg.radius[i] < g.x_outlet) cg.add(x, pg.z[i], pg.radius[i], pg.mass[i], 1.0, true);
    }
  g.base_grains = cg.size();
  const std::size_t flowing = pg.size() - cp.base_grains;
  g.ghost_grains = flowing;
  auto copy_motion = [&](std::size_t to, std::size_t from) {
    cg.vx[to] = pg.vx[from];
    cg.vz[to] = pg.vz[from];
    cg.omega[to] = pg.omega[from];
  };
  for (std::size_t j = 0; j < flowing; ++j) {
    const std::size_t i = cp.base_grains + j;
    copy_motion(cg.add(g.x0 + pg.x[i], pg.z[i], pg.radius[i], pg.mass[i], 1.0, true), i);
  }
  SegmentWall wall;
  wall.bottom = Eigen::Vector2d(g.x_wall, 0.0);
  wall.top = Eigen::Vector2d(g.x_wall, g.z_base + g.wall_height);
  // The channel starts as the uniform control flow: tiled copies of the cell, minus grains the wall cuts.
  for (int k = 1; g.x0 + k * g.cell_length < g.x_outlet; ++k) {
    for (std::size_t j = 0; j < flowing; ++j) {
      const std::size_t i = cp.base_grains + j;
      const double x = g.x0 + pg.x[i] + k * g.cell_length;
      if (x >= g.x_outlet) continue;
      if (segment_contact(x, pg.z[i], pg.radius[i], wall).overlap > -0.05 * d) continue;
      copy_motion(cg.add(x, pg.z[i], pg.radius[i], pg.mass[i], 1.0 / pg.inv_inertia[i], false), i);
    }
  }
  channel.segments.push_back(wall);
  progress_.initial_grains = cg.size() - g.base_grains - g.ghost_grains;
  progress_.crossed.assign(flowing, 0);
  progress_.phase = WallPhase::transient;
  set_step_counts();
  inflow_.emplace(inflow_setup(), std::move(cp.dem));
  channel_.emplace(wall_channel_setup(config_, geometry_), std::move(channel));
}

// The cell and the channel take turns step by step: channel step s needs the cell's grains at step s + 1 (the
// ghosts' new positions). So the cell runs one step ahead: its step s + 2 runs concurrently with the channel's
// step s + 1 (a side task of the channel's engine, DemEngine::advance), while the channel reads the ghosts from
// a copy of the cell's grains at step s + 1. The numbers are those of taking the steps in turn; only the order
// in time changes. The `n` steps end with the cell and the channel at the same step again, as the hand-over
// and a checkpoint need them.
void WallRunner::step_with_inflow(std::uint64_t n, bool record_pairs) {
  const double dt = config_.control.time_step;
  const WallGeometry& g = geometry_;
  const std::size_t nb = g.inflow_base_grains, cb = g.base_grains;
  std::vector<double>& gx = ghost_scratch_.x;
  std::vector<double>& gz = ghost_scratch_.z;
  std::vector<double>& gomega = ghost_scratch_.omega;
  auto take_copy = [&] {
    const Grains& pg = inflow_->state().grains;
    gx.assign(pg.x.begin() + static_cast<std::ptrdiff_t>(nb), pg.x.end());
    gz.assign(pg.z.begin() + static_cast<std::ptrdiff_t>(nb), pg.z.end());
    gomega.assign(pg.omega.begin() + static_cast<std::ptrdiff_t>(nb), pg.omega.end());
  };
  inflow_->advance(1, false);
  take_copy();
  StepHooks hooks;
  hooks.prescribed_begin = static_cast<std::uint32_t>(cb);  // the ghosts: the hooks read and set nothing else
  hooks.prescribed_end = static_cast<std::uint32_t>(cb + g.ghost_grains);
  // Ghost velocities: the periodic grains' displacement over this step, so that the channel's drift brings
  // each ghost onto its grain's new position; the channel's forces then see the same half-step velocity.
  hooks.before_step = [&](std::uint64_t) {
    Grains& cg = channel_->prescribed_state().grains;
    for (std::size_t j = 0; j < g.ghost_grains; ++j) {
      const std::size_t c = cb + j;
      const double x_old = cg.x[c] - g.x0 - progress_.crossed[j] * g.cell_length;
      if (gx[j] < x_old - 0.5 * g.cell_length) ++progress_.crossed[j];  // left the cell at x = L_p
      if (gx[j] > x_old + 0.5 * g.cell_length) --progress_.crossed[j];  // stepped back across x = 0
      const double x_new = g.x0 + gx[j] + progress_.crossed[j] * g.cell_length;
      cg.vx[c] = (x_new - cg.x[c]) / dt;
      cg.vz[c] = (gz[j] - cg.z[c]) / dt;
      cg.omega[c] = gomega[j];
    }
  };
  hooks.side = [&](std::uint64_t k) {
    if (k + 1 < n) inflow_->advance(1, false);
  };
  hooks.after_step = [&](std::uint64_t k) {
    Grains& cg = channel_->prescribed_state().grains;
    for (std::size_t j = 0; j < g.ghost_grains; ++j) {
      const std::size_t c = cb + j;
      cg.x[c] = g.x0 + gx[j] + progress_.crossed[j] * g.cell_length;
      cg.z[c] = gz[j];
    }
    if (k + 1 < n) take_copy();
  };
  try {
    channel_->advance(n, record_pairs, hooks);
  } catch (const OverlapExploded& e) {
    const auto ghost = [&](std::size_t i) { return i >= cb && i < cb + g.ghost_grains; };
    if (!ghost(e.a) && !ghost(e.b)) throw;
    throw InletJam(std::string(e.what()) + "; one of them is an inflow ghost: " + kInletJamCause, g.x_wall - g.x_inlet);
  }
}

// The one-way coupling's failure, caught before it stops the run. A ghost follows its cell grain alone, so a
// channel grain where the cell has none -- a slow grain of the bottom layer just past the inlet, lodged in a
// hollow of the base that the cell's own bottom grain has left (the two layers decorrelate within a grain's
// passage, some 8000 steps at 24 deg) -- is pressed into the base without limit: at 24 deg, seed 14, a ghost
// moving down at 0.057 m/s took such a grain to 0.1 (r_a + r_b) and stopped the run after 0.77 s of wall
// phase. The grain's place belongs to the cell's flow, so at half the overlap that stops the run it is
// absorbed into the feed (removed, counted in grains_out and grains_absorbed). Rare absorptions are the
// coupling's noise; a steady stream of them means the channel's flow at the inlet is slower than the feed's
// (InletJam), which a fraction of the grains in tells apart: a jam absorbs the deficit of the flux.
void WallRunner::absorb_crushed(const DemState& state, std::vector<std::uint8_t>& keep) {
  const WallGeometry& g = geometry_;
  const std::size_t absorbed =
      mark_pressed_by_ghosts(state.grains, state.neighbors, g.base_grains, g.base_grains + g.ghost_grains,
                             0.5 * config_.control.max_overlap_ratio, keep);
  progress_.grains_absorbed += absorbed;
  const std::uint64_t n = progress_.grains_absorbed;
  if (absorbed > 0 && n >= 20 &&
      static_cast<double>(n) > config_.inlet_absorbed_max_fraction * static_cast<double>(progress_.grains_in))
    throw InletJam(fmt::format("wall: {} channel grains pressed into by the feed's ghosts at the inlet were absorbed "
                               "into the feed, more than wall_dem.inlet_absorbed_max_fraction = {} of the {} grains "
                               "that entered: {}",
                               n, config_.inlet_absorbed_max_fraction, progress_.grains_in, kInletJamCause),
                   g.x_wall - g.x_inlet);
}

void WallRunner::hand_over_ghosts(DemState& state, bool& changed) {
  const WallGeometry& g = geometry_;
  Grains& cg = state.grains;
  const Grains& pg = inflow_->state().grains;
  const std::size_t nb = g.inflow_base_grains, cb = g.base_grains;
  for (std::size_t j = 0; j < g.ghost_grains; ++j) {
    if (progress_.crossed[j] <= 0) continue;
    const std::size_t i = nb + j, c = cb + j;
    const std::size_t k = cg.add(cg.x[c], cg.z[c], cg.radius[c], cg.mass[c], 1.0 / pg.inv_inertia[i], false);
    cg.vx[k] = cg.vx[c];
    cg.vz[k] = cg.vz[c];
    cg.omega[k] = cg.omega[c];
    cg.x[c] = g.x0 + pg.x[i];
    progress_.crossed[j] = 0;
    ++progress_.grains_in;
    changed = true;
  }
}

}  // namespace wallforce::dem
