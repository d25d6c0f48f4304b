#pragma once
// HLL numerical flux (Harten, Lax & van Leer 1983) for the depth-averaged system:
//   F = F_L                                              if S_L >= 0
//     = (S_R F_L - S_L F_R + S_L S_R (U_R - U_L)) / (S_R - S_L)   if S_L < 0 < S_R
//     = F_R                                              if S_R <= 0
// With speeds that bound the true ones it keeps h >= 0 under CFL <= 1/2 with MUSCL (Einfeldt et al.
// 1991). The wave-speed estimate is a parameter (see wave_speeds.hpp).
#include "shallow/flux_physical.hpp"
#include "shallow/wave_speeds.hpp"

namespace wallforce::shallow {

/// Dry cells carry no momentum: a residual q under h_dry must not leak into the flux.
inline PointState desingularise(const PointState& U, const FluxParams& p) {
  return {U.h, U.h > p.h_dry ? U.q : 0.0};
}

// always_inline: one call per face of the hot loop; out of line it was 28 % of a MUSCL-Hancock run
template <class WaveSpeedEstimate = wave_speeds_davis>
[[gnu::always_inline]] inline FluxResult flux_hll(const PointState& left, const PointState& right, const FluxParams& p,
                           WaveSpeedEstimate estimate = {}) {
  const PointState L = desingularise(left, p), R = desingularise(right, p);
  const FluxResult fl = flux_physical(L, p), fr = flux_physical(R, p);
  const WaveSpeeds s = estimate(L, R, fl, fr, p);
  FluxResult f;
  if (s.s_left >= 0.0) {
    f = fl;
  } else if (s.s_right <= 0.0) {
    f = fr;
  } else {
    const double inv = 1.0 / (s.s_right - s.s_left);
    f.mass = (s.s_right * fl.mass - s.s_left * fr.mass + s.s_left * s.s_right * (R.h - L.h)) * inv;
    f.momentum =
        (s.s_right * fl.momentum - s.s_left * fr.momentum + s.s_left * s.s_right * (R.q - L.q)) * inv;
  }
  f.s_left = s.s_left;
  f.s_right = s.s_right;
  return f;
}

}  // namespace wallforce::shallow
