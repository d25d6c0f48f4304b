#include "dem/wall_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "dem/grain_exchange.hpp"

namespace wallforce::dem {

namespace {

void require(bool ok, const char* key, double value, const char* range) {
  if (!ok) throw std::invalid_argument(fmt::format("key '{}' = {} must be in {}", key, value, range));
}

constexpr double kDeg = M_PI / 180.0;
constexpr double kOccupied = 0.3;  // phi_2D above which a field cell holds material (dense flow ~0.8)

std::uint64_t steps_for(double interval, double dt) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / dt)));
}

// Least-squares polynomial of degree `degree` through (x, y), lowest power first.
std::vector<double> polynomial_fit(const std::vector<double>& x, const std::vector<double>& y, int degree) {
  const int n = static_cast<int>(x.size());
  degree = std::min(degree, n - 1);
  if (degree < 0) return {};
  Eigen::MatrixXd a(n, degree + 1);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    double p = 1.0;
    for (int k = 0; k <= degree; ++k) a(i, k) = p, p *= x[i];
    b(i) = y[i];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  return std::vector<double>(c.data(), c.data() + c.size());
}

double polynomial_value(const std::vector<double>& c, double x) {
  double v = 0.0;
  for (std::size_t k = c.size(); k-- > 0;) v = v * x + c[k];
  return v;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

double student_t_975(std::size_t nu) {
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (nu == 0) return 0.0;
  if (nu <= 30) return table[nu - 1];
  return 1.95996 + 2.4 / static_cast<double>(nu);  // within 0.2 % of the exact quantile above 30
}

void wall_validate(const WallConfig& c) {
  wall_parameters().check(c);  // every single key's range, named as in a scene
  chute_validate(c.control);
  require(c.theta_min_deg < c.control.slope_deg, "wall_dem.theta_min_deg", c.theta_min_deg, "(0, slope.theta_deg)");
  require(c.upstream_max_over_d >= c.upstream_min_over_d, "wall_dem.upstream_max_over_d", c.upstream_max_over_d,
          "[wall_dem.upstream_min_over_d, inf)");
  const double dt = c.control.time_step;
  require(c.exchange_interval >= dt, "wall_dem.exchange_interval_s", c.exchange_interval, "[dem.time_step_s, inf)");
  require(c.force_interval >= dt, "wall_dem.force_interval_s", c.force_interval, "[dem.time_step_s, inf)");
  require(c.sample_interval >= c.force_interval, "wall_dem.sample_interval_s", c.sample_interval,
          "[wall_dem.force_interval_s, inf)");
  require(c.steady_window >= c.sample_interval, "wall_dem.steady_window_s", c.steady_window,
          "[wall_dem.sample_interval_s, inf)");
  require(c.averaging_time >= c.sample_interval, "wall_dem.averaging_time_s", c.averaging_time,
          "[wall_dem.sample_interval_s, inf)");
  require(c.averaging_time >= static_cast<double>(c.blocks) * c.force_interval, "wall_dem.averaging_time_s",
          c.averaging_time, "[wall_dem.blocks * wall_dem.force_interval_s, inf)");
  if (c.feed != WallFeed::reservoir) return;
  const ReservoirFeedConfig& r = c.reservoir;
  require(r.fill_over_d > r.aperture_over_d, "wall_reservoir.fill_over_d", r.fill_over_d,
          "(wall_reservoir.aperture_over_d, inf)");
  require(r.channel_over_d > r.wall_at_over_d + c.downstream_over_d, "wall_reservoir.channel_over_d", r.channel_over_d,
          "(wall_reservoir.wall_at_over_d + wall_dem.downstream_over_d, inf)");
  require(r.section_width_over_d < r.wall_at_over_d, "wall_reservoir.section_width_over_d", r.section_width_over_d,
          "[4, wall_reservoir.wall_at_over_d)");
  require(r.control_averaging_time >= c.sample_interval, "wall_reservoir.control_averaging_time_s",
          r.control_averaging_time, "[wall_dem.sample_interval_s, inf)");
  require(r.control_averaging_time >= static_cast<double>(c.control.blocks) * c.sample_interval,
          "wall_reservoir.control_averaging_time_s", r.control_averaging_time,
          "[chute.blocks * wall_dem.sample_interval_s, inf)");
}

DemSetup wall_channel_setup(const WallConfig& c, const WallGeometry& g) {
  DemSetup s = chute_setup(c.control);
  // Never wraps: every grain lies in [0, x_end + pad] and the period is twice that.
  s.length_x = 2.0 * (std::max(g.x_outlet, g.x_end) + g.x0);
  return s;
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
  if (config_.feed == WallFeed::periodic_cell) inflow_.emplace(chute_setup(config_.control), std::move(cp.inflow));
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

void WallRunner::start_wall_phase() {
  const ChuteResult cr = control_->result();
  IncomingFlow& in = progress_.incoming;
  in.steady_reached = cr.steady_reached;
  in.u1 = cr.mean_velocity.mean, in.u1_se = cr.mean_velocity.standard_error;
  in.h1 = cr.flow_depth.mean, in.h1_se = cr.flow_depth.standard_error;
  in.phi1 = cr.phi_3d_bulk.mean, in.phi1_se = cr.phi_3d_bulk.standard_error;
  in.inertial_number = cr.inertial_number.mean, in.inertial_number_se = cr.inertial_number.standard_error;
  in.averaging_time = cr.averaging_time;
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
  inflow_.emplace(chute_setup(config_.control), std::move(cp.dem));
  channel_.emplace(wall_channel_setup(config_, geometry_), std::move(channel));
}

std::uint64_t WallRunner::step_wall(std::uint64_t at_most) {
  if (!inflow_) {
    // Without a periodic inflow nothing happens between the sample, force-record and exchange steps, so the
    // channel takes the steps up to the next of them in one call: the same numbers as one step at a time
    // (the engine fuses each step's closing half kick into the next step's, in the same operations), with one
    // pass over the grains less per step. No scene reads the per-pair forces, so none are recorded.
    const std::uint64_t now = channel_->state().step;
    auto to_next = [now](std::uint64_t every) { return every - now % every; };
    const std::uint64_t n =
        std::min({to_next(steps_per_sample_), to_next(steps_per_record_), to_next(steps_per_exchange_), at_most});
    channel_->advance(n, false);
    const std::uint64_t step = channel_->state().step;
    if (progress_.phase == WallPhase::control) {
      if (step % steps_per_sample_ == 0) sample_section();
    } else {
      if (step % steps_per_record_ == 0) record_force();
      if (step % steps_per_sample_ == 0) sample();
    }
    if (step % steps_per_exchange_ == 0) exchange();
    return n;
  }
  const double dt = config_.control.time_step;
  const WallGeometry& g = geometry_;
  inflow_->advance(1, false);
  const Grains& pg = inflow_->state().grains;
  Grains& cg = channel_->prescribed_state().grains;
  const std::size_t nb = g.inflow_base_grains, cb = g.base_grains;
  // Ghost velocities: the periodic grains' displacement over this step, so that the channel's drift brings
  // each ghost onto its grain's new position; the channel's forces then see the same half-step velocity.
  for (std::size_t j = 0; j < g.ghost_grains; ++j) {
    const std::size_t i = nb + j, c = cb + j;
    const double x_old = cg.x[c] - g.x0 - progress_.crossed[j] * g.cell_length;
    if (pg.x[i] < x_old - 0.5 * g.cell_length) ++progress_.crossed[j];  // left the cell at x = L_p
    if (pg.x[i] > x_old + 0.5 * g.cell_length) --progress_.crossed[j];  // stepped back across x = 0
    const double x_new = g.x0 + pg.x[i] + progress_.crossed[j] * g.cell_length;
    cg.vx[c] = (x_new - cg.x[c]) / dt;
    cg.vz[c] = (pg.z[i] - cg.z[c]) / dt;
    cg.omega[c] = pg.omega[i];
  }
  channel_->advance(1, false);
  Grains& cg2 = channel_->prescribed_state().grains;
  for (std::size_t j = 0; j < g.ghost_grains; ++j) {
    const std::size_t i = nb + j, c = cb + j;
    cg2.x[c] = g.x0 + pg.x[i] + progress_.crossed[j] * g.cell_length;
    cg2.z[c] = pg.z[i];
  }
  const std::uint64_t step = channel_->state().step;
  if (step % steps_per_record_ == 0) record_force();
  if (step % steps_per_sample_ == 0) sample();
  if (step % steps_per_exchange_ == 0) exchange();
  return 1;
}

void WallRunner::exchange() {
  const WallGeometry& g = geometry_;
  DemState state = channel_->state();
  Grains& cg = state.grains;
  const std::size_t nb = g.inflow_base_grains, cb = g.base_grains, first_free = cb + g.ghost_grains;
  bool changed = false;
  for (std::size_t j = 0; j < g.ghost_grains; ++j) {
    const Grains& pg = inflow_->state().grains;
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
  const double d = config_.control.material.diameter;
  std::vector<std::uint8_t> keep(cg.size(), 1);
  std::uint64_t removed = 0;
  for (std::size_t i = first_free; i < cg.size(); ++i) {
    if (cg.x[i] > g.x_end || cg.x[i] < g.x0 || cg.z[i] < -5.0 * d) keep[i] = 0, ++removed;
  }
  if (removed > 0) {
    grains_remove(state, keep);
    progress_.grains_out += removed;
    changed = true;
  }
  if (config_.feed == WallFeed::reservoir) refill_reservoir(state, changed);
  if (changed) {
    state.forces_current = false;  // grains were added: a fresh force evaluation on the new list
    channel_.emplace(wall_channel_setup(config_, geometry_), std::move(state));
  }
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
  const double fn = impulse.x() / interval / geometry_.thickness;
  s.time.push_back(t);
  s.normal.push_back(fn);
  s.tangential.push_back(impulse.y() / interval / geometry_.thickness);
  s.max_ratio.push_back(sum > 0.0 ? largest / sum : 0.0);
  s.contacts.push_back(static_cast<double>(w.contacts.size()));
  if (progress_.phase == WallPhase::transient) {
    progress_.window_force_sum += fn;
    ++progress_.window_records;
  }
}

void WallRunner::sample() {
  const Grains& cg = channel_->state().grains;
  const WallGeometry& g = geometry_;
  const double t = channel_->time();
  const std::size_t first_free = g.base_grains + g.ghost_grains;
  const double held = static_cast<double>(grains_held());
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
      const double d = config_.control.material.diameter, cell = config_.cell_over_d * d;
      WallFieldSums& f = progress_.fields;
      f.nx = static_cast<std::size_t>(std::floor((g.x_wall - g.x_inlet) / cell)) +
             static_cast<std::size_t>(std::ceil((g.x_outlet - g.x_wall) / cell));
      f.nz = static_cast<std::size_t>(std::ceil((g.z_base + g.wall_height + 2.0 * progress_.incoming.h1 + 10.0 * d) / cell));
      for (std::vector<double>* v : {&f.area, &f.mass, &f.mom_x, &f.mom_z}) v->assign(f.nx * f.nz, 0.0);
      const double bin = config_.basal_bin_over_d * d;
      f.basal_bins = static_cast<std::size_t>(std::floor((g.x_wall - g.x_inlet) / bin)) +
                     static_cast<std::size_t>(std::ceil((g.x_outlet - g.x_wall) / bin));
      f.basal_fx.assign(f.basal_bins, 0.0);
      f.basal_fz.assign(f.basal_bins, 0.0);
    }
    return;
  }
  if (progress_.phase != WallPhase::averaging) return;
  // Grid origins sit a whole number of cells (bins) upstream of the wall, so the wall is a cell boundary.
  const double d = config_.control.material.diameter, cell = config_.cell_over_d * d;
  WallFieldSums& f = progress_.fields;
  const double x_grid = g.x_wall - std::floor((g.x_wall - g.x_inlet) / cell) * cell;
  for (std::size_t i = first_free; i < cg.size(); ++i) {
    const long ix = static_cast<long>(std::floor((cg.x[i] - x_grid) / cell));
    const long iz = static_cast<long>(std::floor(cg.z[i] / cell));
    if (ix < 0 || iz < 0 || ix >= static_cast<long>(f.nx) || iz >= static_cast<long>(f.nz)) continue;
    const std::size_t k = static_cast<std::size_t>(iz) * f.nx + static_cast<std::size_t>(ix);
    f.area[k] += M_PI * cg.radius[i] * cg.radius[i];
    f.mass[k] += cg.mass[i];
    f.mom_x[k] += cg.mass[i] * cg.vx[i];
    f.mom_z[k] += cg.mass[i] * cg.vz[i];
  }
  const double bin = config_.basal_bin_over_d * d;
  const double x_bins = g.x_wall - std::floor((g.x_wall - g.x_inlet) / bin) * bin;
  for (std::size_t i = 0; i < g.base_grains; ++i) {
    const long ib = static_cast<long>(std::floor((cg.x[i] - x_bins) / bin));
    if (ib < 0 || ib >= static_cast<long>(f.basal_bins)) continue;
    f.basal_fx[static_cast<std::size_t>(ib)] += cg.fx[i];
    f.basal_fz[static_cast<std::size_t>(ib)] += cg.fz[i];
  }
  ++f.samples;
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
  r.grains_held = grains_held();
  r.inflow_grains = g.ghost_grains;
  r.base_grains = g.base_grains;
  r.series = progress_.series;
  r.samples = progress_.samples;
  r.particle_steps_per_second = speed_;
  {
    const double d = c.control.material.diameter;
    const double m = grain_mass(d, c.control.material.density, c.control.material.shape);
    r.collision_time_over_dt =
        collision_figures(make_contact_law(c.control.contact), 0.5 * m).collision_time / c.control.time_step;
  }
  if (progress_.phase != WallPhase::finished) return r;

  const WallSeries& s = progress_.series;
  const std::size_t first = progress_.averaging_first_record;
  r.averaging_time = s.time.empty() ? 0.0 : s.time.back() - progress_.steady_time;
  const std::vector<double> fn(s.normal.begin() + static_cast<long>(first), s.normal.end());
  const std::vector<double> ft(s.tangential.begin() + static_cast<long>(first), s.tangential.end());
  r.normal_force = block_average(fn, c.blocks);
  r.tangential_force = block_average(ft, c.blocks);
  const double t_q = student_t_975(c.blocks - 1);
  r.normal_force_ci = t_q * r.normal_force.standard_error;
  r.tangential_force_ci = t_q * r.tangential_force.standard_error;
  std::vector<double> ratios;
  for (std::size_t k = first; k < s.max_ratio.size(); ++k)
    if (s.max_ratio[k] > 0.0) ratios.push_back(s.max_ratio[k]);
  if (!ratios.empty()) {
    r.max_ratio_mean = std::accumulate(ratios.begin(), ratios.end(), 0.0) / static_cast<double>(ratios.size());
    double var = 0.0;
    for (double x : ratios) var += (x - r.max_ratio_mean) * (x - r.max_ratio_mean);
    r.max_ratio_std = std::sqrt(var / static_cast<double>(ratios.size()));
    r.max_ratio_median = quantile(ratios, 0.5);
    r.max_ratio_p95 = quantile(ratios, 0.95);
  }

  // Fields, relative to the wall foot (x < 0 upstream) and the bed (z above z_base).
  const WallFieldSums& f = progress_.fields;
  const double d = c.control.material.diameter, cell = c.cell_over_d * d;
  WallFields& out = r.fields;
  out.nx = f.nx, out.nz = f.nz, out.cell = cell;
  const std::size_t nx_up = static_cast<std::size_t>(std::floor((g.x_wall - g.x_inlet) / cell));
  for (std::size_t ix = 0; ix < f.nx; ++ix) out.x.push_back((static_cast<double>(ix) - static_cast<double>(nx_up) + 0.5) * cell);
  for (std::size_t iz = 0; iz < f.nz; ++iz) out.z.push_back((static_cast<double>(iz) + 0.5) * cell - g.z_base);
  const double samples = static_cast<double>(std::max<std::uint64_t>(f.samples, 1));
  const double v_t = c.dead_velocity_ratio * progress_.incoming.u1;
  out.phi_2d.resize(f.nx * f.nz);
  out.velocity_x.resize(f.nx * f.nz);
  out.velocity_z.resize(f.nx * f.nz);
  out.dead.resize(f.nx * f.nz);
  for (std::size_t k = 0; k < f.nx * f.nz; ++k) {
    out.phi_2d[k] = f.area[k] / (samples * cell * cell);
    out.velocity_x[k] = f.mass[k] > 0.0 ? f.mom_x[k] / f.mass[k] : 0.0;
    out.velocity_z[k] = f.mass[k] > 0.0 ? f.mom_z[k] / f.mass[k] : 0.0;
    out.dead[k] = out.phi_2d[k] > kOccupied && std::hypot(out.velocity_x[k], out.velocity_z[k]) < v_t ? 1.0 : 0.0;
  }
  ProfileGrid column_grid;
  column_grid.z_min = 0.0;
  column_grid.bin_width = cell;
  column_grid.bins = f.nz;
  out.surface_height.resize(f.nx);
  out.dead_height.resize(f.nx);
  for (std::size_t ix = 0; ix < f.nx; ++ix) {
    std::vector<double> phi(f.nz);
    for (std::size_t iz = 0; iz < f.nz; ++iz) phi[iz] = out.phi_2d[iz * f.nx + ix];
    out.surface_height[ix] = flow_depth(phi, column_grid, g.z_base);
    // Dead height: the highest dead cell with no moving material below it. Cells the time average leaves
    // nearly empty (phi_2D <= 0.3: centre binning in a locally ordered packing) do not interrupt it.
    std::size_t top = 0;
    for (std::size_t iz = 0; iz < f.nz; ++iz) {
      const std::size_t k = iz * f.nx + ix;
      if (out.dead[k] > 0.0) top = iz + 1;
      else if (out.phi_2d[k] > kOccupied) break;
    }
    out.dead_height[ix] = top > 0 ? std::max(0.0, static_cast<double>(top) * cell - g.z_base) : 0.0;
  }
  // Dead zone: the columns upstream of the wall with a dead cell above the bed, contiguous from the wall
  // up to gaps of two columns (its thin upstream tail flickers in the time average).
  std::size_t dead_columns = 0, gap = 0;
  for (std::size_t ix = nx_up; ix-- > 0;) {
    if (out.dead_height[ix] <= 0.0) {
      if (++gap > 2) break;
      continue;
    }
    dead_columns = nx_up - ix;
    gap = 0;
  }
  for (std::size_t ix = nx_up - dead_columns; ix < nx_up; ++ix) r.dead_zone_area += out.dead_height[ix] * cell;
  const double L = static_cast<double>(dead_columns) * cell;
  r.dead_zone_length = L;
  // alpha_zm: the paper's triangle (Fig. 5) of length L and the dead height at the wall (largest of the three
  // columns next to it), tan = h_dz / L;
  // the triangle of the same length and area is kept beside it (the dead zone is not a triangle).
  for (std::size_t ix = nx_up - std::min<std::size_t>(dead_columns, 3); ix < nx_up; ++ix)
    r.dead_zone_height = std::max(r.dead_zone_height, out.dead_height[ix]);
  r.alpha_zm_deg = L > 0.0 ? std::atan(r.dead_zone_height / L) / kDeg : 0.0;
  r.alpha_zm_area_deg = L > 0.0 ? std::atan(2.0 * r.dead_zone_area / (L * L)) / kDeg : 0.0;
  // Free-surface angle: least-squares line of h(x) over the influence zone [-L, 0) (at least 3 columns).
  {
    const std::size_t n = std::min(nx_up, std::max<std::size_t>(dead_columns, 3));
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = nx_up - n; k < nx_up; ++k) {
      sx += out.x[k], sy += out.surface_height[k], sxx += out.x[k] * out.x[k], sxy += out.x[k] * out.surface_height[k];
    }
    const double nn = static_cast<double>(n);
    const double den = nn * sxx - sx * sx;
    r.alpha_sl_deg = den > 0.0 ? std::atan((nn * sxy - sx * sy) / den) / kDeg : 0.0;
  }
  if (nx_up > 0) r.h2 = std::max(0.0, out.surface_height[nx_up - 1] - g.wall_height);
  {
    double px = 0.0, pz = 0.0;
    for (std::size_t ix = nx_up >= 2 ? nx_up - 2 : 0; ix < nx_up; ++ix)
      for (std::size_t iz = 0; iz < f.nz; ++iz)
        if (out.z[iz] > g.wall_height) px += f.mom_x[iz * f.nx + ix], pz += f.mom_z[iz * f.nx + ix];
    r.alpha_deg = px != 0.0 || pz != 0.0 ? std::atan2(pz, px) / kDeg : 0.0;
  }
  // Basal friction tau/sigma along x, its polynomial over [-L, 0) in xi = x / L, and mu_zm = P(-1/3).
  const double bin = c.basal_bin_over_d * d;
  const std::size_t nb_up = static_cast<std::size_t>(std::floor((g.x_wall - g.x_inlet) / bin));
  std::vector<double> xi, mu;
  for (std::size_t b = 0; b < f.basal_bins; ++b) {
    const double x = (static_cast<double>(b) - static_cast<double>(nb_up) + 0.5) * bin;
    const double area = samples * bin * g.thickness;
    const double tau = f.basal_fx[b] / area, sigma = -f.basal_fz[b] / area;
    out.basal_x.push_back(x);
    out.basal_shear_stress.push_back(tau);
    out.basal_normal_stress.push_back(sigma);
    out.basal_friction.push_back(sigma > 0.0 ? tau / sigma : 0.0);
    if (L > 0.0 && x >= -L && x < 0.0 && sigma > 0.0) xi.push_back(x / L), mu.push_back(tau / sigma);
  }
  out.friction_fit = polynomial_fit(xi, mu, c.friction_fit_degree);
  r.mu_zm = out.friction_fit.empty() ? 0.0 : polynomial_value(out.friction_fit, -1.0 / 3.0);
  // Did the obstacle's influence reach the inlet? The inflow pins h1 at the inlet itself, so look 10-20 d
  // downstream of it: a surface raised more than 5 % above h1 there, or the dead zone within 5 d of the inlet.
  double inlet_height = 0.0;
  std::size_t inlet_columns = 0;
  for (std::size_t k = 0; k < nx_up; ++k) {
    const double from_inlet = (static_cast<double>(k) + 0.5) * cell - (r.channel_upstream - static_cast<double>(nx_up) * cell);
    if (from_inlet >= 10.0 * d && from_inlet <= 20.0 * d) inlet_height += out.surface_height[k], ++inlet_columns;
  }
  if (inlet_columns > 0) inlet_height /= static_cast<double>(inlet_columns);
  // The reservoir's outflow thins from H_r to h1 over the first hundreds of d, so there only the dead zone's
  // reach counts (within 50 d of the gate).
  r.influence_reached_inlet = c.feed == WallFeed::reservoir
                                  ? L >= r.channel_upstream - 50.0 * d
                                  : L >= r.channel_upstream - 5.0 * d || inlet_height > 1.05 * progress_.incoming.h1;
  return r;
}

}  // namespace wallforce::dem
