#include "dem/wall/wall_config.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace wallforce::dem {

namespace {

void require(bool ok, const char* key, double value, const char* range) {
  if (!ok) throw std::invalid_argument(fmt::format("key '{}' = {} must be in {}", key, value, range));
}

}  // namespace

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

}  // namespace wallforce::dem
