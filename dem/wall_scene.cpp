#include "dem/wall_scene.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace wallforce::dem {

namespace {

void require(bool ok, const char* key, double value, const char* range) {
  if (!ok) throw std::invalid_argument(fmt::format("{} = {} must be in {}", key, value, range));
}

}  // namespace

void wall_validate(const WallConfig& c) {
  chute_validate(c.control);
  require(c.wall_height_over_d >= 0.0, "wall_dem.height_over_d", c.wall_height_over_d, "[0, inf) (0: H = h1)");
  require(c.theta_min_deg > 0.0 && c.theta_min_deg < c.control.slope_deg, "wall_dem.theta_min_deg", c.theta_min_deg,
          "(0, slope_deg)");
  require(c.upstream_factor >= 1.0, "wall_dem.upstream_factor", c.upstream_factor, "[1, inf)");
  require(c.upstream_margin_over_d >= 0.0, "wall_dem.upstream_margin_over_d", c.upstream_margin_over_d, "[0, inf)");
  require(c.upstream_min_over_d >= 5.0, "wall_dem.upstream_min_over_d", c.upstream_min_over_d, "[5, inf)");
  require(c.upstream_max_over_d >= c.upstream_min_over_d, "wall_dem.upstream_max_over_d", c.upstream_max_over_d,
          "[upstream_min_over_d, inf)");
  require(c.downstream_over_d >= 2.0, "wall_dem.downstream_over_d", c.downstream_over_d, "[2, inf)");
  const double dt = c.control.time_step;
  require(c.exchange_interval >= dt, "wall_dem.exchange_interval_s", c.exchange_interval, "[time_step, inf)");
  require(c.force_interval >= dt, "wall_dem.force_interval_s", c.force_interval, "[time_step, inf)");
  require(c.sample_interval >= c.force_interval, "wall_dem.sample_interval_s", c.sample_interval, "[force_interval, inf)");
  require(c.steady_window >= c.sample_interval, "wall_dem.steady_window_s", c.steady_window, "[sample_interval, inf)");
  require(c.steady_tolerance > 0.0, "wall_dem.steady_tolerance", c.steady_tolerance, "(0, inf)");
  require(c.max_transient >= 0.0, "wall_dem.max_transient_s", c.max_transient, "[0, inf)");
  require(c.averaging_time >= c.sample_interval, "wall_dem.averaging_time_s", c.averaging_time, "[sample_interval, inf)");
  require(c.averaging_time >= static_cast<double>(c.blocks) * c.force_interval, "wall_dem.averaging_time_s",
          c.averaging_time, "[blocks * force_interval, inf)");
  require(c.blocks >= 2, "wall_dem.blocks", static_cast<double>(c.blocks), "[2, inf)");
  require(c.dead_velocity_ratio > 0.0 && c.dead_velocity_ratio < 1.0, "wall_dem.dead_velocity_ratio", c.dead_velocity_ratio,
          "(0, 1)");
  require(c.cell_over_d > 0.0, "wall_dem.cell_over_d", c.cell_over_d, "(0, inf)");
  require(c.basal_bin_over_d > 0.0, "wall_dem.basal_bin_over_d", c.basal_bin_over_d, "(0, inf)");
  require(c.friction_fit_degree >= 0 && c.friction_fit_degree <= 6, "wall_dem.friction_fit_degree", c.friction_fit_degree,
          "[0, 6]");
  if (c.feed != WallFeed::reservoir) return;
  const ReservoirFeedConfig& r = c.reservoir;
  require(r.length_over_d >= 10.0, "wall_reservoir.length_over_d", r.length_over_d, "[10, inf)");
  require(r.aperture_over_d >= 2.0, "wall_reservoir.aperture_over_d", r.aperture_over_d, "[2, inf)");
  require(r.fill_over_d > r.aperture_over_d, "wall_reservoir.fill_over_d", r.fill_over_d, "(aperture_over_d, inf)");
  require(r.wall_at_over_d >= 50.0, "wall_reservoir.wall_at_over_d", r.wall_at_over_d, "[50, inf)");
  require(r.channel_over_d > r.wall_at_over_d + c.downstream_over_d, "wall_reservoir.channel_over_d", r.channel_over_d,
          "(wall_at_over_d + wall_dem.downstream_over_d, inf)");
  require(r.section_width_over_d >= 4.0 && r.section_width_over_d < r.wall_at_over_d, "wall_reservoir.section_width_over_d",
          r.section_width_over_d, "[4, wall_at_over_d)");
  require(r.control_max_transient >= 0.0, "wall_reservoir.control_max_transient_s", r.control_max_transient, "[0, inf)");
  require(r.control_averaging_time >= c.sample_interval, "wall_reservoir.control_averaging_time_s",
          r.control_averaging_time, "[wall_dem.sample_interval_s, inf)");
  require(r.control_averaging_time >= static_cast<double>(c.control.blocks) * c.sample_interval,
          "wall_reservoir.control_averaging_time_s", r.control_averaging_time, "[chute.blocks * wall_dem.sample_interval_s, inf)");
}

DemSetup wall_channel_setup(const WallConfig& c, const WallGeometry& g) {
  DemSetup s = chute_setup(c.control);
  // Never wraps: every grain lies in [0, x_end + pad] and the period is twice that.
  s.length_x = 2.0 * (std::max(g.x_outlet, g.x_end) + g.x0);
  return s;
}

}  // namespace wallforce::dem
