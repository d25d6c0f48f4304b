#pragma once
// Boundary conditions by ghost cells (LeVeque 2002, Ch. 7): a small closed set.
//   transmissive      zero-order extrapolation (free outflow; also the free jet over a wall top)
//   wall              reflective: h, b mirrored, q negated
//   periodic          wrap-around (both sides must be periodic)
//   inflow            h and q imposed (supercritical inflow: both characteristics enter)
//   inflow_discharge  q imposed, h extrapolated from the interior (mass flux given)
//   free_overfall     outflow over a brink (the wall top of the dead-zone closure): supercritical
//                     outflow leaves freely (transmissive); a subcritical one is drawn down to the
//                     critical depth h_c = (beta q^2 / (k g'))^{1/3} of its own discharge, the control
//                     of a free overfall (Henderson 1966, Sec. 6.3); outflow reversing into the domain
//                     meets a wall
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "shallow/grid.hpp"
#include "shallow/model_params.hpp"

namespace wallforce::shallow {

enum class BoundaryKind { transmissive, wall, periodic, inflow, inflow_discharge, free_overfall };

struct BoundarySpec {
  BoundaryKind kind = BoundaryKind::transmissive;
  double h = 0.0;  // m, inflow only
  double q = 0.0;  // m^2/s, inflow and inflow_discharge
};

enum class Side { left, right };

/// Fill the ghost cells of one field. `parity` is -1 for q at a wall, +1 otherwise; `inflow_value` is
/// the imposed value (NaN-free only for inflow kinds); `impose` says whether this field is imposed.
inline void boundary_fill(double* w, std::size_t n, Side side, const BoundarySpec& bc, double parity,
                          bool impose, double inflow_value) {
  constexpr std::size_t g = Grid::ghost;
  for (std::size_t k = 0; k < g; ++k) {
    // ghost index, its mirror image and the nearest interior cell
    const std::size_t ghost = side == Side::left ? g - 1 - k : g + n + k;
    const std::size_t mirror = side == Side::left ? g + k : g + n - 1 - k;
    const std::size_t edge = side == Side::left ? g : g + n - 1;
    const std::size_t wrap = side == Side::left ? g + n - 1 - k : g + k;
    switch (bc.kind) {
      case BoundaryKind::transmissive: w[ghost] = w[edge]; break;
      case BoundaryKind::wall: w[ghost] = parity * w[mirror]; break;
      case BoundaryKind::periodic: w[ghost] = w[wrap]; break;
      case BoundaryKind::inflow:
      case BoundaryKind::inflow_discharge: w[ghost] = impose ? inflow_value : w[edge]; break;
      case BoundaryKind::free_overfall: w[ghost] = w[edge]; break;  // refined by boundary_fill_overfall
    }
  }
}

/// Free-overfall ghost state on one side from the edge cell (see the header).
inline void boundary_fill_overfall(double* h, double* q, std::size_t n, Side side, const FluxParams& p) {
  constexpr std::size_t g = Grid::ghost;
  const std::size_t edge = side == Side::left ? g : g + n - 1;
  const double sign = side == Side::left ? -1.0 : 1.0;  // outward direction
  const double he = h[edge], qe = q[edge];
  for (std::size_t k = 0; k < g; ++k) {
    const std::size_t ghost = side == Side::left ? g - 1 - k : g + n + k;
    const std::size_t mirror = side == Side::left ? g + k : g + n - 1 - k;
    if (!(he > p.h_dry) || sign * qe <= 0.0) {  // nothing leaves: a wall
      h[ghost] = h[mirror];
      q[ghost] = -q[mirror];
      continue;
    }
    const double ue = qe / he;
    const BetaEffective b = beta_effective(he, p.beta, p.h_beta);
    if ((b.value - b.h_derivative) * ue * ue >= p.k * p.g_cos * he) {  // supercritical: leaves freely
      h[ghost] = he;
      q[ghost] = qe;
    } else {
      h[ghost] = std::cbrt((b.value - b.h_derivative) * qe * qe / (p.k * p.g_cos));
      q[ghost] = qe;
    }
  }
}

/// Ghost cells of (h, q) on both sides.
inline void boundary_fill_state(double* h, double* q, std::size_t n, const BoundarySpec& left,
                                const BoundarySpec& right, const FluxParams& p) {
  for (const auto& [side, bc] : {std::pair{Side::left, left}, std::pair{Side::right, right}}) {
    boundary_fill(h, n, side, bc, 1.0, bc.kind == BoundaryKind::inflow, bc.h);
    boundary_fill(q, n, side, bc, -1.0,
                  bc.kind == BoundaryKind::inflow || bc.kind == BoundaryKind::inflow_discharge, bc.q);
    if (bc.kind == BoundaryKind::free_overfall) boundary_fill_overfall(h, q, n, side, p);
  }
}

/// Ghost cells of the bed (fixed for the run): mirrored at walls, extended otherwise.
inline void boundary_fill_bed(double* b, std::size_t n, const BoundarySpec& left, const BoundarySpec& right) {
  boundary_fill(b, n, Side::left, left, 1.0, false, 0.0);
  boundary_fill(b, n, Side::right, right, 1.0, false, 0.0);
}

inline void boundary_validate(const BoundarySpec& left, const BoundarySpec& right) {
  if ((left.kind == BoundaryKind::periodic) != (right.kind == BoundaryKind::periodic))
    throw std::invalid_argument("boundary: periodic must be set on both sides");
  for (const auto& bc : {left, right})
    if (bc.kind == BoundaryKind::inflow && !(bc.h >= 0.0))
      throw std::invalid_argument("boundary: inflow depth must be >= 0");
}

}  // namespace wallforce::shallow
