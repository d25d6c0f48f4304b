#pragma once
// Verlet neighbour list built with linked cells, periodic in x, with the tangential contact history.
//
// Scheme: cells of side >= 2 r_max + skin; every pair closer than r_a + r_b + skin is listed once (a < b)
// in compressed rows: row a holds its partners b > a in increasing order. Pairs of two fixed grains are
// left out. The list is rebuilt when some grain has moved more than skin/2 since the last build, which
// guarantees that no contact is missed in between (two grains approach by at most skin). Build cost O(N).
// The tangential springs live beside the pairs; a rebuild carries each surviving pair's spring over by
// merging the old and new sorted rows, so the history survives rebuilds. A transposed index (pairs in which
// a grain is the larger index) lets forces be gathered per grain in a fixed order: results do not depend
// on the number of threads.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/grains.hpp"

namespace wallforce::dem {

struct NeighborList {
  std::vector<std::uint32_t> row_start;     // size N + 1: pairs of a are [row_start[a], row_start[a+1])
  std::vector<std::uint32_t> first;         // a of each pair
  std::vector<std::uint32_t> second;        // b of each pair
  std::vector<double> spring;               // tangential spring u of each pair [m]
  std::vector<std::uint32_t> column_start;  // size N + 1: transposed index
  std::vector<std::uint32_t> column_pair;   // pair ids where the grain is b, increasing a
  std::vector<double> x_at_build, z_at_build;  // positions at the last build
  double skin = 0.0;                        // m
  std::uint64_t builds = 0;

  std::size_t pair_count() const { return first.size(); }
  bool operator==(const NeighborList&) const = default;
};

/// Periodic minimum-image difference along x.
inline double periodic_difference(double dx, double length_x) {
  return dx > 0.5 * length_x ? dx - length_x : (dx < -0.5 * length_x ? dx + length_x : dx);
}

/// Rebuilds the list for the current positions, carrying the springs of pairs that persist.
void neighbor_list_build(NeighborList& list, const Grains& grains, double length_x, double skin);

/// True when some grain has moved more than skin/2 since the last build (or the list was never built).
bool neighbor_list_stale(const NeighborList& list, const Grains& grains, double length_x);

}  // namespace wallforce::dem
