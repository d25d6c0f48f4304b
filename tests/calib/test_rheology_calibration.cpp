// From chute runs to a rheology file: runs that did not flow steadily are rejected with their reason,
// the fits recover the law the points were drawn from, and the file reads back as a rheology.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/support/portable_normal.hpp"
#include "calib/rheology_calibration.hpp"
#include "calib/rheology_file.hpp"
#include "core/error.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce::calib {
namespace {

std::vector<ChutePointInput> synthetic_runs(const RheologyLaw& law, double I_se) {
  std::vector<ChutePointInput> runs;
  test::PortableNormal noise(7);
  for (double theta_deg = 15.0; theta_deg < 23.9; theta_deg += 0.75) {
    ChutePointInput r;
    r.theta_deg = theta_deg;
    r.depth_over_d = 20.0;
    r.steady_reached = true;
    r.I = *uniform_flow_inertial_number(theta_deg * M_PI / 180.0, law) + I_se * noise();
    r.I_se = I_se;
    r.phi = volume_fraction_phi(r.I, law);
    r.phi_se = 0.002;
    r.wall_seconds = 10.0;
    runs.push_back(r);
  }
  ChutePointInput stopped;
  stopped.theta_deg = 14.5;
  stopped.arrested = true;
  runs.push_back(stopped);
  ChutePointInput accelerating;
  accelerating.theta_deg = 30.0;
  runs.push_back(accelerating);
  return runs;
}

TEST(RheologyCalibration, RecoversTheLawAndRejectsUnsteadyRuns) {
  const RheologyLaw law;  // the paper's Eq. 3: 14 / 24 deg, I0 = 0.3
  const RheologyCalibration c = calibrate_rheology(synthetic_runs(law, 0.004));
  ASSERT_EQ(c.rejected.size(), 2u);
  EXPECT_NE(c.rejected[0].reason.find("stopped"), std::string::npos);
  EXPECT_NE(c.rejected[1].reason.find("no steady state"), std::string::npos);
  ASSERT_TRUE(c.eq3_fitted);
  EXPECT_EQ(c.best_friction_law, "eq3");
  // Within three reported standard errors (a 99.7 % statement for one parameter).
  EXPECT_NEAR(c.eq3.parameters[0], std::tan(law.theta_min), 3 * c.eq3.standard_error(0));
  EXPECT_NEAR(c.eq3.parameters[1], std::tan(law.theta_max), 3 * c.eq3.standard_error(1));
  EXPECT_NEAR(c.eq3.parameters[2], law.I0, 3 * c.eq3.standard_error(2));
  EXPECT_NEAR(c.eq6.parameters[0], law.phi_max, 3 * c.eq6.standard_error(0));
  EXPECT_EQ(c.total_wall_seconds, 10.0 * c.points.I.size());
  const Rheology r = rheology_from_calibration(c);
  ASSERT_TRUE(r.is_table());
  EXPECT_NEAR(r.law().theta_min, law.theta_min, 3 * c.eq3.standard_error(0));  // atan' <= 1
  for (double I : {0.05, 0.2, 0.35}) EXPECT_NEAR(r.mu(I), friction_mu(I, law), 0.01);
}

TEST(RheologyCalibration, FileHoldsPointsFitsAndReadsBackAsARheology) {
  const RheologyCalibration c = calibrate_rheology(synthetic_runs(RheologyLaw{}, 0.004));
  const auto path = std::filesystem::temp_directory_path() / "wallforce_test_calibrated.h5";
  write_calibrated_rheology_file(path, c, make_provenance("test", ""));
  const Rheology r = read_rheology_file(path);
  EXPECT_TRUE(r.is_table());
  const Hdf5Reader h5(path);
  EXPECT_EQ(h5.read_dataset("/points/I").size(), c.points.I.size());
  EXPECT_EQ(h5.read_strings("/rejected/reason").size(), 2u);
  EXPECT_EQ(h5.dataset_shape("/fits/eq3/covariance"), (std::vector<std::size_t>{3, 3}));
  EXPECT_EQ(*h5.read_string_attribute("/calibration", "best_friction_law"), "eq3");
  EXPECT_EQ(*h5.read_double_attribute("/range", "I_max"), c.I_max);
}

TEST(RheologyCalibration, TooFewSteadyPointsIsAClearError) {
  std::vector<ChutePointInput> runs = synthetic_runs(RheologyLaw{}, 0.004);
  runs.erase(runs.begin() + 2, runs.end() - 2);
  try {
    calibrate_rheology(runs);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2 steady points remain"), std::string::npos) << e.what();
  }
}

TEST(HstopCalibration, RecoversBAndTheAnglesOfSyntheticBrackets) {
  // Brackets of width 0.5 d centred on the paper's law (B = 2.3, 14-24 deg) displaced by up to a quarter
  // width: B with the law's angles within 3 of its standard errors, the free fit's angles within 3 SE too.
  const RheologyLaw law;
  std::vector<HstopPointInput> slopes;
  const double offsets[] = {0.1, -0.12, 0.05, -0.08, 0.11, -0.03};
  int k = 0;
  for (double theta : {15.0, 16.0, 17.0, 18.0, 20.0, 22.0}) {
    const double h = *hstop_over_d(theta * M_PI / 180, law) + offsets[k++];
    slopes.push_back({theta, h, h - 0.25, h + 0.25, true, 1.0});
  }
  slopes.push_back({12.0, 20.0, 20.0, 20.0, false, 1.0});  // not bracketed: not used
  const HstopCalibration h = calibrate_hstop(slopes, law);
  EXPECT_EQ(h.B_points, 6u);
  EXPECT_NEAR(h.B, 2.3, 3 * h.B_se);
  EXPECT_LT(h.B_se, 0.1);
  ASSERT_TRUE(h.free_fit.has_value());
  EXPECT_NEAR(h.free_fit->parameters[0], law.theta_min, 3 * h.free_fit->standard_error(0));
  EXPECT_NEAR(h.free_fit->parameters[1], law.theta_max, 3 * h.free_fit->standard_error(1));
  // In a calibration, the rheology's B is the one fitted with the friction law's angles.
  const RheologyCalibration c = calibrate_rheology(synthetic_runs(RheologyLaw{}, 0.004), slopes);
  EXPECT_EQ(rheology_from_calibration(c).law().B, c.hstop.B);
  EXPECT_GT(c.hstop.B, 0.0);
}

}  // namespace
}  // namespace wallforce::calib

namespace wallforce::calib {
namespace {

TEST(CommittedCalibration, FitsAreConsistentWithTheirOwnPoints) {
  // data/rheology_paper_material.h5: the law is the best fit's parameters, the table samples that law, and the
  // points scatter about the fit as its reduced chi^2 says (rms of the normalised residuals = sqrt(chi2/n)).
  const std::filesystem::path file = std::filesystem::path(WALLFORCE_SOURCE_DIR) / "data/rheology_paper_material.h5";
  const Hdf5Reader h5(file);
  const Rheology r = read_rheology_file(file);
  ASSERT_EQ(*h5.read_string_attribute("/law", "friction_law"), "eq3");
  const std::vector<double> p = h5.read_dataset("/fits/eq3/parameters");
  EXPECT_NEAR(std::tan(r.law().theta_min), p[0], 1e-12);
  EXPECT_NEAR(std::tan(r.law().theta_max), p[1], 1e-12);
  EXPECT_EQ(r.law().I0, p[2]);
  for (double I : {0.0, 0.2, 0.5}) EXPECT_NEAR(r.mu(I), model_friction_eq3(I, p), 1e-7);  // Steffen between 201 samples
  const std::vector<double> I = h5.read_dataset("/points/I"), mu = h5.read_dataset("/points/mu");
  double sum2 = 0.0;
  for (std::size_t i = 0; i < I.size(); ++i) sum2 += std::pow(mu[i] - model_friction_eq3(I[i], p), 2);
  const double rms = std::sqrt(sum2 / static_cast<double>(I.size()));
  EXPECT_LT(rms, 0.02);  // mu* residuals of the two depth branches (docs/calibration.md)
  for (std::size_t i = 0; i < I.size(); ++i) EXPECT_LT(std::abs(mu[i] - model_friction_eq3(I[i], p)), 3.5 * rms) << i;
  const std::vector<double> q = h5.read_dataset("/fits/eq6/parameters"), phi = h5.read_dataset("/points/phi");
  for (std::size_t i = 0; i < I.size(); ++i) EXPECT_NEAR(phi[i], model_volume_fraction_eq6(I[i], q), 0.02) << i;
}

}  // namespace
}  // namespace wallforce::calib
