#pragma once
// Geometry of the control volume V0 upstream of a wall of height H (Faug et al. 2009, Fig. 5), for an
// incoming depth h1 that may differ from H (docs/control_volume_model.md derives both formulas):
//   straight free surface from (-L, h1) at angle alpha_sl to the vertical above the wall top, which
//   it meets at height H + h2 / cos(alpha); the outgoing section S2 (width h2, normal to u2 at angle
//   alpha) starts at the wall top, so V0 excludes the triangle of area h2^2 tan(alpha) / 2 between S2
//   and that vertical.
//   V0 = L (h1 + H + h2 / cos(alpha)) / 2 - h2^2 tan(alpha) / 2       [Eq. (10) when H = h1]
//   L  = (H - h1 + h2 / cos(alpha)) / tan(alpha_sl)                   [Eq. (11) when H = h1]
#include <cmath>

namespace wallforce {

inline double control_volume_area(double L, double h1, double H, double h2, double alpha) {
  return 0.5 * L * (h1 + H + h2 / std::cos(alpha)) - 0.5 * h2 * h2 * std::tan(alpha);
}

inline double influence_length_from_free_surface(double h1, double H, double h2, double alpha, double alpha_sl) {
  return (H - h1 + h2 / std::cos(alpha)) / std::tan(alpha_sl);
}

}  // namespace wallforce
