#include "dem/grain_exchange.hpp"

#include <algorithm>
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

  // Surviving pairs keep (a, b) order and rows stay sorted: renumbering is monotone, so the list compacts in
  // place. Its build positions compact alike (grains appended since have none yet), so that it stays as good
  // as a build for the grains it knows (neighbor_list_patch() lists the others).
  NeighborList& nl = state.neighbors;
  const std::size_t rows = nl.row_start.empty() ? 0 : std::min<std::size_t>(nl.row_start.size() - 1, n);
  std::uint32_t out = 0;
  std::vector<std::uint32_t> row_start(kept + 1, 0);
  for (std::size_t a = 0; a < rows; ++a) {
    const std::uint32_t p0 = nl.row_start[a], p1 = nl.row_start[a + 1];
    if (!keep[a]) continue;
    for (std::uint32_t p = p0; p < p1; ++p) {
      const std::uint32_t b = nl.second[p];
      if (b >= n || !keep[b]) continue;
      nl.first[out] = renumber[a];
      nl.second[out] = renumber[b];
      nl.spring[out] = nl.spring[p];
      ++out;
    }
    row_start[renumber[a] + 1] = out;
  }
  for (std::size_t i = 0; i < kept; ++i) row_start[i + 1] = std::max(row_start[i + 1], row_start[i]);
  nl.row_start = std::move(row_start);
  nl.first.resize(out);
  nl.second.resize(out);
  nl.spring.resize(out);
  if (nl.x_at_build.size() <= n && nl.z_at_build.size() == nl.x_at_build.size()) {
    const std::vector<std::uint8_t> known(keep.begin(), keep.begin() + static_cast<std::ptrdiff_t>(nl.x_at_build.size()));
    compact(nl.x_at_build, known);
    compact(nl.z_at_build, known);
  } else {
    nl.x_at_build.clear();
    nl.z_at_build.clear();
  }
  // Grains appended since the last engine was made have no wall springs yet.
  for (PlaneWall& w : state.walls) w.spring.resize(n, 0.0), compact(w.spring, keep);
  for (SegmentWall& w : state.segments) w.spring.resize(n, 0.0), compact(w.spring, keep);
  state.forces_current = false;
  return removed;
}

}  // namespace wallforce::dem
