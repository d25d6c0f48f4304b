#pragma once
// Verlet neighbour list built with linked cells, periodic in x, with the tangential contact history.
//
// Scheme: cells of side >= 2 r_max + skin; every pair closer than r_a + r_b + skin is listed once (a < b)
// in compressed rows: row a holds its partners b > a in increasing order. Pairs of two fixed grains are
// left out. The list is rebuilt when some grain has moved more than skin/2 since the last build, which
// guarantees that no contact is missed in between (two grains approach by at most skin). Build cost O(N).
// The tangential springs live beside the pairs; a rebuild carries each surviving pair's spring over by
// merging the old and new sorted rows, so the history survives rebuilds. Rows are independent of each other,
// so a team of threads builds them in blocks of grains and the list is the same for any team size.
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

/// Grains binned into cells (row-major, x fastest), for the build.
struct CellGrid {
  int nx = 1, nz = 1;
  double cell_x = 0.0, cell_z = 0.0, z_min = 0.0;
  std::vector<std::uint32_t> start;  // size nx*nz + 1: cell c holds items[start[c], start[c+1])
  std::vector<std::uint32_t> items;
  std::vector<std::uint32_t> cell_of;  // cell of each grain

  int index_x(double x) const;
  int index_z(double z) const;
};

/// What a build keeps between calls so that rebuilding allocates nothing in the steady state: the cells,
/// the previous list's rows (for the springs) and each thread's rows before they are joined.
struct NeighborBuildScratch {
  CellGrid grid;
  std::vector<std::uint32_t> old_row_start, old_second;
  std::vector<double> old_spring;
  struct Rows {
    std::vector<std::uint32_t> second, row;
    std::vector<double> spring;
  };
  std::vector<Rows> rows;  // one per thread of the team
  // How many of each row's pairs touched when the list was built (build number `touching_of_build`): a
  // measure of the row's force work, for splitting it between threads.
  std::vector<std::uint32_t> row_touching;
  std::uint64_t touching_of_build = 0;
};

/// Rebuilds the list for the current positions, carrying the springs of pairs that persist.
void neighbor_list_build(NeighborList& list, const Grains& grains, double length_x, double skin);

/// The same build, shared by the OpenMP team that calls it: every thread of the enclosing parallel region
/// must call it (its worksharing constructs are orphaned); outside a region it runs on the calling thread.
/// The list is identical to neighbor_list_build()'s for any team size. skin > 0 is the caller's to check,
/// since nothing may throw out of a parallel region.
void neighbor_list_build_team(NeighborList& list, const Grains& grains, double length_x, double skin,
                              NeighborBuildScratch& scratch);

/// True when some grain has moved more than skin/2 since the last build (or the list was never built).
bool neighbor_list_stale(const NeighborList& list, const Grains& grains, double length_x);

}  // namespace wallforce::dem
