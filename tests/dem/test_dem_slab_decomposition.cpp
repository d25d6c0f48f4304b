// The slab decomposition of the threaded step (dem/slab_decomposition.hpp): what each slab holds, against the
// engine's own list, and how the shares follow the threads' timings. That the steps on slabs are bitwise the
// serial ones is tested in test_dem_chute.cpp (Threads.*) and test_dem_energy.cpp (InRunChecks.*).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "dem/dem_engine.hpp"
#include "dem/slab_decomposition.hpp"
#include "tests/support/small_chute.hpp"

using namespace wallforce::dem;

namespace {

DemState settled_chute() {
  const ChuteConfig c = wallforce::test::small_chute();
  DemEngine settle(chute_setup(c), chute_build(c).dem);
  settle.advance(20000);  // a collapsed, flowing layer over the fixed base
  return settle.state();
}

struct Cut {
  SlabCut cut;
  std::vector<Slab> slabs;
};

Cut cut_into(const DemState& s, double length_x, const std::vector<double>& share) {
  Cut c;
  std::vector<double> damping(s.neighbors.pair_count());
  for (std::size_t p = 0; p < damping.size(); ++p) damping[p] = 1.0 + static_cast<double>(p);  // tells pairs apart
  std::vector<std::uint32_t> fixed;
  for (std::size_t i = 0; i < s.grains.size(); ++i)
    if (s.grains.fixed[i]) fixed.push_back(static_cast<std::uint32_t>(i));
  slab_partition(s.grains, s.neighbors, length_x, share, c.cut, c.slabs);
  for (std::size_t t = 0; t < share.size(); ++t) slab_sort_pairs(t, share.size(), s.neighbors, c.cut);
  for (std::size_t t = 0; t < share.size(); ++t)
    slab_extract(t, s.grains, s.neighbors, damping, fixed, 0.0, -9.81, c.cut, c.slabs[t]);
  for (Slab& slab : c.slabs) slab_link_ghosts(c.cut, slab);
  return c;
}

}  // namespace

TEST(SlabDecomposition, EachSlabListsEveryPairOfItsGrainsInTheListsOrder) {
  const DemState s = settled_chute();
  const ChuteConfig config = wallforce::test::small_chute();
  const double length_x = chute_setup(config).length_x;
  const NeighborList& nl = s.neighbors;
  const std::size_t n = s.grains.size();
  ASSERT_GT(nl.pair_count(), 100u);
  for (const std::vector<double>& share : {std::vector<double>{0.3, 0.7}, std::vector<double>{1.0 / 3, 1.0 / 3, 1.0 / 3}}) {
    const Cut c = cut_into(s, length_x, share);
    std::vector<int> owners(n, 0);
    std::vector<int> spring_writers(nl.pair_count(), 0);
    double total_work = 0.0;
    for (const Slab& slab : c.slabs) total_work += slab.work;
    for (std::size_t t = 0; t < c.slabs.size(); ++t) {
      const Slab& slab = c.slabs[t];
      for (std::size_t k = 0; k < slab.owned; ++k) {
        ++owners[slab.global[k]];
        EXPECT_EQ(c.cut.owner[slab.global[k]], t);
        EXPECT_EQ(slab.x[k], s.grains.x[slab.global[k]]);
      }
      // The global pairs with an owned grain, all of them, in increasing order, oriented as in the list.
      std::vector<std::uint32_t> expected;
      for (std::uint32_t p = 0; p < nl.pair_count(); ++p)
        if (c.cut.owner[nl.first[p]] == t || c.cut.owner[nl.second[p]] == t) expected.push_back(p);
      ASSERT_EQ(slab.global_pair, expected) << "slab " << t << " of " << share.size();
      for (std::size_t q = 0; q < slab.first.size(); ++q) {
        const std::uint32_t p = slab.global_pair[q];
        EXPECT_EQ(slab.global[slab.first[q]], nl.first[p]);
        EXPECT_EQ(slab.global[slab.second[q]], nl.second[p]);
        EXPECT_EQ(slab.spring[q], nl.spring[p]);
        EXPECT_EQ(slab.damping[q], 1.0 + p);
        spring_writers[p] += slab.writes_spring[q];
      }
      // A ghost is found in its owner's exports, and only a partner of an owned grain is a ghost.
      for (std::size_t j = 0; j + slab.owned < slab.global.size(); ++j) {
        const std::uint32_t i = slab.global[slab.owned + j];
        EXPECT_NE(c.cut.owner[i], t);
        const Slab& owner = c.slabs[slab.ghost_slab[j]];
        ASSERT_LT(slab.ghost_slot[j], owner.exported.size());
        EXPECT_EQ(owner.global[owner.exported[slab.ghost_slot[j]]], i);
      }
      // A run of columns holding about its share of the work (a column is a small part of it here).
      EXPECT_NEAR(slab.work / total_work, share[t], 0.08) << "slab " << t;
      if (t + 1 < c.slabs.size()) {
        const Slab& next = c.slabs[t + 1];
        double x_max = 0.0, x_next_min = length_x;
        for (std::size_t k = 0; k < slab.owned; ++k) x_max = std::max(x_max, s.grains.x[slab.global[k]]);
        for (std::size_t k = 0; k < next.owned; ++k) x_next_min = std::min(x_next_min, s.grains.x[next.global[k]]);
        EXPECT_LE(x_max, x_next_min) << "slabs in order along x";
      }
    }
    EXPECT_EQ(std::count(owners.begin(), owners.end(), 1), static_cast<long>(n)) << "each grain owned once";
    EXPECT_EQ(std::count(spring_writers.begin(), spring_writers.end(), 1), static_cast<long>(nl.pair_count()))
        << "each spring written back by one slab";
  }
}

TEST(SlabDecomposition, GhostsFollowTheirOwnersAndGatherWritesBackWhatSlabsOwn) {
  DemState s = settled_chute();
  const double length_x = chute_setup(wallforce::test::small_chute()).length_x;
  Cut c = cut_into(s, length_x, {0.5, 0.5});
  std::size_t ghosts = 0;
  for (Slab& slab : c.slabs) {
    ghosts += slab.global.size() - slab.owned;
    for (std::size_t k = 0; k < slab.owned; ++k) {  // a step's new kinematics and forces
      slab.x[k] += 1e-4;
      slab.vz[k] = 0.5 + slab.global[k];
      slab.omega[k] = -1.0 * slab.global[k];
      slab.fx[k] = 2.0 * slab.global[k];
    }
    for (double& u : slab.spring) u += 1e-6;
    slab_export(slab, 1);
  }
  ASSERT_GT(ghosts, 0u) << "the two slabs touch";
  for (Slab& slab : c.slabs) slab_import_ghosts(slab, c.slabs, 1);
  for (const Slab& slab : c.slabs)
    for (std::size_t k = slab.owned; k < slab.global.size(); ++k) {
      const std::uint32_t i = slab.global[k];
      EXPECT_EQ(slab.x[k], s.grains.x[i] + 1e-4);
      EXPECT_EQ(slab.vz[k], 0.5 + i);
      EXPECT_EQ(slab.omega[k], -1.0 * i);
    }
  const DemState before = s;
  for (const Slab& slab : c.slabs) slab_gather(slab, s.grains, s.neighbors);
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    EXPECT_EQ(s.grains.x[i], before.grains.x[i] + 1e-4);
    EXPECT_EQ(s.grains.fx[i], 2.0 * i);
  }
  for (std::size_t p = 0; p < s.neighbors.pair_count(); ++p)
    EXPECT_EQ(s.neighbors.spring[p], before.neighbors.spring[p] + 1e-6);
}

TEST(SlabDecomposition, SharesMoveTowardEqualTimes) {
  std::vector<Slab> slabs(2);
  slabs[0].work = slabs[1].work = 10.0;
  std::vector<double> share{0.5, 0.5};
  // Thread 1 took twice as long for the same work: equal times give it a third.
  ASSERT_TRUE(slab_shares(slabs, {1.0, 2.0}, 1.0, share));
  EXPECT_NEAR(share[0], 2.0 / 3, 1e-15);
  EXPECT_NEAR(share[1], 1.0 / 3, 1e-15);
  share = {0.5, 0.5};
  ASSERT_TRUE(slab_shares(slabs, {1.0, 2.0}, 0.5, share));
  EXPECT_NEAR(share[0], 0.5 + 0.5 * (2.0 / 3 - 0.5), 1e-15);
  // A thread without a timing leaves the shares as they are.
  EXPECT_FALSE(slab_shares(slabs, {1.0, 0.0}, 1.0, share));
  EXPECT_NEAR(share[0], 0.5 + 0.5 * (2.0 / 3 - 0.5), 1e-15);
}
