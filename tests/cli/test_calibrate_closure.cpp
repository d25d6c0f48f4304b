// `wallforce calibrate-closure` as a user meets it: a synthetic DEM wall sweep in, a closure file and
// the Fig. 6-7 plots out, constants printed beside the paper's; the closure file then drives `predict`,
// and the paper's closure file gives exactly the built-in prediction.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "calib/closure_file.hpp"
#include "tests/cli/run_tool.hpp"
#include "tests/support/synthetic_wall_sweep.hpp"

namespace wallforce {
namespace {

using test::run_tool;

std::filesystem::path folder() {
  const auto f = std::filesystem::temp_directory_path() / ("wallforce_test_closure_" + std::to_string(::getpid()));
  std::filesystem::create_directories(f);
  return f;
}

TEST(CliClosure, CalibrateClosureFitsASyntheticSweepAndWritesFileAndPlots) {
  const auto dir = folder();
  const calib::DeadZoneClosure truth = test::synthetic_truth();
  test::write_synthetic_wall_sweep(dir / "wall_sweep.h5", test::synthetic_wall_sweep(truth, {}, 21, {5}));
  const auto run = run_tool("calibrate-closure '" + (dir / "wall_sweep.h5").string() + "' --out '" +
                            (dir / "closure.h5").string() + "' --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["slopes_used"], 16);
  EXPECT_EQ(j["slopes_rejected"], 1);
  EXPECT_NE(run.err.find("theta = 21 deg rejected: no steady state"), std::string::npos) << run.err;
  const auto within = [&](const char* name, double value) {
    const double v = j["constants"][name]["value"].get<double>(), se = j["constants"][name]["se"].get<double>();
    EXPECT_GT(se, 0.0) << name;
    EXPECT_NEAR(v, value, 4.0 * se) << name;
  };
  within("alpha_sl_c_deg", 12.0);
  within("theta_c_deg", 70.0);
  within("dead_zone_angle_deg", 15.0);
  within("kappa", 0.25);
  within("mu_zm", 0.26);
  EXPECT_EQ(j["paper"]["dead_zone_angle_deg"], 14.0);
  // The synthetic Fn is the analytic model's with the true closure (2 % noise): our closure is closer.
  EXPECT_LT(j["wall_force"]["rms_relative_closure"].get<double>(), j["wall_force"]["rms_relative_paper"].get<double>());
  EXPECT_EQ(j["wall_force"]["slopes_compared"], 16);
  ASSERT_EQ(j["png"].size(), 6u);
  for (const auto& png : j["png"]) EXPECT_GT(std::filesystem::file_size(png.get<std::string>()), 10000u) << png;
  const calib::DeadZoneClosure read = calib::read_closure_file(dir / "closure.h5");
  EXPECT_EQ(read.source, "dem");
  EXPECT_NEAR(read.kappa, j["constants"]["kappa"]["value"].get<double>(), 1e-15);

  const auto table = run_tool("calibrate-closure '" + (dir / "wall_sweep.h5").string() + "' --out '" +
                              (dir / "closure2.h5").string() + "' --theta-min 14 --theta-max 24");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("alpha_sl_c (deg), Eqs. 17-18"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("14 (Eq. 23)"), std::string::npos) << table.out;

  // The closure drives predict; a slope outside 16-32 deg is refused unless extrapolation is asked for.
  const std::string with_file = "predict --theta 20 --h1 0.02 --u1 0.3 --set closure.source=file --set closure.file='\"" +
                                (dir / "closure.h5").string() + "\"' --json";
  const auto p = run_tool(with_file);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NEAR(nlohmann::json::parse(p.out)["closure_dead_zone_angle_deg"].get<double>(), 15.0, 0.5);
  const auto outside = run_tool("predict --theta 34 --h1 0.02 --u1 0.3 --set closure.source=file --set closure.file='\"" +
                                (dir / "closure.h5").string() + "\"'");
  EXPECT_EQ(outside.exit_code, 3);
  EXPECT_NE(outside.err.find("the closure was calibrated on"), std::string::npos) << outside.err;
  std::filesystem::remove_all(dir);
}

TEST(CliClosure, PaperClosureFileGivesTheBuiltInPredictionExactly) {
  const auto dir = folder();
  const auto paper = run_tool("calibrate-closure --paper --out '" + (dir / "paper.h5").string() + "'");
  ASSERT_EQ(paper.exit_code, 0) << paper.err;
  for (const char* theta : {"15", "20", "24", "28", "32"}) {
    const std::string base = std::string("predict --theta ") + theta + " --h1 0.02 --u1 0.3 --json";
    nlohmann::json a = nlohmann::json::parse(run_tool(base).out);
    nlohmann::json b = nlohmann::json::parse(
        run_tool(base + " --set closure.source=file --set closure.file='\"" + (dir / "paper.h5").string() + "\"'").out);
    a.erase("wall_seconds");
    b.erase("wall_seconds");
    EXPECT_EQ(a.dump(), b.dump()) << theta;  // JSON numbers print to round-trip precision
  }
  const auto bad = run_tool("calibrate-closure --out '" + (dir / "x.h5").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("give a DEM wall sweep file"), std::string::npos) << bad.err;
  const auto missing = run_tool("calibrate-closure /nonexistent/wall_sweep.h5 --out '" + (dir / "x.h5").string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("does not exist"), std::string::npos) << missing.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wallforce
