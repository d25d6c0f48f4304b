#pragma once
// The DEM tests' small periodic chute: 20 d long, about 6 d deep at 24 deg, with windows short enough that
// a whole run (transient and averaging) takes a fraction of a second.
#include "dem/chute_scene.hpp"

namespace wallforce::test {

inline dem::ChuteConfig small_chute() {
  dem::ChuteConfig c;
  c.length_over_d = 20.0;
  c.depth_over_d = 6.0;
  c.slope_deg = 24.0;
  c.sample_interval = 0.002;
  c.steady_window = 0.01;
  c.max_transient = 0.02;
  c.averaging_time = 0.02;
  return c;
}

}  // namespace wallforce::test
