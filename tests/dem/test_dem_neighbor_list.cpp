// The Verlet list: complete against a brute-force search, and the same list whether one thread or a team
// builds it (the team build is what advance() on several threads uses at every rebuild).
#include <algorithm>
#include <cmath>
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
  neighbor_list_build_team(list, g, kLength, kSkin, 0, scratch);
  return list;
}

}  // namespace

TEST(NeighborList, ListsEveryPairWithinReachOnceAndCountsTheTouchingOnes) {
  const Grains g = packing(3);
  NeighborBuildScratch scratch;
  NeighborList list;
  neighbor_list_build_team(list, g, kLength, kSkin, 0, scratch);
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
  neighbor_list_build(serial, g, kLength, kSkin, 0);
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
  neighbor_list_build(rebuilt, g, kLength, kSkin, 0);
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

namespace {

// Steps of a shear flow over the packing's fixed row (x velocity from 0 at the bed to v_top at the top) until
// the list goes stale, checking at every step before that the two guarantees of the stale test
// (neighbor_list.hpp): every touching pair is listed, and no grain has moved more than a skin.
int steps_until_stale(Grains g, NeighborList list, double dt, bool& missed, bool& too_far) {
  const double z_top = *std::max_element(g.z.begin(), g.z.end()), v_top = 0.5;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> wobble(-0.05, 0.05);
  std::vector<double> x0 = g.x, z0 = g.z;
  for (std::size_t i = 0; i < g.size(); ++i) g.vx[i] = g.fixed[i] ? 0.0 : v_top * g.z[i] / z_top;
  for (int step = 1; step < 100000; ++step) {
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (g.fixed[i]) continue;
      g.x[i] += dt * g.vx[i] * (1.0 + wobble(rng));
      g.z[i] += dt * v_top * wobble(rng);
      g.x[i] += g.x[i] < 0.0 ? kLength : (g.x[i] >= kLength ? -kLength : 0.0);
    }
    if (neighbor_list_stale(list, g, kLength, static_cast<std::uint64_t>(step), dt)) return step;
    for (std::size_t a = 0; a < g.size(); ++a) {
      const double moved = std::hypot(periodic_difference(g.x[a] - x0[a], kLength), g.z[a] - z0[a]);
      too_far |= moved > kSkin;
      for (std::size_t b = a + 1; b < g.size(); ++b) {
        if (g.fixed[a] && g.fixed[b]) continue;
        const double dx = periodic_difference(g.x[b] - g.x[a], kLength), dz = g.z[b] - g.z[a];
        const double r_sum = g.radius[a] + g.radius[b];
        if (dx * dx + dz * dz >= r_sum * r_sum) continue;
        const auto row = list.second.begin();
        missed |= !std::binary_search(row + list.row_start[a], row + list.row_start[a + 1], static_cast<std::uint32_t>(b));
      }
    }
  }
  return 100000;
}

}  // namespace

TEST(NeighborList, TheDriftDoublesTheStepsBetweenBuildsInAShearFlowAndMissesNoContact) {
  Grains g = packing(17);
  const double z_top = *std::max_element(g.z.begin(), g.z.end());
  for (std::size_t i = 0; i < g.size(); ++i) g.vx[i] = g.fixed[i] ? 0.0 : 0.5 * g.z[i] / z_top;
  NeighborList list;
  neighbor_list_build(list, g, kLength, kSkin, 0);
  EXPECT_NEAR(list.drift_vx, 0.25, 1e-12) << "the middle of [0, v_top]";
  NeighborList no_drift = list;
  no_drift.drift_vx = no_drift.drift_vz = 0.0;
  const double dt = 1e-6;
  bool missed = false, too_far = false;
  const int with = steps_until_stale(g, list, dt, missed, too_far);
  const int without = steps_until_stale(g, no_drift, dt, missed, too_far);
  EXPECT_FALSE(missed) << "a touching pair was not listed before the list went stale";
  EXPECT_FALSE(too_far) << "a grain moved more than a skin before the list went stale";
  // Without the drift the top grains go stale after skin / 2 / v_top = 150 steps; with it after about twice.
  EXPECT_NEAR(without, 150, 10);
  EXPECT_GT(with, 1.8 * without);
  // A drift that carries the frame beyond skin/2 is stale even when no grain moved, and so is a damaged one.
  NeighborList far = list;
  far.drift_vx = 1.0;
  EXPECT_TRUE(neighbor_list_stale(far, g, kLength, 80, dt));
  far.drift_vx = std::nan("");
  EXPECT_TRUE(neighbor_list_stale(far, g, kLength, 1, dt));
}
