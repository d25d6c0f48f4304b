// The wall scene's measures (dem/wall/wall_measures.hpp), each on synthetic recorded data with a known
// answer: a dead zone that is an exact triangle, a straight free surface, an exact cubic basal friction
// profile, force series of known block means.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "dem/wall/wall_measures.hpp"

using namespace wallforce::dem;

namespace {

constexpr double kDeg = M_PI / 180.0;

// A grid of nx columns, nz rows, `upstream` of them upstream of the wall, everything empty.
WallFields empty_fields(std::size_t nx, std::size_t nz, std::size_t upstream, double cell, double z_base) {
  WallFields f;
  f.nx = nx, f.nz = nz, f.cell = cell;
  for (std::size_t ix = 0; ix < nx; ++ix) f.x.push_back((static_cast<double>(ix) - static_cast<double>(upstream) + 0.5) * cell);
  for (std::size_t iz = 0; iz < nz; ++iz) f.z.push_back((static_cast<double>(iz) + 0.5) * cell - z_base);
  f.phi_2d.assign(nx * nz, 0.0);
  f.velocity_x.assign(nx * nz, 0.0);
  f.velocity_z.assign(nx * nz, 0.0);
  f.surface_height.assign(nx, 0.0);
  return f;
}

}  // namespace

TEST(WallMeasures, DeadZoneOfAnExactTriangle) {
  // A triangle of length L = 8 cells along the bed and height H = 3 L at the wall, sampled at column
  // centres: column j from the wall is dead to h_j = H (1 - (j + 1/2) cell / L) above the bed (with the bed
  // half a cell above the grid's origin these are whole cells). Flowing material (phi 0.8, 1 m/s) lies above
  // it and fills the columns further upstream, but for an isolated dead cell 3 empty columns beyond the
  // zone: its flickering tail is cut at gaps of more than two columns.
  const double cell = 1e-3, z_base = 0.5 * cell, v_t = 0.05;
  const std::size_t upstream = 30, columns = 8;
  const double L = columns * cell, H = 3.0 * L;
  WallFields f = empty_fields(upstream + 5, 40, upstream, cell, z_base);
  for (std::size_t j = 0; j < upstream; ++j) {
    const std::size_t ix = upstream - 1 - j;
    const double h = j < columns ? H * (1.0 - (j + 0.5) * cell / L) : 0.0;
    for (std::size_t iz = 0; iz < 36; ++iz) {
      const std::size_t k = iz * f.nx + ix;
      f.phi_2d[k] = 0.8;
      const bool dead = (iz + 0.5) * cell - z_base < h || (j == columns + 3 && iz == 0);
      f.velocity_x[k] = dead ? 0.0 : 1.0;
    }
  }
  const DeadZone d = measure_dead_zone(f, v_t, upstream, z_base);
  // Round-off only: the heights are whole cells, the area a sum of 8 of them (1e-12 relative).
  EXPECT_EQ(d.columns, columns);
  EXPECT_NEAR(d.length, L, 1e-12 * L);
  EXPECT_NEAR(d.dead_height[upstream - 1], H - 1.5 * cell, 1e-12 * H);
  // The midpoint sum of a linear profile is exact: the triangle's area H L / 2.
  EXPECT_NEAR(d.area, 0.5 * H * L, 1e-12 * H * L);
  // The area's triangle gives atan(H / L) exactly; alpha_zm reads h_dz at the first column's centre, half a
  // cell from the wall, so tan alpha_zm = H (1 - cell / (2 L)) / L (-> H / L as the cell shrinks).
  EXPECT_NEAR(d.alpha_zm_area_deg, std::atan(H / L) / kDeg, 1e-9);
  EXPECT_NEAR(d.height, H * (1.0 - 0.5 * cell / L), 1e-12 * H);
  EXPECT_NEAR(d.alpha_zm_deg, std::atan(H * (1.0 - 0.5 * cell / L) / L) / kDeg, 1e-9);
  // No dead cell downstream of the wall, nor in the flowing layer above the triangle.
  for (std::size_t ix = upstream; ix < f.nx; ++ix) EXPECT_EQ(d.dead_height[ix], 0.0);
  EXPECT_EQ(d.dead[35 * f.nx + upstream - 1], 0.0);
  EXPECT_EQ(d.dead[0 * f.nx + upstream - 1], 1.0);
}

TEST(WallMeasures, FreeSurfaceOfAStraightLineAndTheFlowOverTheWall) {
  // h(x) = 0.02 + tan(16 deg) x over the 10 dead-zone columns next to the wall; further upstream a
  // different surface that the fit must not see. The least-squares line through exact points is exact to
  // round-off (1e-9 deg). Momentum above the wall's top in the two columns next to it points along (3, 4).
  const double cell = 1e-3, z_base = 0.0, H = 0.01;
  const std::size_t upstream = 20, nz = 40;
  WallFields f = empty_fields(upstream + 4, nz, upstream, cell, z_base);
  const double slope = std::tan(16.0 * kDeg);
  for (std::size_t ix = 0; ix < upstream; ++ix)
    f.surface_height[ix] = ix >= upstream - 10 ? 0.02 + slope * f.x[ix] : 0.05 - 0.002 * static_cast<double>(ix);
  WallFieldSums sums;
  sums.nx = f.nx, sums.nz = nz;
  sums.mom_x.assign(f.nx * nz, 0.0);
  sums.mom_z.assign(f.nx * nz, 0.0);
  for (std::size_t iz = 0; iz < nz; ++iz)
    for (std::size_t ix = 0; ix < f.nx; ++ix) {
      const bool over = f.z[iz] > H && (ix == upstream - 1 || ix == upstream - 2);
      sums.mom_x[iz * f.nx + ix] = over ? 3.0 : 1.0;   // below the top or elsewhere: along the bed
      sums.mom_z[iz * f.nx + ix] = over ? 4.0 : 0.0;
    }
  const FreeSurface s = measure_free_surface(f, sums, upstream, 10, H);
  EXPECT_NEAR(s.alpha_sl_deg, 16.0, 1e-9);
  EXPECT_NEAR(s.h2, 0.02 + slope * f.x[upstream - 1] - H, 1e-15);
  EXPECT_NEAR(s.alpha_deg, std::atan2(4.0, 3.0) / kDeg, 1e-9);
  // A dead zone of fewer than 3 columns still fits the 3 next to the wall, all on the line.
  EXPECT_NEAR(measure_free_surface(f, sums, upstream, 1, H).alpha_sl_deg, 16.0, 1e-9);
}

TEST(WallMeasures, BasalFrictionOfAnExactCubic) {
  // mu(xi) = 0.4 + 0.1 xi - 0.2 xi^2 + 0.05 xi^3 under sigma = 1 kPa in the 15 bins of the dead zone
  // [-L, 0); mu = 0.9 elsewhere, outside the fit. P_mu is then the cubic to round-off of the QR solve
  // (Vandermonde on [-1, 0], condition ~1e2: 1e-12 is a wide margin) and mu_zm = P_mu(-1/3) (docs/dem_wall.md).
  const double bin = 2e-3, thickness = 1e-3, sigma = 1e3, L = 15 * bin;
  const std::size_t upstream = 25;
  const std::vector<double> c = {0.4, 0.1, -0.2, 0.05};
  auto mu_of = [&](double xi) { return c[0] + xi * (c[1] + xi * (c[2] + xi * c[3])); };
  WallFieldSums sums;
  sums.samples = 4;
  sums.basal_bins = upstream + 3;
  const double area = sums.samples * bin * thickness;
  for (std::size_t b = 0; b < sums.basal_bins; ++b) {
    const double x = (static_cast<double>(b) - static_cast<double>(upstream) + 0.5) * bin;
    const double mu = x >= -L && x < 0.0 ? mu_of(x / L) : 0.9;
    sums.basal_fz.push_back(-sigma * area);
    sums.basal_fx.push_back(mu * sigma * area);
  }
  const BasalFriction f = measure_basal_friction(sums, bin, upstream, thickness, L, 3);
  ASSERT_EQ(f.fit.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(f.fit[k], c[k], 1e-12) << "coefficient " << k;
  EXPECT_NEAR(f.mu_zm, mu_of(-1.0 / 3.0), 1e-12);
  ASSERT_EQ(f.x.size(), sums.basal_bins);
  EXPECT_NEAR(f.normal_stress[0], sigma, 1e-9);
  EXPECT_NEAR(f.shear_stress[0], 0.9 * sigma, 1e-9);
  EXPECT_NEAR(f.friction[upstream - 1], mu_of(-0.5 * bin / L), 1e-12);
  // No dead zone: no fit, mu_zm 0.
  EXPECT_TRUE(measure_basal_friction(sums, bin, upstream, thickness, 0.0, 3).fit.empty());
}

TEST(WallMeasures, ForceStatisticsOfKnownBlockMeans) {
  // 10 blocks of 4 records, block b at m_b with +-1 alternating inside it (block means exactly m_b), after 5
  // transient records the statistics must skip. Mean = mean(m_b) = 100.5, SE = sd(m_b) / sqrt(10), and the
  // 95 % half-width t_{0.975, 9} SE with t = 2.262157 (R's qt(0.975, 9)); 1e-6 relative: the reference t
  // is rounded to six decimals (2e-7 relative).
  const std::vector<double> m = {98, 101, 103, 99, 100, 102, 97, 104, 101, 100};
  WallSeries s;
  for (int k = 0; k < 5; ++k) s.normal.push_back(1e4), s.tangential.push_back(1e4), s.max_ratio.push_back(1.0);
  for (double mb : m)
    for (int k = 0; k < 4; ++k) {
      s.normal.push_back(mb + (k % 2 ? 1.0 : -1.0));
      s.tangential.push_back(-0.1 * mb);
      s.max_ratio.push_back(0.0);
    }
  // Ratios of the records with a wall contact (0 marks none): 0.1, 0.2, ..., 0.5 in the averaging phase.
  for (int k = 0; k < 5; ++k) s.max_ratio[5 + 3 * k] = 0.1 * (k + 1);
  double mean = 0.0, var = 0.0;
  for (double mb : m) mean += mb / 10.0;
  for (double mb : m) var += (mb - mean) * (mb - mean) / 9.0;
  const double se = std::sqrt(var / 10.0);
  const ForceStatistics f = force_statistics(s, 5, 10);
  EXPECT_NEAR(f.normal.mean, 100.5, 1e-12);
  EXPECT_NEAR(f.normal.standard_error, se, 1e-12);
  EXPECT_NEAR(f.normal_ci, 2.262157 * se, 1e-6 * 2.262157 * se);
  EXPECT_NEAR(f.tangential.mean, -10.05, 1e-12);
  EXPECT_NEAR(f.tangential_ci, 0.1 * f.normal_ci, 1e-12);
  EXPECT_NEAR(f.max_ratio_mean, 0.3, 1e-12);
  EXPECT_NEAR(f.max_ratio_std, std::sqrt(0.02), 1e-12);  // population std of 0.1..0.5
  EXPECT_NEAR(f.max_ratio_median, 0.3, 1e-12);
  EXPECT_NEAR(f.max_ratio_p95, 0.48, 1e-12);  // 0.4 + 0.8 (0.5 - 0.4): type 7 at 0.95 * 4 = 3.8
}

TEST(WallMeasures, AverageFieldsDividesTheSums) {
  // 4 samples of a 3 x 2 grid: phi = area / (samples cell^2), v = momentum / mass (0 where no mass).
  const double cell = 2e-3, z_base = 1e-3;
  WallFieldSums sums;
  sums.samples = 4;
  sums.nx = 3, sums.nz = 2;
  sums.area = {4 * 0.8 * cell * cell, 0, 4 * 0.5 * cell * cell, 0, 0, 0};
  sums.mass = {2.0, 0.0, 1.0, 0.0, 0.0, 0.0};
  sums.mom_x = {1.0, 0.0, -0.5, 0.0, 0.0, 0.0};
  sums.mom_z = {0.4, 0.0, 0.2, 0.0, 0.0, 0.0};
  const WallFields f = average_fields(sums, cell, 2, z_base);
  EXPECT_NEAR(f.phi_2d[0], 0.8, 1e-12);
  EXPECT_NEAR(f.phi_2d[2], 0.5, 1e-12);
  EXPECT_EQ(f.phi_2d[3], 0.0);
  EXPECT_DOUBLE_EQ(f.velocity_x[0], 0.5);
  EXPECT_DOUBLE_EQ(f.velocity_z[2], 0.2);
  EXPECT_EQ(f.velocity_x[1], 0.0);
  EXPECT_NEAR(f.x[0], -1.5 * cell, 1e-15);  // two columns upstream of the wall, one downstream
  EXPECT_NEAR(f.x[2], 0.5 * cell, 1e-15);
  EXPECT_NEAR(f.z[1], 1.5 * cell - z_base, 1e-15);
  ASSERT_EQ(f.surface_height.size(), 3u);
  EXPECT_EQ(f.surface_height[1], 0.0);  // an empty column has no surface
}

TEST(WallMeasures, SurfaceNearTheInletAveragesTheColumns10To20DiametersIn) {
  // Inlet 40 cells of 1 d upstream of the wall: columns 10 d to 20 d from it are k = 10..19 (centres
  // 10.5 d .. 19.5 d), heights k mm: mean 14.5 mm.
  const double d = 1e-3;
  WallFields f = empty_fields(45, 1, 40, d, 0.0);
  for (std::size_t k = 0; k < 45; ++k) f.surface_height[k] = static_cast<double>(k) * 1e-3;
  EXPECT_NEAR(surface_height_near_inlet(f, 40, 40 * d, d), 14.5e-3, 1e-15);
  EXPECT_EQ(surface_height_near_inlet(f, 5, 5 * d, d), 0.0);  // a channel shorter than 10 d
}
