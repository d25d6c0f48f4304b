#include "dem/grain_exchange.hpp"

#include <stdexcept>

namespace wallforce::dem {

namespace {

template <class T>
void compact(std::vector<T>& v, const std::vector<std::uint8_t>& keep) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (keep[i]) v[k++] = v[i];
  v.resize(k);
}

}  // namespace

std::size_t grains_remove(DemState& state, const std::vector<std::uint8_t>& keep) {
  Grains& g = state.grains;
  const std::size_t n = g.size();
  if (keep.size() != n) throw std::invalid_argument("grains_remove: keep mask size differs from the grain count");
  std::vector<std::uint32_t> renumber(n, 0);
  std::uint32_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) renumber[i] = keep[i] ? kept++ : 0;
  const std::size_t removed = n - kept;
  if (removed == 0) return 0;
  for (std::vector<double>* v : {&g.x, &g.z, &g.vx, &g.vz, &g.omega, &g.fx, &g.fz, &g.torque, &g.radius, &g.mass,
                                 &g.inv_mass, &g.inv_inertia})
    compact(*v, keep);
  compact(g.fixed, keep);

  // Surviving pairs keep (a, b) order and rows stay sorted: renumbering is monotone.
  NeighborList& nl = state.neighbors;
  NeighborList out;
  out.skin = nl.skin;
  out.builds = nl.builds;
  out.row_start.assign(kept + 1, 0);
  const std::size_t rows = nl.row_start.empty() ? 0 : std::min<std::size_t>(nl.row_start.size() - 1, n);
  for (std::size_t a = 0; a < rows; ++a) {
    if (!keep[a]) continue;
    for (std::uint32_t p = nl.row_start[a]; p < nl.row_start[a + 1]; ++p) {
      const std::uint32_t b = nl.second[p];
      if (b >= n || !keep[b]) continue;
      out.first.push_back(renumber[a]);
      out.second.push_back(renumber[b]);
      out.spring.push_back(nl.spring[p]);
      ++out.row_start[renumber[a] + 1];
    }
  }
  for (std::size_t i = 0; i < kept; ++i) out.row_start[i + 1] += out.row_start[i];
  // x_at_build left empty: the list is stale, and the next build carries the springs above.
  nl = std::move(out);
  // Grains appended since the last engine was made have no wall springs yet.
  for (PlaneWall& w : state.walls) w.spring.resize(n, 0.0), compact(w.spring, keep);
  for (SegmentWall& w : state.segments) w.spring.resize(n, 0.0), compact(w.spring, keep);
  state.forces_current = false;
  return removed;
}

}  // namespace wallforce::dem
