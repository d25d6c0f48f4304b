#pragma once
// Rusanov (local Lax-Friedrichs) flux: F = (F_L + F_R)/2 - a/2 (U_R - U_L), a = max |S| over the Davis
// wave-speed bounds (with the dry-front speed, wave_speeds.hpp). Most diffusive of the three; positive
// under the same CFL condition as HLL.
#include <algorithm>
#include <cmath>

#include "shallow/flux_hll.hpp"

namespace wallforce::shallow {

[[gnu::always_inline]] inline FluxResult flux_rusanov(const PointState& left, const PointState& right, const FluxParams& p) {
  const PointState L = desingularise(left, p), R = desingularise(right, p);
  const FluxResult fl = flux_physical(L, p), fr = flux_physical(R, p);
  const WaveSpeeds s = wave_speeds_davis{}(L, R, fl, fr, p);
  const double a = std::max(std::abs(s.s_left), std::abs(s.s_right));
  FluxResult f;
  f.mass = 0.5 * (fl.mass + fr.mass) - 0.5 * a * (R.h - L.h);
  f.momentum = 0.5 * (fl.momentum + fr.momentum) - 0.5 * a * (R.q - L.q);
  f.s_left = -a;
  f.s_right = a;
  return f;
}

}  // namespace wallforce::shallow
