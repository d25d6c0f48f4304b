#pragma once
// Uniform 1D finite-volume grid along the slope with `ghost` ghost cells on each side.
// Storage index j = i + ghost for interior cell i in [0, n).
#include <cstddef>

namespace wallforce::shallow {

struct Grid {
  double x_left = 0.0;   // m, left edge of the first interior cell
  double length = 1.0;   // m, > 0
  std::size_t n = 100;   // interior cells, >= 4
  static constexpr std::size_t ghost = 2;  // enough for MUSCL

  double dx() const { return length / static_cast<double>(n); }
  std::size_t total() const { return n + 2 * ghost; }
  /// Centre of interior cell i.
  double x_center(std::size_t i) const { return x_left + (static_cast<double>(i) + 0.5) * dx(); }
  /// Left edge of interior cell i (interface i - 1/2).
  double x_face(std::size_t i) const { return x_left + static_cast<double>(i) * dx(); }
};

}  // namespace wallforce::shallow
