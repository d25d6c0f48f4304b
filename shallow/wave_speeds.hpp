#pragma once
// Wave-speed estimates for the approximate Riemann solvers; each is a small function object so HLL can
// take one by value (Trixi style) and a test can call it alone.
//   wave_speeds_davis:    S_L = min(lambda_-(L), lambda_-(R)), S_R = max(lambda_+(L), lambda_+(R))
//                         (Davis 1988).
//   wave_speeds_einfeldt: bounds by the extreme eigenvalues of L, R and of a Roe-type average state
//                         (Einfeldt 1988), sharper at shocks.
// Against a dry neighbour both use the dry-front speed u + 2c of the wet side (Toro 2001, Sec. 10.5),
// written as lambda_+ + c so that it stays an upper bound when beta > 1.
#include <algorithm>
#include <cmath>

#include "shallow/flux_physical.hpp"

namespace wallforce::shallow {

struct WaveSpeeds {
  double s_left = 0.0;
  double s_right = 0.0;
};

namespace detail {
inline bool dry(const PointState& U, const FluxParams& p) { return !(U.h > p.h_dry); }

/// Speeds when at least one side is dry; returns false if both sides are wet. fl, fr: physical fluxes
/// (with their eigenvalues) of L and R.
[[gnu::always_inline]] inline bool dry_front_speeds(const PointState& L, const PointState& R, const FluxResult& fl, const FluxResult& fr,
                             const FluxParams& p, WaveSpeeds& s) {
  const bool dl = dry(L, p), dr = dry(R, p);
  if (!dl && !dr) return false;
  if (dl && dr) s = {0.0, 0.0};
  else if (dr) s = {fl.s_left, fl.s_right + celerity(L.h, p)};
  else s = {fr.s_left - celerity(R.h, p), fr.s_right};
  return true;
}
}  // namespace detail

// Estimates take the physical fluxes of L and R (which carry their eigenvalues) so that a flux that
// needs both does not evaluate them twice.
// always_inline: once per face of the hot loop (out of line: 9 % of a MUSCL-Hancock run)
struct wave_speeds_davis {
  [[gnu::always_inline]] WaveSpeeds operator()(const PointState& L, const PointState& R, const FluxResult& fl,
                                               const FluxResult& fr, const FluxParams& p) const {
    WaveSpeeds s;
    if (detail::dry_front_speeds(L, R, fl, fr, p, s)) return s;
    return {std::min(fl.s_left, fr.s_left), std::max(fl.s_right, fr.s_right)};
  }
  WaveSpeeds operator()(const PointState& L, const PointState& R, const FluxParams& p) const {
    return (*this)(L, R, flux_physical(L, p), flux_physical(R, p), p);
  }
};

struct wave_speeds_einfeldt {
  [[gnu::always_inline]] WaveSpeeds operator()(const PointState& L, const PointState& R, const FluxResult& fl,
                                               const FluxResult& fr, const FluxParams& p) const {
    WaveSpeeds s;
    if (detail::dry_front_speeds(L, R, fl, fr, p, s)) return s;
    const double sl = std::sqrt(L.h), sr = std::sqrt(R.h);
    const double u_avg = (sl * velocity(L, p) + sr * velocity(R, p)) / (sl + sr);
    const PointState avg{0.5 * (L.h + R.h), 0.5 * (L.h + R.h) * u_avg};
    const FluxResult fa = flux_physical(avg, p);
    return {std::min(fl.s_left, fa.s_left), std::max(fr.s_right, fa.s_right)};
  }
  WaveSpeeds operator()(const PointState& L, const PointState& R, const FluxParams& p) const {
    return (*this)(L, R, flux_physical(L, p), flux_physical(R, p), p);
  }
};

}  // namespace wallforce::shallow
