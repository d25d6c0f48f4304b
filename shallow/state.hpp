#pragma once
// Conserved variables of the depth-averaged model: h (depth normal to the bed, m) and q = h u (m^2/s).
// The field state is structure-of-arrays so the hot loops run over contiguous memory.
#include <cstddef>
#include <vector>

namespace wallforce::shallow {

/// One point state (a cell average or a reconstructed interface value).
struct PointState {
  double h = 0.0;  // m
  double q = 0.0;  // m^2/s
};

/// Per-step field state over the cells of a grid, ghost cells included (see Grid).
struct State {
  std::vector<double> h;
  std::vector<double> q;

  State() = default;
  explicit State(std::size_t n) : h(n, 0.0), q(n, 0.0) {}
  std::size_t size() const { return h.size(); }
};

}  // namespace wallforce::shallow
