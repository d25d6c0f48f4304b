// The Verlet list: complete against a brute-force search, and the same list whether one thread or a team
// builds it (the team build is what advance() on several threads uses at every rebuild).
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "dem/neighbor_list.hpp"

using namespace wallforce::dem;

namespace {

constexpr double kLength = 0.04, kRadius = 5e-4, kSkin = 1.5e-4;

// A dense, disordered packing in a periodic strip (rows of jittered grains, the lowest row fixed), so that
// rows differ in length and many pairs touch.
Grains packing(std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.08, 0.08), size(0.9, 1.1);
  Grains g;
  const int per_row = static_cast<int>(kLength / (2.0 * kRadius));
  for (int row = 0; row < 12; ++row)
    for (int i = 0; i < per_row; ++i) {
      const double x = (i + 0.5 + jitter(rng)) * 2.0 * kRadius;
      const double z = (row + 0.5 + jitter(rng)) * 1.75 * kRadius;
      const double r = kRadius * size(rng);
      g.add(x, z, r, 1e-6, 1e-13, row == 0);
    }
  return g;
}

NeighborList team_build(const NeighborList& before, const Grains& g, int team, NeighborBuildScratch& scratch) {
  NeighborList list = before;
#pragma omp parallel num_threads(team)
  neighbor_list_build_team(list, g, kLength, kSkin, scratch);
  return list;
}

}  // namespace

TEST(NeighborList, ListsEveryPairWithinReachOnceAndCountsTheTouchingOnes) {
  const Grains g = packing(3);
  NeighborBuildScratch scratch;
  NeighborList list;
  neighbor_list_build_team(list, g, kLength, kSkin, scratch);
  ASSERT_EQ(list.row_start.size(), g.size() + 1);
  std::size_t expected = 0, all_touching = 0;
  for (std::size_t a = 0; a < g.size(); ++a) {
    std::vector<std::uint32_t> row;
    std::uint32_t touching = 0;
    for (std::size_t b = a + 1; b < g.size(); ++b) {
      if (g.fixed[a] && g.fixed[b]) continue;
      const double dx = periodic_difference(g.x[b] - g.x[a], kLength), dz = g.z[b] - g.z[a];
      const double r_sum = g.radius[a] + g.radius[b], r2 = dx * dx + dz * dz;
      if (r2 < (r_sum + kSkin) * (r_sum + kSkin)) row.push_back(static_cast<std::uint32_t>(b));
      if (r2 < r_sum * r_sum) ++touching;
    }
    const std::vector<std::uint32_t> listed(list.second.begin() + list.row_start[a],
                                            list.second.begin() + list.row_start[a + 1]);
    EXPECT_EQ(listed, row) << "row " << a;
    EXPECT_EQ(scratch.row_touching[a], touching) << "row " << a;
    expected += row.size();
    all_touching += touching;
  }
  EXPECT_EQ(list.pair_count(), expected);
  EXPECT_GT(expected, g.size()) << "the packing should be dense";
  EXPECT_GT(all_touching, g.size() / 2);
}

TEST(NeighborList, TeamBuildEqualsOneThreadsAndCarriesTheSprings) {
  Grains g = packing(11);
  NeighborList serial;
  neighbor_list_build(serial, g, kLength, kSkin);
  for (std::size_t p = 0; p < serial.pair_count(); ++p) serial.spring[p] = 1e-9 * static_cast<double>(p + 1);
  // The grains move by up to a skin, so pairs leave and enter the list and the springs must follow.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> step(-kSkin, kSkin);
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!g.fixed[i]) {
      g.x[i] += step(rng);
      g.z[i] += step(rng);
    }
  for (std::size_t i = 0; i < g.size(); ++i) g.x[i] += g.x[i] < 0.0 ? kLength : (g.x[i] >= kLength ? -kLength : 0.0);
  NeighborList rebuilt = serial;
  neighbor_list_build(rebuilt, g, kLength, kSkin);
  std::size_t carried = 0;
  for (double u : rebuilt.spring) carried += u != 0.0 ? 1 : 0;
  EXPECT_GT(carried, rebuilt.pair_count() / 2);
  EXPECT_LT(carried, rebuilt.pair_count()) << "some pairs should be new";
  for (int team : {1, 2, 3, 4}) {
    NeighborBuildScratch scratch;
    EXPECT_TRUE(team_build(serial, g, team, scratch) == rebuilt) << team << " threads";
    // Kept scratch (as the engine keeps it) gives the same list again.
    EXPECT_TRUE(team_build(serial, g, team, scratch) == rebuilt) << team << " threads, reused scratch";
  }
}
