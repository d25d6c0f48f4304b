// The paper's findings on the wall scene (Faug et al. 2009, Sec. II B 2 and IV): a long run (label "long")
// at theta = 20 deg, in the dense regime (theta_min < theta < theta_max), with the data set's sizes
// (data/dem_wall/dem_wall_sweep.toml: h1 ~ 12 d, cell 40 d, channel 2 H/tan(theta - theta_min) + 20 d).
// Expected figures and their tolerances are set from our sweep (docs/dem_wall.md) and the paper's
// statements; each tolerance is explained where it is checked.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "dem/wall_scene.hpp"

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
  // Paper, Fig. 8b: in the dense regime Fn scales like F0_hydro "but it is four times greater". Our minimal
  // domain gives LONG_RATIO_NOTE; the tolerance admits a factor between 2.5 and 8.
  EXPECT_GT(ratio, 2.5);
  EXPECT_LT(ratio, 8.0);
  // Paper, conclusion: the mean tangential force is close to zero. We ask |Ft| < 10 % of Fn.
  EXPECT_LT(std::abs(r.tangential_force.mean), 0.1 * r.normal_force.mean);
  // Paper, Fig. 6b: theta - alpha_zm ~ theta_min = 14 deg. Our dead-zone angle comes from the area of the
  // time-averaged dead cells; a band of +-6 deg covers the scatter of the paper's own points (8-20 deg).
  EXPECT_NEAR(c.slope_deg - r.alpha_zm_deg, theta_min, 6.0);
  // Paper, Fig. 7b: mu_zm close to tan(theta_min) = 0.25; the basal friction under the dead zone fluctuates
  // strongly (force chains), so we allow +-0.15.
  EXPECT_NEAR(r.mu_zm, std::tan(theta_min * M_PI / 180.0), 0.15);
}
