#pragma once
// HLLC flux for the depth-averaged system (Toro 2001, "Shock-capturing methods for free-surface shallow
// flows", Sec. 10.4): the star region is split by a middle wave of speed
//   S* = (S_L h_R (u_R - S_R) - S_R h_L (u_L - S_L)) / (h_R (u_R - S_R) - h_L (u_L - S_L)),
// star states U*_K = h_K (S_K - u_K)/(S_K - S*) (1, S*), and F*_K = F_K + S_K (U*_K - U_K).
// S* is the speed for which h*_L = h*_R (= h_hll), so the mass flux equals HLL's; the momentum flux
// differs because S* is not q_hll/h_hll in general (the star momenta do not average to HLL's). In 1D
// without passive scalars the middle wave is not a physical contact, so HLLC gains little over HLL
// here; it is verified like the others (Ritter, bore reflection) and kept for the 2D/tracer future.
// With supercritical interfaces (all waves one way) both reduce to upwinding.
#include "shallow/flux_hll.hpp"

namespace wallforce::shallow {

[[gnu::always_inline]] inline FluxResult flux_hllc(const PointState& left, const PointState& right, const FluxParams& p) {
  const PointState L = desingularise(left, p), R = desingularise(right, p);
  const FluxResult fl = flux_physical(L, p), fr = flux_physical(R, p);
  const WaveSpeeds s = wave_speeds_davis{}(L, R, fl, fr, p);
  FluxResult f;
  const double uL = velocity(L, p), uR = velocity(R, p);
  const double den = R.h * (uR - s.s_right) - L.h * (uL - s.s_left);
  if (s.s_left >= 0.0) {
    f = fl;
  } else if (s.s_right <= 0.0) {
    f = fr;
  } else if (den == 0.0) {
    // both sides dry: nothing to transport
    f = {};
  } else {
    const double s_star = (s.s_left * R.h * (uR - s.s_right) - s.s_right * L.h * (uL - s.s_left)) / den;
    const bool use_left = s_star >= 0.0;
    const PointState& K = use_left ? L : R;
    const double sK = use_left ? s.s_left : s.s_right;
    const double uK = use_left ? uL : uR;
    const FluxResult& fK = use_left ? fl : fr;
    const double h_star = K.h * (sK - uK) / (sK - s_star);
    f.mass = fK.mass + sK * (h_star - K.h);
    f.momentum = fK.momentum + sK * (h_star * s_star - K.q);
  }
  f.s_left = s.s_left;
  f.s_right = s.s_right;
  return f;
}

}  // namespace wallforce::shallow
