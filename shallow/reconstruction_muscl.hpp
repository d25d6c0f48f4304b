#pragma once
// MUSCL piecewise-linear reconstruction (van Leer 1979). For cell i with neighbour differences
// a = w_i - w_{i-1}, b = w_{i+1} - w_i the limited slope sigma (per cell width) gives interface values
// w_i -+ sigma/2. Limiters (Toro 2009, Sec. 13.8; LeVeque 2002, Sec. 6.12):
//   first_order: sigma = 0 (Godunov)
//   minmod:      sigma = minmod(a, b)
//   van_leer:    sigma = (a |b| + |a| b) / (|a| + |b|)
//   mc:          sigma = minmod((a + b)/2, 2a, 2b)   (monotonised central)
// All satisfy |sigma| <= 2 min(|a|, |b|) with sigma = 0 at extrema, so a non-negative depth stays
// non-negative at both interfaces of the cell.
#include <algorithm>
#include <cmath>

namespace wallforce::shallow {

enum class Limiter { first_order, minmod, van_leer, mc };

namespace detail {
inline double minmod2(double a, double b) {
  if (a * b <= 0.0) return 0.0;
  return a > 0.0 ? std::min(a, b) : std::max(a, b);
}
}  // namespace detail

template <Limiter L>
inline double limited_slope(double a, double b) {
  if constexpr (L == Limiter::first_order) {
    return 0.0;
  } else if constexpr (L == Limiter::minmod) {
    return detail::minmod2(a, b);
  } else if constexpr (L == Limiter::van_leer) {
    const double d = std::abs(a) + std::abs(b);
    return a * b <= 0.0 ? 0.0 : (a * std::abs(b) + std::abs(a) * b) / d;
  } else {
    return detail::minmod2(0.5 * (a + b), detail::minmod2(2.0 * a, 2.0 * b));
  }
}

/// Run-time dispatch for tests and set-up code (the solver dispatches once, outside its loops).
inline double limited_slope(Limiter lim, double a, double b) {
  switch (lim) {
    case Limiter::first_order: return limited_slope<Limiter::first_order>(a, b);
    case Limiter::minmod: return limited_slope<Limiter::minmod>(a, b);
    case Limiter::van_leer: return limited_slope<Limiter::van_leer>(a, b);
    case Limiter::mc: return limited_slope<Limiter::mc>(a, b);
  }
  return 0.0;
}

}  // namespace wallforce::shallow
