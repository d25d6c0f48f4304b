// The paper's findings on the wall scene (Faug et al. 2009, Sec. II B 2 and IV): a long run (label "long")
// at theta = 20 deg, in the dense regime (theta_min < theta < theta_max), with the data set's sizes
// (the first DEM wall data set, h1 ~ 12 d, cell 40 d, channel 2 H/tan(theta - theta_min) + 20 d, 1 s averages).
// Expected figures and their tolerances are set from our sweep (docs/dem_wall.md) and the paper's
// statements; each tolerance is explained where it is checked. About 3 min on one free core.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "dem/wall/wall_runner.hpp"

using namespace wallforce::dem;

TEST(WallSceneLong, PaperFindingsInTheDenseRegime) {
  WallConfig w;
  ChuteConfig& c = w.control;
  c.slope_deg = 20.0;
  c.length_over_d = 40.0;
  c.depth_over_d = 12.0;
  c.seed = 11;
  c.sample_interval = 0.01;
  c.steady_window = 0.1;
  c.max_transient = 1.5;
  c.averaging_time = 0.4;
  w.upstream_factor = 2.0;
  w.upstream_min_over_d = 40.0;
  w.upstream_max_over_d = 250.0;
  w.max_transient = 2.0;
  w.averaging_time = 1.0;
  WallRunner run(w);
  run.run();
  ASSERT_TRUE(run.finished());
  const WallResult r = run.result();
  const double theta = c.slope_deg * M_PI / 180.0;
  const double rho1 = c.material.density * r.incoming.phi1;
  const double f0 = 0.5 * rho1 * c.gravity * std::cos(theta) * r.incoming.h1 * r.incoming.h1;
  const double ratio = r.normal_force.mean / f0;
  const double theta_min = w.theta_min_deg;
  std::printf("%s\n", fmt::format("theta = 20: Fn = {:.4g} +- {:.2g} N/m, Fn/F0_hydro = {:.3f}, Ft = {:.3g} N/m, "
                                  "L/H = {:.2f}, theta - alpha_zm = {:.2f} deg, mu_zm = {:.3f} (tan theta_min = {:.3f})",
                                  r.normal_force.mean, r.normal_force_ci, ratio, r.tangential_force.mean,
                                  r.dead_zone_length / r.wall_height, c.slope_deg - r.alpha_zm_deg, r.mu_zm,
                                  std::tan(theta_min * M_PI / 180.0))
                          .c_str());
  EXPECT_EQ(r.initial_grains + r.grains_in, r.grains_out + r.grains_held);
  // Measured (this run was bitwise the 20 deg run of the first data set, docs/dem_wall.md): Fn = 4.654 +- 0.27
  // N/m, Fn/F0_hydro = 5.24, Ft = 0.016 N/m, L/H = 9.21, theta - alpha_zm = 13.69 deg, mu_zm = 0.251.
  // Paper, Fig. 8b: in the dense regime Fn scales like F0_hydro "but it is four times greater". Our dense-range
  // ratios are 4.0-7.3 (16-24 deg, h1 ~ 12 d, 1 s averages); the band [2.5, 8] is that spread with the
  // paper's 4 inside, not a claim of agreement to better than a factor of two.
  EXPECT_GT(ratio, 2.5);
  EXPECT_LT(ratio, 8.0);
  // Paper, conclusion: the mean tangential force is close to zero. Measured 0.3 % of Fn; we ask < 10 %, the
  // size of the 95 % CI on Ft (+-0.1 N/m) against Fn.
  EXPECT_LT(std::abs(r.tangential_force.mean), 0.1 * r.normal_force.mean);
  // Paper, Fig. 6b: theta - alpha_zm ~ theta_min = 14 deg. Measured 13.7; the dead zone is resolved on cells
  // of d, so L and the dead height carry +-1 cell, i.e. +-0.6 deg at L = 116 d, H = 12 d; our dense-range
  // values spread over 12.4-13.7 deg. Tolerance +-3 deg.
  EXPECT_NEAR(c.slope_deg - r.alpha_zm_deg, theta_min, 3.0);
  // Paper, Fig. 6c: L ~ H / tan(theta - theta_min) = 9.5 H at 20 deg. Measured 9.2; +-30 %.
  EXPECT_NEAR(r.dead_zone_length / r.wall_height, 1.0 / std::tan((c.slope_deg - theta_min) * M_PI / 180.0), 2.9);
  // Paper, Fig. 7b: mu_zm close to tan(theta_min) = 0.249. Measured 0.251; the basal friction under the
  // dead zone fluctuates strongly (force chains) and our dense-range values spread over 0.23-0.27: +-0.05.
  EXPECT_NEAR(r.mu_zm, std::tan(theta_min * M_PI / 180.0), 0.05);
}
