// The rough base as a choice (issue 19, item 1): the default row is the one every committed data set was
// made on (same grains, same random draws), a spaced row is evenly pitched and jittered within its bound, a
// second row sits below the first as a hexagonal stack, and a row grains would fall through is refused.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "dem/chute_scene.hpp"
#include "dem/lammps_deck.hpp"
#include "dem/rough_base.hpp"
#include "tests/support/small_chute.hpp"

using namespace wallforce::dem;

namespace {

constexpr double kLength = 0.05;  // 50 d

BaseRoughness spaced(double spacing_over_d, double jitter_over_d, int rows) {
  BaseRoughness b;
  b.arrangement = BaseArrangement::spaced;
  b.spacing_over_d = spacing_over_d;
  b.jitter_over_d = jitter_over_d;
  b.rows = rows;
  return b;
}

}  // namespace

TEST(RoughBase, DefaultRowDrawsWhatItAlwaysDrew) {
  // The touching row's own description (rough_base.hpp), redone from the same stream: diameters drawn until
  // the next would overrun L, laid from x = 0 with the leftover shared as equal gaps, all on z = 0. The stream
  // must be left where that leaves it, so the flowing grains drawn next are the committed data sets' grains.
  const GrainMaterial mat;
  Grains g;
  SplitMix64 rng{7}, reference{7};
  const std::size_t n = rough_base_build(g, kLength, mat, BaseRoughness{}, rng);
  std::vector<double> d;
  double used = 0.0;
  for (;;) {
    const double next = draw_diameter(reference, mat.diameter, mat.polydispersity);
    if (used + next > kLength) break;
    d.push_back(next);
    used += next;
  }
  ASSERT_EQ(n, d.size());
  ASSERT_EQ(g.size(), n);
  const double gap = (kLength - used) / static_cast<double>(n);
  double left = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(g.radius[i], 0.5 * d[i]);
    EXPECT_EQ(g.x[i], left + 0.5 * d[i]);
    EXPECT_EQ(g.z[i], 0.0);
    EXPECT_TRUE(g.fixed[i]);
    left += d[i] + gap;
  }
  EXPECT_EQ(rng.next(), reference.next());
}

TEST(RoughBase, SpacedRowIsEvenlyPitchedAndJitteredWithinItsBound) {
  const GrainMaterial mat;
  BaseRoughness base = spaced(1.0, 0.25, 1);
  Grains g;
  SplitMix64 rng{11};
  const std::size_t n = rough_base_build(g, 0.4, mat, base, rng);  // 400 d: enough offsets for their spread
  ASSERT_EQ(n, 400u);
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(g.x[i], (static_cast<double>(i) + 0.5) * 1e-3, 1e-15);
    EXPECT_LE(std::abs(g.z[i]), 0.25e-3);
    sum += g.z[i];
    sum2 += g.z[i] * g.z[i];
  }
  // uniform in +-j d: mean 0 (SE j d / sqrt(3 n) = 7.2e-6 m), standard deviation j d / sqrt(3) = 1.44e-4 m
  EXPECT_NEAR(sum / n, 0.0, 4.0 * 0.25e-3 / std::sqrt(3.0 * n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.25e-3 / std::sqrt(3.0), 0.1 * 0.25e-3 / std::sqrt(3.0));
  // the pitch is the period over whole grains: 50 d at 1.3 d gives 38 grains, 1.3158 d apart
  base.spacing_over_d = 1.3;
  base.jitter_over_d = 0.0;
  Grains h;
  ASSERT_EQ(rough_base_build(h, kLength, mat, base, rng), 38u);
  EXPECT_NEAR(h.x[1] - h.x[0], kLength / 38.0, 1e-15);
}

TEST(RoughBase, SecondRowSitsBelowHalfAPitchAlong) {
  const GrainMaterial mat;
  const BaseRoughness base = spaced(1.5, 0.0, 2);
  Grains g;
  SplitMix64 rng{3};
  const std::size_t n = rough_base_build(g, kLength, mat, base, rng);
  ASSERT_EQ(n % 2, 0u);
  const std::size_t row = n / 2;
  const double pitch = kLength / static_cast<double>(row);
  for (std::size_t i = 0; i < row; ++i) {
    EXPECT_EQ(g.z[i], 0.0);
    EXPECT_NEAR(g.z[row + i], -0.5 * std::sqrt(3.0) * pitch, 1e-15);
    EXPECT_NEAR(g.x[row + i], std::fmod(g.x[i] + 0.5 * pitch, kLength), 1e-15);
    EXPECT_TRUE(g.fixed[row + i]);
  }
}

TEST(RoughBase, ARowGrainsWouldFallThroughIsRefusedNamingTheKey) {
  ChuteConfig c;
  c.base = spaced(1.45, 0.0, 1);
  c.material.polydispersity = 0.3;  // grains of 0.7 d pass a pitch above 1.4 d
  try {
    chute_validate(c);
    FAIL() << "a one-row base at 1.45 d with p = 0.3 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("key 'base.spacing_over_d' = 1.45 must be in [1, 1.33)"), std::string::npos)
        << e.what();
  }
  c.base.rows = 2;
  EXPECT_NO_THROW(chute_validate(c));
  c.base.spacing_over_d = 1.6;  // beyond the key's own range
  EXPECT_THROW(chute_validate(c), std::invalid_argument);
}

TEST(RoughBase, ChuteOnASpacedJitteredBaseKeepsItsGrainsAboveTheBase) {
  ChuteConfig c = wallforce::test::small_chute();
  c.base = spaced(1.0, 0.25, 1);
  ChuteRunner r(chute_build(c));
  r.run();
  const Grains& g = r.engine().state().grains;
  double lowest_base = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.fixed[i]) lowest_base = std::min(lowest_base, g.z[i]);
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!g.fixed[i]) {
      EXPECT_GT(g.z[i], lowest_base) << "grain " << i;
    }
  EXPECT_GT(r.result().mean_velocity.mean, 0.0);
}

TEST(RoughBase, TheLammpsDeckCarriesTheChosenBase) {
  ChuteConfig c = wallforce::test::small_chute();
  c.base = spaced(1.2, 0.3, 2);
  const ChuteCheckpoint cp = chute_build(c);
  const LammpsDeck deck = lammps_chute_deck(cp);
  // Atoms lines: id type diameter density x y z; the base is type 2, at our (x, z) as LAMMPS's (x, y)
  std::istringstream in(deck.data.substr(deck.data.find("Atoms # sphere")));
  std::string line;
  std::getline(in, line);
  std::size_t base = 0, id = 0;
  while (std::getline(in, line) && line.rfind("Velocities", 0) != 0) {
    if (line.empty()) continue;
    std::istringstream row(line);
    int type = 0;
    double diameter = 0, density = 0, x = 0, y = 0;
    row >> id >> type >> diameter >> density >> x >> y;
    if (type != 2) continue;
    const std::size_t i = id - 1;
    ASSERT_TRUE(cp.dem.grains.fixed[i]);
    EXPECT_EQ(x, cp.dem.grains.x[i]);
    EXPECT_EQ(y, cp.dem.grains.z[i]);
    ++base;
  }
  EXPECT_EQ(base, cp.base_grains);
}
