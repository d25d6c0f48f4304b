// Long validation (ctest label "long", about a minute): steady uniform flow on the periodic chute.
//  - momentum balance: basal mu* = tau_b / sigma_b = tan(theta) within 1 % (basal stresses are exact time
//    averages of the base impulse); bulk tau_xz / sigma_zz = tan(theta) within max(1 %, 2 SE), the bulk
//    stresses being instantaneous samples whose standard error is reported;
//  - a Bagnold-like velocity profile: u(z) = u_0 + A (h^{3/2} - (h - z)^{3/2}) fits with R^2 > 0.99 and
//    better than a straight line.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "dem/chute_scene.hpp"

using namespace wallforce::dem;

namespace {
// Least-squares fit y = a + b f(x); returns R^2.
double fit_r2(const std::vector<double>& f, const std::vector<double>& y) {
  const double n = static_cast<double>(y.size());
  double sf = 0, sy = 0, sff = 0, sfy = 0;
  for (std::size_t i = 0; i < y.size(); ++i) sf += f[i], sy += y[i], sff += f[i] * f[i], sfy += f[i] * y[i];
  const double b = (n * sfy - sf * sy) / (n * sff - sf * sf), a = (sy - b * sf) / n;
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    ss_res += (y[i] - a - b * f[i]) * (y[i] - a - b * f[i]);
    ss_tot += (y[i] - sy / n) * (y[i] - sy / n);
  }
  return 1.0 - ss_res / ss_tot;
}
}  // namespace

TEST(ChuteSteadyLong, MomentumBalanceAndBagnoldProfile) {
  ChuteConfig c;
  c.length_over_d = 40.0;
  c.depth_over_d = 10.0;
  c.slope_deg = 21.0;
  c.sample_interval = 0.005;
  c.steady_window = 0.25;
  c.max_transient = 6.0;
  c.averaging_time = 8.0;
  ChuteRunner runner(chute_build(c));
  runner.run();
  const ChuteResult r = runner.result();
  const double tan_theta = std::tan(c.slope_deg * M_PI / 180.0);
  std::printf("steady %d at %.2f s; h/d %.3f +- %.3f; u %.4f +- %.4f m/s; I %.4f +- %.4f; phi_3D %.4f +- %.4f\n",
              r.steady_reached, r.steady_time, r.flow_depth.mean / 1e-3, r.flow_depth.standard_error / 1e-3,
              r.mean_velocity.mean, r.mean_velocity.standard_error, r.inertial_number.mean,
              r.inertial_number.standard_error, r.phi_3d_bulk.mean, r.phi_3d_bulk.standard_error);
  std::printf("tan(theta) %.5f; basal mu* %.5f +- %.5f; bulk tau/sigma %.5f +- %.5f\n", tan_theta,
              r.basal_friction.mean, r.basal_friction.standard_error, r.bulk_stress_ratio.mean,
              r.bulk_stress_ratio.standard_error);
  ASSERT_TRUE(r.finished);
  EXPECT_TRUE(r.steady_reached);
  EXPECT_NEAR(r.basal_friction.mean, tan_theta, 0.01 * tan_theta);
  EXPECT_NEAR(r.bulk_stress_ratio.mean, tan_theta,
              std::max(0.01 * tan_theta, 2.0 * r.bulk_stress_ratio.standard_error));

  const double h = r.flow_depth.mean, z_base = 0.5 * c.material.diameter;
  std::vector<double> bagnold, linear, u;
  for (std::size_t b = 0; b < r.profiles.z.size(); ++b) {
    const double zeta = r.profiles.z[b] - z_base;
    if (zeta < 1.0 * c.material.diameter || zeta > h - 1.0 * c.material.diameter) continue;
    bagnold.push_back(std::pow(h, 1.5) - std::pow(h - zeta, 1.5));
    linear.push_back(zeta);
    u.push_back(r.profiles.velocity_x[b]);
  }
  const double r2_bagnold = fit_r2(bagnold, u), r2_linear = fit_r2(linear, u);
  std::printf("velocity profile fit R^2: Bagnold %.5f, linear %.5f (%zu bins)\n", r2_bagnold, r2_linear, u.size());
  EXPECT_GT(r2_bagnold, 0.99);
  EXPECT_GT(r2_bagnold, r2_linear);
}
