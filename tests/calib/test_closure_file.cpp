// Closure files and DEM wall-sweep files: what is written reads back bit for bit, and a wrong file is
// refused with the file and the object at fault named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "calib/closure_file.hpp"
#include "core/error.hpp"
#include "core/hdf5_file.hpp"
#include "tests/support/synthetic_wall_sweep.hpp"

namespace wallforce::calib {
namespace {

std::filesystem::path temporary(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("wallforce_" + std::to_string(::getpid()) + "_" + name);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

void expect_same(const DeadZoneClosure& a, const DeadZoneClosure& b) {
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.theta_min, b.theta_min);
  EXPECT_EQ(a.theta_max, b.theta_max);
  EXPECT_EQ(a.alpha_sl_c, b.alpha_sl_c);
  EXPECT_EQ(a.theta_c, b.theta_c);
  EXPECT_EQ(a.dead_zone_angle, b.dead_zone_angle);
  EXPECT_EQ(a.kappa, b.kappa);
  EXPECT_EQ(a.mu_zm, b.mu_zm);
  EXPECT_EQ(a.theta_valid_min, b.theta_valid_min);
  EXPECT_EQ(a.theta_valid_max, b.theta_valid_max);
  EXPECT_EQ(a.theta_c_determined, b.theta_c_determined);
  EXPECT_EQ(a.alpha_sl_c_se, b.alpha_sl_c_se);
  EXPECT_EQ(a.theta_c_se, b.theta_c_se);
  EXPECT_EQ(a.dead_zone_angle_se, b.dead_zone_angle_se);
  EXPECT_EQ(a.kappa_se, b.kappa_se);
  EXPECT_EQ(a.mu_zm_se, b.mu_zm_se);
}

TEST(ClosureFile, PaperClosureHoldsThePaperConstantsAndReadsBackBitForBit) {
  const DeadZoneClosure paper = paper_dead_zone_closure();
  EXPECT_EQ(paper.theta_min, 14.0 * (M_PI / 180.0));
  EXPECT_EQ(paper.alpha_sl_c, paper.theta_min);  // Eq. 23
  EXPECT_EQ(paper.theta_c, M_PI / 2);            // Eq. 24
  EXPECT_EQ(paper.dead_zone_angle, paper.theta_min);
  EXPECT_EQ(paper.kappa, 1.0 / M_PI);            // (1 - 0.5)/(pi/2)
  EXPECT_EQ(paper.mu_zm, std::tan(paper.theta_min));
  const auto path = temporary("paper_closure.h5");
  write_closure_file(path, paper, make_provenance("test", ""));
  expect_same(read_closure_file(path), paper);
  std::filesystem::remove(path);
}

TEST(ClosureFile, CalibratedClosureReadsBackWithItsFits) {
  const WallSweep sweep = test::synthetic_wall_sweep(test::synthetic_truth(), {}, 11, {3});
  const auto sweep_path = temporary("sweep.h5");
  test::write_synthetic_wall_sweep(sweep_path, sweep);
  const WallSweep read = read_wall_sweep_file(sweep_path);
  ASSERT_EQ(read.size(), sweep.size());
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    EXPECT_NEAR(read.theta[i], sweep.theta[i], 1e-15);
    EXPECT_NEAR(read.alpha_sl_se[i], sweep.alpha_sl_se[i], 1e-15);
    EXPECT_EQ(read.steady_reached[i], sweep.steady_reached[i]);
  }
  EXPECT_EQ(read.domain, "synthetic");
  const ClosureCalibration c = calibrate_closure(read, ClosureFitSettings{});
  const auto path = temporary("closure.h5");
  write_calibrated_closure_file(path, c, read, make_provenance("test", ""));
  expect_same(read_closure_file(path), c.closure);
  const Hdf5Reader file(path);
  EXPECT_EQ(file.read_dataset("/fits/alpha_sl/parameters").size(), 2u);
  EXPECT_EQ(file.read_dataset("/fits/alpha_sl/covariance").size(), 4u);
  EXPECT_EQ(file.read_dataset("/points/theta_deg").size(), sweep.size() - 1);
  EXPECT_EQ(file.read_strings("/rejected/reason").size(), 1u);
  EXPECT_TRUE(file.exists("/fits/kappa_measured_alpha/covariance"));
  EXPECT_EQ(file.read_string_attribute("/input", "wall_sweep_file").value(), sweep_path.string());
  EXPECT_TRUE(file.read_string_attribute("/", "git_commit").has_value());
  std::filesystem::remove(path);
  std::filesystem::remove(sweep_path);
}

TEST(ClosureFile, WrongClosureFilesNameTheObjectAtFault) {
  const auto path = temporary("bad_closure.h5");
  {
    Hdf5Writer f(path);
    f.set_attribute("/", "schema", "wallforce.rheology");
    f.set_attribute("/", "schema_version", 1.0);
    f.commit();
  }
  EXPECT_NE(error_of([&] { read_closure_file(path); }).find("is not a wallforce closure file"), std::string::npos);
  const auto with = [&](const std::string& name, double value) {
    Hdf5Writer f(path);
    DeadZoneClosure c = paper_dead_zone_closure();
    write_provenance(f, make_provenance("test", ""));
    f.set_attribute("/", "schema", "wallforce.closure");
    f.set_attribute("/", "schema_version", 1.0);
    f.set_attribute("/closure", "source", c.source);
    const std::pair<const char*, double> values[] = {
        {"theta_min_rad", c.theta_min}, {"theta_max_rad", c.theta_max}, {"alpha_sl_c_rad", c.alpha_sl_c},
        {"theta_c_rad", c.theta_c}, {"theta_c_determined", 1.0}, {"dead_zone_angle_rad", c.dead_zone_angle},
        {"kappa", c.kappa}, {"mu_zm", c.mu_zm}, {"theta_valid_min_rad", 0.0}, {"theta_valid_max_rad", M_PI / 2},
        {"alpha_sl_c_se_rad", 0.0}, {"theta_c_se_rad", 0.0}, {"dead_zone_angle_se_rad", 0.0}, {"kappa_se", 0.0},
        {"mu_zm_se", 0.0}};
    for (const auto& [key, v] : values)
      if (name != key) f.set_attribute("/closure", key, v);
    if (std::isfinite(value)) f.set_attribute("/closure", name, value);
    f.commit();
    return error_of([&] { read_closure_file(path); });
  };
  EXPECT_EQ(with("none", NAN), "(no error)");
  EXPECT_NE(with("kappa", NAN).find("attribute /closure/kappa is missing"), std::string::npos);
  EXPECT_NE(with("kappa", 1.5).find("attribute /closure/kappa = 1.5 is outside [0, 1]"), std::string::npos);
  EXPECT_NE(with("mu_zm", -0.1).find("/closure/mu_zm"), std::string::npos);
  EXPECT_NE(with("theta_max_rad", 0.1).find("/closure/theta_max_rad must exceed"), std::string::npos);
  EXPECT_NE(with("theta_c_rad", 0.3).find("/closure/theta_c_rad must exceed"), std::string::npos);
  EXPECT_NE(with("theta_valid_max_rad", -1.0).find("/closure/theta_valid_max_rad"), std::string::npos);
  const std::string message = with("dead_zone_angle_rad", 2.0);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("/closure/dead_zone_angle_rad"), std::string::npos) << message;
  std::filesystem::remove(path);
  EXPECT_NE(error_of([&] { read_closure_file(path); }).find("does not exist"), std::string::npos);
}

TEST(ClosureFile, WrongWallSweepFilesNameTheObjectAtFault) {
  const WallSweep sweep = test::synthetic_wall_sweep(test::synthetic_truth(), {}, 12);
  const auto path = temporary("bad_sweep.h5");
  test::write_synthetic_wall_sweep(path, sweep, true, "h2");
  std::string message = error_of([&] { read_wall_sweep_file(path); });
  EXPECT_NE(message.find("/sweep/h2 is missing"), std::string::npos) << message;
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  WallSweep short_sweep = sweep;
  short_sweep.mu_zm.pop_back();
  test::write_synthetic_wall_sweep(path, short_sweep);
  message = error_of([&] { read_wall_sweep_file(path); });
  EXPECT_NE(message.find("/sweep/mu_zm has 16 values, /sweep/theta_deg has 17"), std::string::npos) << message;
  WallSweep negative = sweep;
  negative.L_se[2] = -1.0;
  test::write_synthetic_wall_sweep(path, negative);
  message = error_of([&] { read_wall_sweep_file(path); });
  EXPECT_NE(message.find("/sweep/L_ci holds a negative half-width at row 2"), std::string::npos) << message;
  {
    Hdf5Writer f(path);
    f.set_attribute("/", "schema", "wallforce.sweep");
    f.commit();
  }
  message = error_of([&] { read_wall_sweep_file(path); });
  EXPECT_NE(message.find("is not a DEM wall sweep file"), std::string::npos) << message;
  // Without the optional _ci datasets every standard error is 0 (unknown: residual-based fits).
  test::write_synthetic_wall_sweep(path, sweep, false);
  const WallSweep bare = read_wall_sweep_file(path);
  for (double se : bare.alpha_sl_se) EXPECT_EQ(se, 0.0);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wallforce::calib
