#include "dem/chute_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "core/inertial_number.hpp"

namespace wallforce::dem {

namespace {

void require(bool ok, const char* key, double value, const char* range) {
  if (!ok) throw std::invalid_argument(fmt::format("key '{}' = {} must be in {}", key, value, range));
}

double slope_rad(const ChuteConfig& c) { return c.slope_deg * M_PI / 180.0; }

double z_base(const ChuteConfig& c) { return 0.5 * c.material.diameter; }

// Block means of several series over [first, end), then f(block means) per block, then mean and SE.
template <class F>
MeanWithError block_function(const std::vector<const std::vector<double>*>& series, std::size_t first,
                             std::size_t blocks, F&& f) {
  const std::size_t n = series.front()->size() - first;
  const std::size_t per = n / blocks;
  std::vector<double> values;
  if (per == 0) return {};
  for (std::size_t b = 0; b < blocks; ++b) {
    std::vector<double> means;
    for (const std::vector<double>* s : series) {
      double sum = 0.0;
      for (std::size_t k = 0; k < per; ++k) sum += (*s)[first + b * per + k];
      means.push_back(sum / static_cast<double>(per));
    }
    values.push_back(f(means));
  }
  return block_average(values, blocks);
}

}  // namespace

const ParameterTable<ChuteConfig>& chute_parameters() {
  static const ParameterTable<ChuteConfig> table = [] {
    ParameterTable<ChuteConfig> t;
    t.include(grain_material_parameters(), [](auto& c) -> auto& { return c.material; })
        .include(base_roughness_parameters(), [](auto& c) -> auto& { return c.base; })
        .include(contact_target_parameters(), [](auto& c) -> auto& { return c.contact; })
        .external_real("slope.theta_deg", [](auto& c) -> auto& { return c.slope_deg; })
        .external_real("slope.gravity_m_s2", [](auto& c) -> auto& { return c.gravity; })
        .real("dem.time_step_s", "s", [](auto& c) -> auto& { return c.time_step; }, Range::positive(),
              "DEM time step (paper: 4e-6 s); must resolve the binary collision time, the run states t_c/dt")
        .integer("dem.threads", [](auto& c) -> auto& { return c.threads; }, Range::closed(1, 256),
                 "OpenMP threads (results identical for any count)")
        .integer("dem.reorder_interval_steps", [](auto& c) -> auto& { return c.reorder_interval; }, Range::at_least(0),
                 "steps between renumberings of the mobile grains in space, so that grains near in space are near in "
                 "memory (0: never); it reorders every force sum, so runs with different values differ in the last "
                 "bits, then chaotically")
        .integer("dem.min_grains_per_thread", [](auto& c) -> auto& { return c.min_grains_per_thread; },
                 Range::at_least(1), "a run takes at most one thread per this many grains (speed only)")
        .integer("dem.seed", [](auto& c) -> auto& { return c.seed; }, Range::at_least(0),
                 "random seed of grain sizes, positions and initial velocities")
        .real("dem.skin_over_d", "1", [](auto& c) -> auto& { return c.skin_over_d; }, Range::positive(),
              "Verlet skin of the neighbour list, in d: speed only, results identical for any skin (every touching pair "
              "is listed, and pairs act in the list's fixed order); larger for fast flows (wall scene: 0.8)")
        .real("dem.max_overlap_ratio", "1", [](auto& c) -> auto& { return c.max_overlap_ratio; }, Range::open(0.0, 1.0),
              "an overlap above this fraction of the radii sum stops the run (dt or kn do not resolve contacts)")
        .real("chute.length_over_d", "1", [](auto& c) -> auto& { return c.length_over_d; }, Range::at_least(10.0),
              "periodic length of the chute, in d")
        .real("chute.depth_over_d", "1", [](auto& c) -> auto& { return c.depth_over_d; }, Range::positive(),
              "target flow depth h/d (when grain_count = 0)")
        .integer("chute.grain_count", [](auto& c) -> auto& { return c.grain_count; }, Range::at_least(0),
                 "flowing grains; 0: from depth_over_d")
        .real("chute.sample_interval_s", "s", [](auto& c) -> auto& { return c.sample_interval; }, Range::positive(),
              "time between samples of the flow")
        .real("chute.steady_window_s", "s", [](auto& c) -> auto& { return c.steady_window; }, Range::positive(),
              "window of the steady-state test")
        .real("chute.steady_tolerance", "1", [](auto& c) -> auto& { return c.steady_tolerance; }, Range::positive(),
              "relative drift of the kinetic energy allowed for a steady state")
        .real("chute.max_transient_s", "s", [](auto& c) -> auto& { return c.max_transient; }, Range::at_least(0.0),
              "give up waiting for a steady state after this simulated time")
        .real("chute.averaging_time_s", "s", [](auto& c) -> auto& { return c.averaging_time; }, Range::positive(),
              "simulated time averaged once steady")
        .integer("chute.blocks", [](auto& c) -> auto& { return c.blocks; }, Range::at_least(2),
                 "blocks of the block-averaged standard errors")
        .real("chute.bin_width_over_d", "1", [](auto& c) -> auto& { return c.bin_width_over_d; }, Range::positive(),
              "width of the depth-profile bins, in d");
    return t;
  }();
  return table;
}

void chute_validate(const ChuteConfig& c) {
  chute_parameters().check(c);
  make_contact_law(c.contact);  // e against the damping law
  require(c.slope_deg > 0.0 && c.slope_deg < 90.0, "slope.theta_deg", c.slope_deg, "(0, 90)");
  require(c.gravity > 0.0, "slope.gravity_m_s2", c.gravity, "(0, inf)");
  require(c.sample_interval >= c.time_step, "chute.sample_interval_s", c.sample_interval, "[dem.time_step_s, inf)");
  require(c.steady_window >= c.sample_interval, "chute.steady_window_s", c.steady_window,
          "[chute.sample_interval_s, inf)");
  require(c.averaging_time >= c.sample_interval, "chute.averaging_time_s", c.averaging_time,
          "[chute.sample_interval_s, inf)");
  // A grain of d (1 - p) falls between two base grains of that size once the pitch exceeds 2 d (1 - p); a
  // second row closes the gaps. 0.95 leaves room for the pitch's rounding to whole grains per period.
  if (c.base.arrangement == BaseArrangement::spaced && c.base.rows == 1) {
    const double limit = 0.95 * 2.0 * (1.0 - c.material.polydispersity);
    require(c.base.spacing_over_d < limit, "base.spacing_over_d", c.base.spacing_over_d,
            fmt::format("[1, {:.3g}) with one row and material.polydispersity = {:g} (grains fall through a wider "
                        "row; base.rows = 2 closes it)",
                        limit, c.material.polydispersity)
                .c_str());
  }
}

DemSetup chute_setup(const ChuteConfig& c) {
  DemSetup s;
  s.law = make_contact_law(c.contact);
  s.time_step = c.time_step;
  const double th = slope_rad(c);
  s.gravity = Eigen::Vector2d(c.gravity * std::sin(th), -c.gravity * std::cos(th));
  s.length_x = c.length_over_d * c.material.diameter;
  s.skin = c.skin_over_d * c.material.diameter;
  s.max_overlap_ratio = c.max_overlap_ratio;
  s.shape = c.material.shape;
  s.threads = c.threads;
  s.reorder_interval = c.reorder_interval;
  s.min_grains_per_thread = c.min_grains_per_thread;
  return s;
}

ChuteCheckpoint chute_build(const ChuteConfig& c) {
  chute_validate(c);
  const GrainMaterial& mat = c.material;
  const double d = mat.diameter, length = c.length_over_d * d;
  SplitMix64 rng{c.seed};
  ChuteCheckpoint cp;
  cp.config = c;
  cp.base_grains = rough_base_build(cp.dem.grains, length, mat, c.base, rng);
  const double p = mat.polydispersity;
  cp.flowing_grains = c.grain_count > 0
                          ? c.grain_count
                          : static_cast<std::uint64_t>(std::llround(c.depth_over_d * c.length_over_d * 0.8 /
                                                                    (0.25 * M_PI * (1.0 + p * p / 3.0))));
  const double pitch = 1.05 * d * (1.0 + p);
  const auto columns = static_cast<std::uint64_t>(length / pitch);
  const double dx = length / static_cast<double>(columns);
  const double kick = 0.1 * std::sqrt(c.gravity * d);
  for (std::uint64_t k = 0; k < cp.flowing_grains; ++k) {
    const double di = draw_diameter(rng, d, p);
    const double m = grain_mass(di, mat.density, mat.shape);
    const std::size_t i = cp.dem.grains.add((static_cast<double>(k % columns) + 0.5) * dx,
                                            1.2 * d + static_cast<double>(k / columns) * pitch, 0.5 * di, m,
                                            grain_inertia(m, di, mat.shape), false);
    cp.dem.grains.vx[i] = kick * (2.0 * rng.uniform() - 1.0);
    cp.dem.grains.vz[i] = kick * (2.0 * rng.uniform() - 1.0);
  }
  const double top = 1.2 * d + static_cast<double>(cp.flowing_grains / columns + 1) * pitch;
  cp.grid.z_min = -d;
  cp.grid.bin_width = c.bin_width_over_d * d;
  cp.grid.bins = static_cast<std::size_t>(std::ceil((top + 5.0 * d - cp.grid.z_min) / cp.grid.bin_width));
  cp.grid.length_x = length;
  cp.grid.thickness = out_of_plane_thickness(d, mat.shape);
  return cp;
}

ChuteFrameMeasures chute_measure_frame(const ChuteConfig& c, const ProfileGrid& grid, const Grains& g,
                                       std::uint64_t flowing) {
  double mass = 0.0, momentum = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i]) continue;
    mass += g.mass[i];
    momentum += g.mass[i] * g.vx[i];
  }
  const std::vector<double> phi = phi_2d_instant(grid, g);
  const double h = flow_depth(phi, grid, z_base(c));
  double phi_sum = 0.0;
  int phi_bins = 0;
  for (std::size_t b = 0; b < grid.bins; ++b) {
    const double zc = grid.z_min + (b + 0.5) * grid.bin_width - z_base(c);
    if (zc >= 0.25 * h && zc <= 0.75 * h) phi_sum += phi[b], ++phi_bins;
  }
  const double phi3 = c.material.shape == GrainShape::sphere ? 2.0 / 3.0 : 1.0;
  ChuteFrameMeasures m;
  m.mean_velocity = mass > 0.0 ? momentum / mass : 0.0;
  m.kinetic_energy = kinetic_energy(g) / static_cast<double>(flowing);
  m.flow_depth = h;
  m.phi_3d_bulk = phi_bins > 0 ? phi3 * phi_sum / phi_bins : 0.0;
  return m;
}

void chute_watch_transient(const ChuteConfig& c, ChuteProgress& p) {
  const ChuteTimeSeries& s = p.series;
  const double t = s.time.back();
  p.window_sum += s.kinetic_energy.back();
  ++p.window_samples;
  const auto per_window = static_cast<std::uint64_t>(std::llround(c.steady_window / c.sample_interval));
  if (p.window_samples < per_window) return;
  p.window_means.push_back(p.window_sum / static_cast<double>(p.window_samples));
  p.window_sum = 0.0;
  p.window_samples = 0;
  // Arrest: a per-grain kinetic energy below that of a speed 1e-3 sqrt(g d).
  const double m_mean = grain_mass(c.material.diameter, c.material.density, c.material.shape);
  const double arrest = 0.5 * m_mean * 1e-6 * c.gravity * c.material.diameter;
  const SteadyVerdict v = steady_verdict(p.window_means, c.steady_tolerance, arrest);
  const bool give_up = t >= c.max_transient;
  if (v == SteadyVerdict::not_yet && !give_up) return;
  double h_sum = 0.0;
  for (std::uint64_t k = s.flow_depth.size() - per_window; k < s.flow_depth.size(); ++k) h_sum += s.flow_depth[k];
  p.bulk_band_depth = h_sum / static_cast<double>(per_window);
  p.steady_reached = v != SteadyVerdict::not_yet;
  p.arrested = v == SteadyVerdict::arrested;
  p.steady_time = t;
  p.phase = ChutePhase::averaging;
  p.averaging_first_sample = s.time.size();
}

void chute_block_results(const ChuteConfig& c, const ChuteProgress& p, ChuteResult& r) {
  const ChuteTimeSeries& s = p.series;
  const std::size_t first = p.averaging_first_sample;
  if (s.time.size() > first) r.averaging_time = s.time.back() - p.steady_time;
  const std::size_t blocks = c.blocks;
  auto one = [&](const std::vector<double>& v) { return block_function({&v}, first, blocks, [](auto& b) { return b[0]; }); };
  r.flow_depth = one(s.flow_depth);
  r.mean_velocity = one(s.mean_velocity);
  r.basal_shear = one(s.basal_shear);
  r.basal_normal = one(s.basal_normal);
  r.phi_3d_bulk = one(s.phi_3d_bulk);
  r.kinetic_energy = one(s.kinetic_energy);
  r.contact_count = one(s.contact_count);
  r.basal_friction = block_function({&s.basal_shear, &s.basal_normal}, first, blocks,
                                    [](auto& b) { return b[1] != 0.0 ? b[0] / b[1] : 0.0; });
  const double d = c.material.diameter;
  const double g_cos = c.gravity * std::cos(slope_rad(c));
  const InertialNumberDefinition eq1{};
  r.inertial_number = block_function({&s.mean_velocity, &s.flow_depth}, first, blocks, [&](auto& b) {
    return b[1] > 0.0 ? inertial_number(b[0], b[1], d, g_cos, eq1) : 0.0;
  });
}

ChuteResult chute_result_from_frames(const ChuteCheckpoint& built, const std::vector<LammpsDumpFrame>& frames) {
  const ChuteConfig& c = built.config;
  ChuteProgress p;
  ChuteTimeSeries& s = p.series;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const LammpsDumpFrame& f : frames) {
    if (f.timestep == 0) continue;  // the exported start, not a sample
    if (f.grains.size() != built.flowing_grains)
      throw std::invalid_argument(fmt::format("frame of step {} holds {} flowing grains, the chute {}", f.timestep,
                                              f.grains.size(), built.flowing_grains));
    const double t = static_cast<double>(f.timestep) * c.time_step;
    if (!s.time.empty() && t <= s.time.back())
      throw std::invalid_argument(fmt::format("frame of step {} is not after the previous one", f.timestep));
    const ChuteFrameMeasures m = chute_measure_frame(c, built.grid, f.grains, built.flowing_grains);
    s.time.push_back(t);
    s.kinetic_energy.push_back(m.kinetic_energy);
    s.mean_velocity.push_back(m.mean_velocity);
    s.flow_depth.push_back(m.flow_depth);
    s.phi_3d_bulk.push_back(m.phi_3d_bulk);
    for (std::vector<double>* unmeasured : {&s.basal_shear, &s.basal_normal, &s.contact_count}) unmeasured->push_back(nan);
    if (p.phase == ChutePhase::transient) {
      chute_watch_transient(c, p);
    } else if (t >= p.steady_time + c.averaging_time - 0.5 * c.time_step) {
      p.phase = ChutePhase::finished;
      break;
    }
  }
  ChuteResult r;
  r.finished = p.phase == ChutePhase::finished;
  r.steady_reached = p.steady_reached;
  r.arrested = p.arrested;
  r.steady_time = p.steady_time;
  r.flowing_grains = built.flowing_grains;
  r.base_grains = built.base_grains;
  if (p.phase != ChutePhase::transient) chute_block_results(c, p, r);
  r.bulk_stress_ratio = {nan, nan};
  r.series = s;
  return r;
}

ChuteRunner::ChuteRunner(ChuteCheckpoint cp)
    : config_(cp.config),
      engine_(chute_setup(cp.config), std::move(cp.dem)),
      progress_(std::move(cp.progress)),
      grid_(cp.grid),
      flowing_(cp.flowing_grains),
      base_(cp.base_grains) {
  chute_validate(config_);
  steps_per_sample_ = std::max<std::uint64_t>(1, std::llround(config_.sample_interval / config_.time_step));
}

void ChuteRunner::run(std::uint64_t max_steps, const ChuteProgressCallback& callback) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  std::uint64_t done = 0;
  while (!finished() && (max_steps == 0 || done < max_steps)) {
    // Samples fall on multiples of steps_per_sample_, wherever a previous call stopped.
    const std::uint64_t to_sample = steps_per_sample_ - engine_.state().step % steps_per_sample_;
    const std::uint64_t n = max_steps == 0 ? to_sample : std::min(to_sample, max_steps - done);
    engine_.advance(n);
    done += n;
    if (engine_.state().step % steps_per_sample_ != 0) break;
    sample();
    const double seconds = std::chrono::duration<double>(clock::now() - t0).count();
    speed_ = seconds > 0.0 ? static_cast<double>(done) * static_cast<double>(engine_.state().grains.size()) / seconds
                           : 0.0;
    if (callback) {
      const double t = engine_.time();
      const double fraction = progress_.phase == ChutePhase::transient
                                  ? t / (config_.max_transient + config_.averaging_time)
                              : progress_.phase == ChutePhase::averaging
                                  ? t / (progress_.steady_time + config_.averaging_time)
                                  : 1.0;
      callback(std::min(1.0, fraction), speed_);
    }
  }
}

void ChuteRunner::sample() {
  const Grains& g = engine_.state().grains;
  const double t = engine_.time();
  const double area_norm = grid_.length_x * grid_.thickness;
  ChuteTimeSeries& s = progress_.series;
  const double interval = s.time.empty() ? t : t - s.time.back();
  const Eigen::Vector2d impulse = engine_.state().fixed_impulse - progress_.impulse_at_last_sample;
  progress_.impulse_at_last_sample = engine_.state().fixed_impulse;

  const ChuteFrameMeasures m = chute_measure_frame(config_, grid_, g, flowing_);
  s.time.push_back(t);
  s.kinetic_energy.push_back(m.kinetic_energy);
  s.mean_velocity.push_back(m.mean_velocity);
  s.flow_depth.push_back(m.flow_depth);
  s.phi_3d_bulk.push_back(m.phi_3d_bulk);
  s.basal_shear.push_back(interval > 0.0 ? impulse.x() / interval / area_norm : 0.0);
  s.basal_normal.push_back(interval > 0.0 ? -impulse.y() / interval / area_norm : 0.0);
  s.contact_count.push_back(static_cast<double>(contact_count(engine_)));

  if (progress_.phase == ChutePhase::transient) {
    chute_watch_transient(config_, progress_);
    return;
  }
  if (progress_.phase == ChutePhase::averaging) {
    profile_accumulate(progress_.profile_sums, grid_, g, engine_.state().neighbors, engine_.pair_forces());
    ProfileSums one;
    profile_accumulate(one, grid_, g, engine_.state().neighbors, engine_.pair_forces());
    // Momentum flux across the bulk levels: contact part plus the full kinetic flux sum m v_x v_z (the mean
    // v_z vanishes in steady uniform flow, so no mean needs subtracting sample by sample).
    const double volume = grid_.length_x * grid_.bin_width * grid_.thickness;
    double tau = 0.0, sigma = 0.0;
    for (std::size_t b = 0; b < grid_.bins; ++b) {
      const double zc = grid_.z_min + (b + 0.5) * grid_.bin_width - z_base(config_);
      if (zc < 0.25 * progress_.bulk_band_depth || zc > 0.75 * progress_.bulk_band_depth) continue;
      tau -= (one.fr_xz[b] + one.mvv_xz[b]) / volume;
      sigma += (one.fr_zz[b] + one.mvv_zz[b]) / volume;
    }
    s.bulk_shear.push_back(tau);
    s.bulk_normal.push_back(sigma);
    if (t >= progress_.steady_time + config_.averaging_time - 0.5 * config_.time_step)
      progress_.phase = ChutePhase::finished;
  }
}

ChuteCheckpoint ChuteRunner::checkpoint() const {
  ChuteCheckpoint cp;
  cp.config = config_;
  cp.dem = engine_.state();
  cp.progress = progress_;
  cp.grid = grid_;
  cp.flowing_grains = flowing_;
  cp.base_grains = base_;
  return cp;
}

ChuteResult ChuteRunner::result() const {
  ChuteResult r;
  const ChuteConfig& c = config_;
  r.finished = finished();
  r.steady_reached = progress_.steady_reached;
  r.arrested = progress_.arrested;
  r.steady_time = progress_.steady_time;
  r.flowing_grains = flowing_;
  r.base_grains = base_;
  const DemSetup& setup = engine_.setup();
  const double d = c.material.diameter;
  const double m = grain_mass(d, c.material.density, c.material.shape);
  r.collision_time = collision_figures(setup.law, 0.5 * m).collision_time;
  r.collision_time_over_dt = r.collision_time / c.time_step;
  const Grains& g = engine_.state().grains;
  r.time_step_limit = stable_time_step(setup.law, *std::min_element(g.mass.begin(), g.mass.end()),
                                       *std::min_element(g.radius.begin(), g.radius.end()), c.material.shape);
  r.series = progress_.series;
  r.particle_steps_per_second = speed_;
  if (progress_.phase == ChutePhase::transient) return r;

  chute_block_results(c, progress_, r);
  r.profiles = profile_finish(progress_.profile_sums, grid_, c.material.shape);
  const ChuteTimeSeries& s = progress_.series;
  r.bulk_stress_ratio = block_function({&s.bulk_shear, &s.bulk_normal}, 0, c.blocks,
                                       [](auto& b) { return b[1] != 0.0 ? b[0] / b[1] : 0.0; });
  return r;
}

}  // namespace wallforce::dem
