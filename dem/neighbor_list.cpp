#include "dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wallforce::dem {

namespace {

struct CellGrid {
  int nx = 1, nz = 1;
  double cell_x = 0.0, cell_z = 0.0, z_min = 0.0;
  std::vector<std::uint32_t> start;  // size nx*nz + 1
  std::vector<std::uint32_t> items;

  int index_x(double x) const { return std::clamp(static_cast<int>(x / cell_x), 0, nx - 1); }
  int index_z(double z) const { return std::clamp(static_cast<int>((z - z_min) / cell_z), 0, nz - 1); }
};

CellGrid bin_grains(const Grains& g, double length_x, double cell) {
  CellGrid grid;
  const std::size_t n = g.size();
  double z_min = g.z[0], z_max = g.z[0];
  for (std::size_t i = 1; i < n; ++i) {
    z_min = std::min(z_min, g.z[i]);
    z_max = std::max(z_max, g.z[i]);
  }
  grid.z_min = z_min;
  // Fewer than three columns would make the stencil visit one column twice; one column is then exact.
  grid.nx = static_cast<int>(length_x / cell);
  if (grid.nx < 3) grid.nx = 1;
  grid.cell_x = length_x / grid.nx;
  grid.nz = static_cast<int>((z_max - z_min) / cell) + 1;
  grid.cell_z = cell;
  const std::size_t cells = static_cast<std::size_t>(grid.nx) * grid.nz;
  grid.start.assign(cells + 1, 0);
  std::vector<std::uint32_t> cell_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = static_cast<std::uint32_t>(grid.index_z(g.z[i]) * grid.nx + grid.index_x(g.x[i]));
    ++grid.start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) grid.start[c + 1] += grid.start[c];
  grid.items.resize(n);
  std::vector<std::uint32_t> fill(grid.start.begin(), grid.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) grid.items[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  return grid;
}

}  // namespace

void neighbor_list_build(NeighborList& list, const Grains& g, double length_x, double skin) {
  const std::size_t n = g.size();
  if (!(skin > 0.0)) throw std::invalid_argument("neighbor skin must be in (0, inf) m");
  NeighborList old;
  std::swap(old.row_start, list.row_start);
  std::swap(old.second, list.second);
  std::swap(old.spring, list.spring);
  list.first.clear();
  list.skin = skin;
  list.row_start.assign(n + 1, 0);
  if (n == 0) return;

  const double r_max = *std::max_element(g.radius.begin(), g.radius.end());
  const CellGrid grid = bin_grains(g, length_x, 2.0 * r_max + skin);
  const int dx_lo = grid.nx == 1 ? 0 : -1, dx_hi = grid.nx == 1 ? 0 : 1;

  const std::size_t old_n = old.row_start.empty() ? 0 : old.row_start.size() - 1;
  std::vector<std::uint32_t> row;
  for (std::size_t a = 0; a < n; ++a) {
    row.clear();
    const int cx = grid.index_x(g.x[a]), cz = grid.index_z(g.z[a]);
    for (int oz = -1; oz <= 1; ++oz) {
      const int jz = cz + oz;
      if (jz < 0 || jz >= grid.nz) continue;
      for (int ox = dx_lo; ox <= dx_hi; ++ox) {
        const int jx = (cx + ox + grid.nx) % grid.nx;
        const std::size_t c = static_cast<std::size_t>(jz) * grid.nx + jx;
        for (std::uint32_t k = grid.start[c]; k < grid.start[c + 1]; ++k) {
          const std::uint32_t b = grid.items[k];
          if (b <= a || (g.fixed[a] && g.fixed[b])) continue;
          const double dx = periodic_difference(g.x[b] - g.x[a], length_x);
          const double dz = g.z[b] - g.z[a];
          const double reach = g.radius[a] + g.radius[b] + skin;
          if (dx * dx + dz * dz < reach * reach) row.push_back(b);
        }
      }
    }
    std::sort(row.begin(), row.end());
    // Carry springs: the old and new rows of a are both sorted by partner.
    std::uint32_t o = a < old_n ? old.row_start[a] : 0;
    const std::uint32_t o_end = a < old_n ? old.row_start[a + 1] : 0;
    for (std::uint32_t b : row) {
      while (o < o_end && old.second[o] < b) ++o;
      list.first.push_back(static_cast<std::uint32_t>(a));
      list.second.push_back(b);
      list.spring.push_back(o < o_end && old.second[o] == b ? old.spring[o] : 0.0);
    }
    list.row_start[a + 1] = static_cast<std::uint32_t>(list.first.size());
  }

  list.column_start.assign(n + 1, 0);
  for (std::uint32_t b : list.second) ++list.column_start[b + 1];
  for (std::size_t i = 0; i < n; ++i) list.column_start[i + 1] += list.column_start[i];
  list.column_pair.resize(list.second.size());
  std::vector<std::uint32_t> fill(list.column_start.begin(), list.column_start.end() - 1);
  for (std::uint32_t p = 0; p < list.second.size(); ++p) list.column_pair[fill[list.second[p]]++] = p;

  list.x_at_build = g.x;
  list.z_at_build = g.z;
  ++list.builds;
}

bool neighbor_list_stale(const NeighborList& list, const Grains& g, double length_x) {
  if (list.x_at_build.size() != g.size()) return true;
  const double limit2 = 0.25 * list.skin * list.skin;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double dx = periodic_difference(g.x[i] - list.x_at_build[i], length_x);
    const double dz = g.z[i] - list.z_at_build[i];
    if (dx * dx + dz * dz > limit2) return true;
  }
  return false;
}

}  // namespace wallforce::dem
