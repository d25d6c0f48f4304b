#pragma once
// The tiny wall scene the wall tests share: a 20 d x 6 d periodic control cell at 24 deg feeding a 25 d
// channel, a short control phase, up to 0.15 s of transient and 0.1 s averaged (about a second of CPU).
#include "dem/wall/wall_config.hpp"

namespace wallforce::dem::test {

inline WallConfig tiny_wall_config() {
  WallConfig w;
  ChuteConfig& c = w.control;
  c.length_over_d = 20.0;
  c.depth_over_d = 6.0;
  c.slope_deg = 24.0;
  c.sample_interval = 0.005;
  c.steady_window = 0.02;
  c.max_transient = 0.1;
  c.averaging_time = 0.05;
  w.upstream_min_over_d = 20.0;
  w.upstream_max_over_d = 25.0;
  w.downstream_over_d = 5.0;
  w.sample_interval = 0.002;
  w.steady_window = 0.01;
  w.max_transient = 0.15;
  w.averaging_time = 0.1;
  return w;
}

// The paper's geometry (a) scaled down: reservoir 20 d x 14 d fill, aperture 6 d, channel 160 d, wall at 100 d.
inline WallConfig tiny_reservoir_config() {
  WallConfig w = tiny_wall_config();
  w.feed = WallFeed::reservoir;
  ReservoirFeedConfig& r = w.reservoir;
  r.length_over_d = 20.0;
  r.aperture_over_d = 6.0;
  r.fill_over_d = 14.0;
  r.channel_over_d = 160.0;
  r.wall_at_over_d = 100.0;
  r.section_width_over_d = 10.0;
  r.control_steady_window = 0.05;
  r.control_max_transient = 1.0;
  r.control_averaging_time = 0.1;
  return w;
}

}  // namespace wallforce::dem::test
