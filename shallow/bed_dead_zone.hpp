#pragma once
// Dead-zone closure of Faug, Beguin & Chanut (2009), Sec. IV A: upstream of a wall of height H the
// static zone is a triangle whose surface makes the angle
//   alpha_zm = theta - theta_min            (the dead zone's surface is inclined at theta_min to the
//                                             horizontal, Fig. 6b)
// with the bed, so its length is L = H / tan(theta - theta_min) (Fig. 6c). In the depth-averaged model
// the static material is carried by the effective bed
//   b(x) = max(0, H - (x_wall - x) tan(alpha_zm)),   x <= x_wall,
// and the flow leaves over the wall top (b = H at x_wall) as a free jet. Cell values are exact cell
// averages of this piecewise-linear b.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "shallow/grid.hpp"

namespace wallforce::shallow {

/// alpha_zm = theta - theta_min (rad); empty where no steady dead zone exists (theta <= theta_min).
inline std::optional<double> dead_zone_angle(double theta, double theta_min) {
  if (!(theta > theta_min)) return std::nullopt;
  return theta - theta_min;
}

/// L = H / tan(theta - theta_min) (m); empty for theta <= theta_min (the dead zone grows without bound).
inline std::optional<double> dead_zone_length(double H, double theta, double theta_min) {
  const auto a = dead_zone_angle(theta, theta_min);
  if (!a) return std::nullopt;
  return H / std::tan(*a);
}

/// Cell averages of the effective bed of the dead zone on the interior cells of `grid`.
inline std::vector<double> bed_dead_zone(const Grid& grid, double x_wall, double H, double alpha_zm) {
  const double s = std::tan(alpha_zm);
  const double x_toe = x_wall - H / s;
  // antiderivative of b on x <= x_wall
  auto B = [&](double x) {
    x = std::min(x, x_wall);
    if (x <= x_toe) return 0.0;
    const double d = x - x_toe;
    return 0.5 * s * d * d;
  };
  std::vector<double> b(grid.n);
  for (std::size_t i = 0; i < grid.n; ++i) {
    const double xl = grid.x_face(i), xr = xl + grid.dx();
    b[i] = (B(xr) - B(xl)) / grid.dx();
  }
  return b;
}

}  // namespace wallforce::shallow
