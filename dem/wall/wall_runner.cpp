// The wall scene's orchestration: phases, stepping, the force record and field sums, checkpoints, and the
// result as a composition of the measures (wall_measures.hpp). Layout and phases: wall_runner.hpp.
#include "dem/wall/wall_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "dem/grain_exchange.hpp"

namespace wallforce::dem {

namespace {

std::uint64_t steps_for(double interval, double dt) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / dt)));
}

}  // namespace

IncomingFlow incoming_flow(const ChuteResult& cr, bool steady_reached) {
  IncomingFlow in;
  in.steady_reached = steady_reached;
  in.u1 = cr.mean_velocity.mean, in.u1_se = cr.mean_velocity.standard_error;
  in.h1 = cr.flow_depth.mean, in.h1_se = cr.flow_depth.standard_error;
  in.phi1 = cr.phi_3d_bulk.mean, in.phi1_se = cr.phi_3d_bulk.standard_error;
  in.inertial_number = cr.inertial_number.mean, in.inertial_number_se = cr.inertial_number.standard_error;
  in.averaging_time = cr.averaging_time;
  return in;
}

WallRunner::WallRunner(const WallConfig& config) : config_(config) {
  wall_validate(config_);
  if (config_.feed == WallFeed::reservoir)
    build_reservoir();
  else
    control_.emplace(chute_build(config_.control));
}

WallRunner::WallRunner(const WallConfig& config, ChuteCheckpoint control) : config_(config) {
  wall_validate(config_);
  if (config_.feed != WallFeed::periodic_cell)
    throw std::invalid_argument("wall: a chute checkpoint resumes only the periodic-cell feed");
  control.config = config_.control;
  control_.emplace(std::move(control));
}

WallRunner::WallRunner(WallCheckpoint cp)
    : config_(cp.config), geometry_(cp.geometry), progress_(std::move(cp.progress)) {
  wall_validate(config_);
  if (config_.feed == WallFeed::periodic_cell) inflow_.emplace(inflow_setup(), std::move(cp.inflow));
  channel_.emplace(wall_channel_setup(config_, geometry_), std::move(cp.channel));
  const double dt = config_.control.time_step;
  set_step_counts();
  // A finished run resumed with a longer averaging_time goes on averaging (lengthening a data set).
  if (progress_.phase == WallPhase::finished &&
      channel_->time() < progress_.steady_time + config_.averaging_time - 0.5 * dt)
    progress_.phase = WallPhase::averaging;
}

void WallRunner::set_step_counts() {
  const double dt = config_.control.time_step;
  steps_per_exchange_ = steps_for(config_.exchange_interval, dt);
  steps_per_record_ = steps_for(config_.force_interval, dt);
  steps_per_sample_ = steps_for(config_.sample_interval, dt);
}

ChuteCheckpoint WallRunner::control_checkpoint() const {
  if (!control_) throw std::logic_error("wall: control_checkpoint() after the control phase");
  return control_->checkpoint();
}

WallCheckpoint WallRunner::checkpoint() const {
  if (!channel_) throw std::logic_error("wall: checkpoint() during the control phase");
  return {config_, geometry_, inflow_ ? inflow_->state() : DemState{}, channel_->state(), progress_};
}

std::size_t WallRunner::grains_held() const {
  if (replay_held_) return *replay_held_;
  if (!channel_) return 0;
  return channel_->state().grains.size() - geometry_.base_grains - geometry_.ghost_grains;
}

void WallRunner::run(std::uint64_t max_steps, const WallProgressCallback& callback) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  std::uint64_t done = 0, particle_steps = 0;
  const double dt = config_.control.time_step;
  while (!finished() && (max_steps == 0 || done < max_steps)) {
    if (progress_.phase == WallPhase::control && control_) {
      const std::uint64_t before = control_->engine().state().step;
      const std::uint64_t chunk = steps_for(config_.control.sample_interval, dt);
      control_->run(max_steps == 0 ? chunk : std::min(chunk, max_steps - done));
      const std::uint64_t n = control_->engine().state().step - before;
      done += n;
      particle_steps += n * control_->engine().state().grains.size();
      if (control_->finished()) start_wall_phase();
    } else {
      const std::size_t grains = channel_->state().grains.size() + (inflow_ ? inflow_->state().grains.size() : 0);
      const std::uint64_t n = step_wall(max_steps == 0 ? std::numeric_limits<std::uint64_t>::max() : max_steps - done);
      done += n;
      particle_steps += n * grains;
    }
    const std::uint64_t step = control_ ? control_->engine().state().step : channel_->state().step;
    if (callback && step % steps_for(config_.control.sample_interval, dt) == 0) {
      const double seconds = std::chrono::duration<double>(clock::now() - t0).count();
      speed_ = seconds > 0.0 ? static_cast<double>(particle_steps) / seconds : 0.0;
      double fraction = 1.0;
      if (progress_.phase == WallPhase::control && control_) {
        fraction = 0.2 * control_->engine().time() / (config_.control.max_transient + config_.control.averaging_time);
      } else if (progress_.phase == WallPhase::control) {
        const ReservoirFeedConfig& rc = config_.reservoir;
        const double end = progress_.section.phase == ChutePhase::transient
                               ? rc.control_max_transient + rc.control_averaging_time
                               : progress_.section.steady_time + rc.control_averaging_time;
        fraction = 0.4 * channel_->time() / end;
      } else if (progress_.phase != WallPhase::finished) {
        const double t = channel_->time() - progress_.wall_start_time;
        const double end = progress_.phase == WallPhase::transient
                               ? config_.max_transient + config_.averaging_time
                               : progress_.steady_time - progress_.wall_start_time + config_.averaging_time;
        const double control_share = control_ || inflow_ ? 0.2 : 0.4;
        fraction = control_share + (1.0 - control_share) * t / end;
      }
      callback(std::min(1.0, fraction), speed_);
    }
  }
  const double seconds = std::chrono::duration<double>(clock::now() - t0).count();
  if (seconds > 0.0) speed_ = static_cast<double>(particle_steps) / seconds;
}

std::uint64_t WallRunner::step_wall(std::uint64_t at_most) {
  // Nothing the scene does reads the channel between the sample, force-record and exchange steps, so the
  // channel takes the steps up to the next of them in one call: the same numbers as one step at a time (the
  // engine fuses each step's closing half kick into the next step's, in the same operations), with one pass
  // over the grains less per step. With the periodic inflow the ghosts follow the cell step by step inside
  // the call (step_with_inflow()). Only the stress fields read the per-pair forces, at the averaging's samples.
  const std::uint64_t now = channel_->state().step;
  auto to_next = [now](std::uint64_t every) { return every - now % every; };
  const std::uint64_t n =
      std::min({to_next(steps_per_sample_), to_next(steps_per_record_), to_next(steps_per_exchange_), at_most});
  const bool record = progress_.phase == WallPhase::averaging && (now + n) % steps_per_sample_ == 0;
  if (inflow_)
    step_with_inflow(n, record);
  else
    channel_->advance(n, record);
  const std::uint64_t step = channel_->state().step;
  const DemState& state = channel_->state();
  if (sample_observer_ && step % steps_per_sample_ == 0)
    sample_observer_({step, progress_.phase, state.grains, geometry_.base_grains, state.neighbors,
                      channel_->pair_forces(), record,
                      progress_.phase == WallPhase::control && config_.feed == WallFeed::reservoir
                          ? nullptr
                          : &state.segments.front().contacts});
  if (progress_.phase == WallPhase::control) {
    if (step % steps_per_sample_ == 0) {
      sample_section(state.grains, grains_held(), channel_->time());
      if (progress_.section.phase == ChutePhase::finished) insert_wall();
    }
  } else {
    if (step % steps_per_record_ == 0) record_force();
    if (step % steps_per_sample_ == 0)
      sample(state.grains, grains_held(), state.neighbors, channel_->pair_forces(), state.segments.front().contacts,
             channel_->time());
  }
  if (step % steps_per_exchange_ == 0) exchange();
  return n;
}

DemSetup WallRunner::inflow_setup() const {
  DemSetup s = chute_setup(config_.control);
  s.threads = 1;
  s.reorder_interval = 0;  // the channel's ghosts are the cell's grains by index
  return s;
}

void WallRunner::exchange() {
  const WallGeometry& g = geometry_;
  // In place: a copy of the state, or a new engine, at every exchange would reallocate every array each time.
  DemState& state = channel_->prescribed_state();
  Grains& cg = state.grains;
  const std::size_t first_free = g.base_grains + g.ghost_grains;
  bool changed = false;
  std::vector<std::uint8_t> keep(cg.size(), 1);
  if (config_.feed == WallFeed::periodic_cell) {
    absorb_crushed(state, keep);  // before the hand-over moves the ghosts the list was built with
    hand_over_ghosts(state, changed);
    keep.resize(cg.size(), 1);
  }
  const double d = config_.control.material.diameter;
  std::uint64_t removed = 0;
  for (std::size_t i = first_free; i < cg.size(); ++i) {
    if (!keep[i] || cg.x[i] > g.x_end || cg.x[i] < g.x0 || cg.z[i] < -5.0 * d) keep[i] = 0, ++removed;
  }
  if (removed > 0) {
    grains_remove(state, keep);
    progress_.grains_out += removed;
    changed = true;
  }
  if (config_.feed == WallFeed::reservoir) refill_reservoir(state, changed);
  if (changed) channel_->grains_changed();  // a fresh force evaluation on a new list
  const std::uint64_t held = grains_held();
  if (progress_.initial_grains + progress_.grains_in != progress_.grains_out + held)
    throw std::runtime_error(fmt::format("wall: mass balance broken at step {}: initial {} + in {} != out {} + held {}",
                                         channel_->state().step, progress_.initial_grains, progress_.grains_in,
                                         progress_.grains_out, held));
}

void WallRunner::record_force() {
  const SegmentWall& w = channel_->state().segments.front();
  WallSeries& s = progress_.series;
  const double t = channel_->time();
  const double interval = t - (s.time.empty() ? progress_.wall_start_time : s.time.back());
  const Eigen::Vector2d impulse = w.impulse - progress_.impulse_at_last_record;
  progress_.impulse_at_last_record = w.impulse;
  double sum = 0.0, largest = 0.0;
  for (const SegmentContactRecord& c : w.contacts) {
    sum += c.force_x;
    largest = std::max(largest, c.force_x);
  }
  add_force_record(t, impulse.x() / interval / geometry_.thickness, impulse.y() / interval / geometry_.thickness,
                   sum > 0.0 ? largest / sum : 0.0, static_cast<double>(w.contacts.size()));
  // The base's force for the budget, at every record of the averaging (25 times the samples by default).
  if (progress_.phase == WallPhase::averaging) add_bed_forces(channel_->state().grains, t);
}

void WallRunner::add_force_record(double t, double fn, double ft, double max_ratio, double contacts) {
  WallSeries& s = progress_.series;
  s.time.push_back(t);
  s.normal.push_back(fn);
  s.tangential.push_back(ft);
  s.max_ratio.push_back(max_ratio);
  s.contacts.push_back(contacts);
  if (progress_.phase == WallPhase::transient) {
    progress_.window_force_sum += fn;
    ++progress_.window_records;
  }
}

void WallRunner::add_bed_forces(const Grains& grains, double t) {
  grid_add_bed_forces(grid_block(t), field_grid(), grains, geometry_.base_grains);
}

GridFieldSums& WallRunner::grid_block(double t) {
  const auto block = static_cast<std::size_t>(
      std::max(0.0, std::floor((t - progress_.steady_time - 0.5 * config_.control.time_step) / progress_.grid_block_time)));
  while (progress_.grid_blocks.size() <= block) progress_.grid_blocks.emplace_back().resize(field_grid());
  return progress_.grid_blocks[block];
}

void WallRunner::sample(const Grains& cg, std::size_t held_grains, const NeighborList& neighbors,
                        const PairForces& pairs, const std::vector<SegmentContactRecord>& wall_contacts, double t) {
  const WallGeometry& g = geometry_;
  const std::size_t first_free = g.base_grains + g.ghost_grains;
  const double held = static_cast<double>(held_grains);
  double ke = 0.0;
  for (std::size_t i = first_free; i < cg.size(); ++i)
    ke += 0.5 * cg.mass[i] * (cg.vx[i] * cg.vx[i] + cg.vz[i] * cg.vz[i]);
  progress_.samples.time.push_back(t);
  progress_.samples.held.push_back(held);
  progress_.samples.kinetic_energy.push_back(held > 0.0 ? ke / held : 0.0);

  if (progress_.phase == WallPhase::transient) {
    progress_.window_held_sum += held;
    ++progress_.window_samples;
    const auto per_window = steps_for(config_.steady_window, config_.sample_interval);
    if (progress_.window_samples < per_window) return;
    progress_.window_force.push_back(progress_.window_force_sum / static_cast<double>(progress_.window_records));
    progress_.window_held.push_back(progress_.window_held_sum / static_cast<double>(progress_.window_samples));
    progress_.window_force_sum = progress_.window_held_sum = 0.0;
    progress_.window_records = progress_.window_samples = 0;
    const double tol = config_.steady_tolerance;
    // The held grain count is far less noisy than Fn: a fifth of the tolerance keeps a slowly growing
    // deposit from passing for steady.
    const bool steady = steady_verdict(progress_.window_force, tol, -1.0) == SteadyVerdict::steady &&
                        steady_verdict(progress_.window_held, 0.2 * tol, -1.0) == SteadyVerdict::steady;
    if (steady || t - progress_.wall_start_time >= config_.max_transient) {
      progress_.steady_reached = steady;
      progress_.steady_time = t;
      progress_.averaging_first_record = progress_.series.time.size();
      progress_.phase = WallPhase::averaging;
      const double d = config_.control.material.diameter;
      WallFieldSums& f = progress_.fields;
      f = empty_fields(g.z_base + g.wall_height + 2.0 * progress_.incoming.h1 + 10.0 * d);
      const double bin = config_.basal_bin_over_d * d;
      f.basal_bins = static_cast<std::size_t>(std::floor((g.x_wall - g.x_inlet) / bin)) +
                     static_cast<std::size_t>(std::ceil((g.x_outlet - g.x_wall) / bin));
      f.basal_fx.assign(f.basal_bins, 0.0);
      f.basal_fz.assign(f.basal_bins, 0.0);
      progress_.grid_blocks.clear();
      progress_.grid_block_time = config_.averaging_time / static_cast<double>(config_.blocks);
    }
    return;
  }
  if (progress_.phase != WallPhase::averaging) return;
  // Grid origins sit a whole number of cells (bins) upstream of the wall, so the wall is a cell boundary.
  const double d = config_.control.material.diameter, cell = config_.cell_over_d * d;
  WallFieldSums& f = progress_.fields;
  const FieldGrid grid = field_grid();
  add_grain_fields(f, cg, first_free, grid.x.min, cell);
  const double bin = config_.basal_bin_over_d * d;
  const double x_bins = g.x_wall - std::floor((g.x_wall - g.x_inlet) / bin) * bin;
  for (std::size_t i = 0; i < g.base_grains; ++i) {
    const long ib = static_cast<long>(std::floor((cg.x[i] - x_bins) / bin));
    if (ib < 0 || ib >= static_cast<long>(f.basal_bins)) continue;
    f.basal_fx[static_cast<std::size_t>(ib)] += cg.fx[i];
    f.basal_fz[static_cast<std::size_t>(ib)] += cg.fz[i];
  }
  // The stress fields, in blocks of grid_block_time (a resumed run that averages longer adds blocks).
  GridFieldSums& sums = grid_block(t);
  grid_accumulate(sums, grid, cg, g.base_grains, first_free, neighbors, pairs, t);
  for (const SegmentContactRecord& c : wall_contacts)
    if (cg.x[c.grain] < g.x_wall) sums.wall_fx += c.force_x;
  if (t >= progress_.steady_time + config_.averaging_time - 0.5 * config_.control.time_step)
    progress_.phase = WallPhase::finished;
}

WallResult WallRunner::result() const {
  WallResult r;
  const WallConfig& c = config_;
  const WallGeometry& g = geometry_;
  r.finished = finished();
  r.incoming = progress_.incoming;
  r.theta_deg = c.control.slope_deg;
  r.wall_height = g.wall_height;
  r.channel_upstream = g.x_wall - g.x_inlet;
  r.upstream_estimate = g.upstream_estimate;
  r.steady_reached = progress_.steady_reached;
  r.steady_time = progress_.steady_time;
  r.initial_grains = progress_.initial_grains;
  r.grains_in = progress_.grains_in;
  r.grains_out = progress_.grains_out;
  r.grains_absorbed = progress_.grains_absorbed;
  r.grains_held = grains_held();
  r.inflow_grains = g.ghost_grains;
  r.base_grains = g.base_grains;
  r.series = progress_.series;
  r.samples = progress_.samples;
  r.particle_steps_per_second = speed_;
  const double d = c.control.material.diameter;
  {
    const double m = grain_mass(d, c.control.material.density, c.control.material.shape);
    r.collision_time_over_dt =
        collision_figures(make_contact_law(c.control.contact), 0.5 * m).collision_time / c.control.time_step;
  }
  if (progress_.phase != WallPhase::finished) return r;

  const WallSeries& s = progress_.series;
  r.averaging_time = s.time.empty() ? 0.0 : s.time.back() - progress_.steady_time;
  const ForceStatistics forces = force_statistics(s, progress_.averaging_first_record, c.blocks);
  r.normal_force = forces.normal;
  r.tangential_force = forces.tangential;
  r.normal_force_ci = forces.normal_ci;
  r.tangential_force_ci = forces.tangential_ci;
  r.max_ratio_mean = forces.max_ratio_mean;
  r.max_ratio_std = forces.max_ratio_std;
  r.max_ratio_median = forces.max_ratio_median;
  r.max_ratio_p95 = forces.max_ratio_p95;

  const WallFieldSums& f = progress_.fields;
  const double cell = c.cell_over_d * d;
  const std::size_t nx_up = static_cast<std::size_t>(std::floor((g.x_wall - g.x_inlet) / cell));
  WallFields& out = r.fields;
  out = average_fields(f, cell, nx_up, g.z_base);
  DeadZone dead = measure_dead_zone(out, c.dead_velocity_ratio * progress_.incoming.u1, nx_up, g.z_base);
  out.dead = std::move(dead.dead);
  out.dead_height = std::move(dead.dead_height);
  r.dead_zone_length = dead.length;
  r.dead_zone_area = dead.area;
  r.dead_zone_height = dead.height;
  r.alpha_zm_deg = dead.alpha_zm_deg;
  r.alpha_zm_area_deg = dead.alpha_zm_area_deg;
  const FreeSurface surface = measure_free_surface(out, f, nx_up, dead.columns, g.wall_height);
  r.alpha_sl_deg = surface.alpha_sl_deg;
  r.h2 = surface.h2;
  r.alpha_deg = surface.alpha_deg;
  const double bin = c.basal_bin_over_d * d;
  const std::size_t nb_up = static_cast<std::size_t>(std::floor((g.x_wall - g.x_inlet) / bin));
  BasalFriction basal = measure_basal_friction(f, bin, nb_up, g.thickness, dead.length, c.friction_fit_degree);
  out.basal_x = std::move(basal.x);
  out.basal_friction = std::move(basal.friction);
  out.basal_normal_stress = std::move(basal.normal_stress);
  out.basal_shear_stress = std::move(basal.shear_stress);
  out.friction_fit = std::move(basal.fit);
  r.mu_zm = basal.mu_zm;
  measure_budget(r);
  // Did the obstacle's influence reach the inlet? A surface raised more than 5 % above the undisturbed depth
  // near it, or the dead zone within 5 d of it. The reservoir's outflow thins from H_r to h1 over the first
  // hundreds of d, so there only the dead zone's reach counts (within 50 d of the gate).
  const double L = dead.length;
  r.influence_reached_inlet =
      c.feed == WallFeed::reservoir
          ? L >= r.channel_upstream - 50.0 * d
          : L >= r.channel_upstream - 5.0 * d ||
                surface_height_near_inlet(out, nx_up, r.channel_upstream, d) > 1.05 * r.h_undisturbed;
  return r;
}

WallFieldSums WallRunner::empty_fields(double top) const {
  const WallGeometry& g = geometry_;
  const double cell = config_.cell_over_d * config_.control.material.diameter;
  WallFieldSums f;
  f.nx = static_cast<std::size_t>(std::floor((g.x_wall - g.x_inlet) / cell)) +
         static_cast<std::size_t>(std::ceil((g.x_outlet - g.x_wall) / cell));
  f.nz = static_cast<std::size_t>(std::ceil(top / cell));
  for (std::vector<double>* v : {&f.area, &f.mass, &f.mom_x, &f.mom_z}) v->assign(f.nx * f.nz, 0.0);
  return f;
}

FieldGrid WallRunner::field_grid() const {
  const WallGeometry& g = geometry_;
  const double cell = config_.cell_over_d * config_.control.material.diameter;
  FieldGrid grid;
  grid.x = {g.x_wall - std::floor((g.x_wall - g.x_inlet) / cell) * cell, cell, progress_.fields.nx};
  grid.z = {0.0, cell, progress_.fields.nz};
  grid.thickness = g.thickness;
  return grid;
}

void WallRunner::measure_budget(WallResult& r) const {
  const WallConfig& c = config_;
  const WallGeometry& g = geometry_;
  const std::vector<GridFieldSums>& blocks = progress_.grid_blocks;
  r.h_undisturbed = progress_.incoming.h1;
  if (blocks.empty()) return;
  const double d = c.control.material.diameter, theta = c.control.slope_deg * M_PI / 180.0;
  r.grid = field_grid();
  const FieldGrid& grid = r.grid;
  const double cell = grid.x.width;
  const std::size_t nx_up = static_cast<std::size_t>(std::llround((g.x_wall - grid.x.min) / cell));
  const GridFieldSums all = grid_sum(blocks);
  r.grid_fields = grid_means(all, grid);
  r.grid_surface = column_surface_heights(r.grid_fields, grid, g.z_base);
  // S1: 5 d upstream of the influence zone, at least 10 d from the inlet (the inflow pins the depth there).
  const auto margin = static_cast<std::size_t>(std::ceil(5.0 * d / cell));
  const auto inlet = static_cast<std::size_t>(std::ceil(10.0 * d / cell));
  // The undisturbed depth: the control h1, unless the channel carries a uniform flow of another depth (more
  // than the influence test's 2 % apart) over 200 d starting 100 d from the inlet, past the flow's adjustment
  // from the cell's depth (40-80 d at 16 deg); uniform: a line fitted there changes by less than that 2 %.
  const auto uniform_first = static_cast<std::size_t>(std::ceil(100.0 * d / cell));
  const auto uniform_count = static_cast<std::size_t>(std::llround(200.0 * d / cell));
  const double control_h1 = progress_.incoming.h1;
  const double h_uniform =
      c.feed == WallFeed::periodic_cell && uniform_first + uniform_count <= nx_up
          ? channel_uniform_depth(r.grid_surface, uniform_first, uniform_count, kUndisturbedTolerance)
          : 0.0;
  r.h_undisturbed =
      h_uniform > 0.0 && std::abs(h_uniform / control_h1 - 1.0) > kUndisturbedTolerance ? h_uniform : control_h1;
  if (progress_.wall_free_fields.samples > 0)
    r.wall_free_surface = average_fields(progress_.wall_free_fields, cell, nx_up, g.z_base).surface_height;
  if (!r.wall_free_surface.empty()) r.h_undisturbed = 0.0;  // the wall-free surface is the reference instead
  r.influence = measure_influence_zone(r.grid_surface, nx_up, cell, r.h_undisturbed, margin, inlet, r.wall_free_surface);
  const auto dead_columns = static_cast<std::size_t>(std::llround(r.dead_zone_length / cell));
  const std::size_t paper_line = nx_up > dead_columns ? nx_up - dead_columns : 0;
  r.s1_x = (static_cast<double>(r.influence.line_in) - static_cast<double>(nx_up)) * cell;
  r.s1_paper_x = (static_cast<double>(paper_line) - static_cast<double>(nx_up)) * cell;
  const double z_top = g.z_base + g.wall_height, gravity = c.control.gravity;
  // S1 over the 10 d of undisturbed flow upstream of line_in (not within 10 d of the inlet): see
  // momentum_budget_over_lines().
  const auto window = static_cast<std::size_t>(std::ceil(10.0 * d / cell));
  const std::size_t first_in = std::max(r.influence.line_in >= window - 1 ? r.influence.line_in - (window - 1) : 0, inlet);
  const std::size_t last_in = std::max(r.influence.line_in, first_in);
  r.s1_first_x = (static_cast<double>(first_in) - static_cast<double>(nx_up)) * cell;
  r.budget = momentum_budget_over_lines(all, grid, first_in, last_in, nx_up, z_top, gravity, theta);
  r.budget_paper = momentum_budget(all, grid, paper_line, nx_up, z_top, gravity, theta);
  // Intervals over the blocks (the last one counts only when it is whole).
  std::vector<double> fn_paper;
  std::vector<MomentumBudget> per_block;
  std::vector<GridFields> means;
  for (const GridFieldSums& b : blocks) {
    if (b.samples + 1 < blocks.front().samples) continue;
    per_block.push_back(momentum_budget_over_lines(b, grid, first_in, last_in, nx_up, z_top, gravity, theta));
    fn_paper.push_back(momentum_budget(b, grid, paper_line, nx_up, z_top, gravity, theta).wall_force);
    means.push_back(grid_means(b, grid));
  }
  r.budget_blocks = per_block.size();
  r.budget_paper_ci = block_interval(fn_paper).ci;
  using Term = double MomentumBudget::*;
  for (Term t : {&MomentumBudget::flux_in, &MomentumBudget::stress_in, &MomentumBudget::flux_out,
                 &MomentumBudget::stress_out, &MomentumBudget::weight, &MomentumBudget::basal_shear,
                 &MomentumBudget::momentum_change, &MomentumBudget::bed_normal_load, &MomentumBudget::weight_normal,
                 &MomentumBudget::wall_force, &MomentumBudget::wall_force_sampled}) {
    std::vector<double> v;
    for (const MomentumBudget& b : per_block) v.push_back(b.*t);
    r.budget_term_ci.*t = block_interval(v).ci;
  }
  GridFields& ci = r.grid_fields_ci;
  const std::size_t n = grid.cells();
  using Member = std::vector<double> GridFields::*;
  for (Member m : {&GridFields::sigma_xx, &GridFields::sigma_zz, &GridFields::tau_xz, &GridFields::momentum_flux_xx,
                   &GridFields::momentum_flux_xz}) {
    (ci.*m).assign(n, 0.0);
    std::vector<double> v(means.size());
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t b = 0; b < means.size(); ++b) v[b] = (means[b].*m)[k];
      (ci.*m)[k] = block_interval(v).ci;
    }
  }
  // The flow reaching the wall: the same 10 d upstream of S1.
  r.channel_flow = measure_channel_flow(all, grid, r.grid_surface, std::min(first_in, r.influence.line_in),
                                        std::max(r.influence.line_in, first_in + 1));
  r.mu_dead_zone = load_weighted_friction(all, paper_line, nx_up);
  const auto infl_columns = static_cast<std::size_t>(std::llround(r.influence.length / cell));
  r.mu_influence_zone = load_weighted_friction(all, nx_up > infl_columns ? nx_up - infl_columns : 0, nx_up);
  r.h2_normal = r.h2 * std::cos(r.alpha_deg * M_PI / 180.0);
}

}  // namespace wallforce::dem
