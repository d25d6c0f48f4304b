#pragma once
// The periodic-cell feed's inlet: which channel grains the feed's ghosts press into too deeply (the one-way
// coupling's failure; WallRunner::absorb_crushed() in feed_periodic_cell.cpp says why they are absorbed).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/grains.hpp"
#include "dem/neighbor_list.hpp"

namespace wallforce::dem {

/// Marks keep[b] = 0 for every grain b >= ghosts_end that a ghost a in [ghosts_begin, ghosts_end) overlaps by
/// more than `limit` (r_a + r_b), from the pairs of the list (a pair sits in the row of its lower index, so a
/// ghost's row holds its pairs with the grains after the ghosts); grains already marked are skipped. Returns
/// how many it marked. Non-periodic coordinates (the wall channel never wraps).
inline std::size_t mark_pressed_by_ghosts(const Grains& grains, const NeighborList& list, std::size_t ghosts_begin,
                                          std::size_t ghosts_end, double limit, std::vector<std::uint8_t>& keep) {
  if (list.row_start.size() < ghosts_end + 1) return 0;  // no list yet
  std::size_t marked = 0;
  const double reach = 1.0 - limit;
  for (std::size_t a = ghosts_begin; a < ghosts_end; ++a)
    for (std::uint32_t p = list.row_start[a]; p < list.row_start[a + 1]; ++p) {
      const std::size_t b = list.second[p];
      if (b < ghosts_end || b >= keep.size() || !keep[b]) continue;
      const double r_sum = grains.radius[a] + grains.radius[b];
      const double dx = grains.x[b] - grains.x[a], dz = grains.z[b] - grains.z[a];
      if (dx * dx + dz * dz < reach * reach * r_sum * r_sum) keep[b] = 0, ++marked;
    }
  return marked;
}

}  // namespace wallforce::dem
