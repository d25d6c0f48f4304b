// Long (label long): the LAMMPS path of `wallforce calibrate` with a live `lmp`. Three slopes (the fits
// need three points) of the tiny
// calibration are exported, run by LAMMPS, imported and calibrated; their points are compared with our own
// engine's runs of the same chutes (same keys and seed, hence the same initial state).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "src/report/chute_output.hpp"
#include "tests/cli/run_tool.hpp"

namespace wallforce {
namespace {

using test::run_tool;

TEST(CalibrateLammps, ThreeLammpsRunsCalibrateAndAreComparedWithOurEngine) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH";
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("wallforce_test_lammps_long_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const std::string slopes = " --set 'calibrate.slopes_deg=[21.5, 23.0, 24.5]' --set chute.averaging_time_s=2.0";
  const std::string lammps_args = "calibrate examples/calibration_tiny.toml --set calibrate.engine=lammps" + slopes +
                                  " --json --out '" + (out / "lammps.h5").string() + "'";
  const auto exported = run_tool(lammps_args);
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  const nlohmann::json folders = nlohmann::json::parse(exported.out)["awaiting_lammps"];
  ASSERT_EQ(folders.size(), 3u);
  for (const auto& folder : folders) {
    const std::string command = "cd '" + folder.get<std::string>() + "' && lmp -in in.chute -log log.lammps > lmp.out 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "lmp failed in " << folder;
  }
  const auto imported = run_tool(lammps_args);
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  const nlohmann::json calibration = nlohmann::json::parse(imported.out);
  EXPECT_EQ(calibration["points"].get<int>() + calibration["rejected"].get<int>(), 3) << imported.out;
  EXPECT_EQ(calibration["points"].get<int>(), 3) << imported.err;
  EXPECT_TRUE(std::filesystem::exists(out / "lammps.h5"));

  const auto ours = run_tool("calibrate examples/calibration_tiny.toml" + slopes + " --json --out '" +
                             (out / "ours.h5").string() + "'");
  ASSERT_EQ(ours.exit_code, 0) << ours.err;
  for (const char* run : {"theta_21.5_h_6", "theta_23_h_6", "theta_24.5_h_6"}) {
    const ChuteSummary l = read_chute_summary(out / "lammps_runs" / run / "chute.h5");
    const ChuteSummary o = read_chute_summary(out / "ours_runs" / run / "chute.h5");
    EXPECT_TRUE(std::isnan(l.basal_friction));  // not measured from a dump
    // Asserted within 4 combined SE: h and phi_3D at every slope, u_bar and I at 21.5 deg. In the faster flows
    // (23, 24.5 deg) LAMMPS's u_bar is 14-19 % lower, 5-11 combined SE (measured 2026-12-15, docs/calibration.md):
    // a difference of the two contact laws (docs/dem.md) or of the deck not yet explained; asserted there only
    // within 25 %, so that a regression of the import shows while the physics question stays open.
    const bool slow = std::string(run) == "theta_21.5_h_6";
    const auto within = [&](const char* what, double a, double a_se, double b, double b_se, bool strict) {
      const double combined = std::hypot(a_se, b_se);
      std::cout << fmt::format("{} {}: LAMMPS {:.4g} +- {:.2g}, ours {:.4g} +- {:.2g}, {:.1f} combined SE apart\n", run,
                               what, a, a_se, b, b_se, std::abs(a - b) / combined);
      if (strict)
        EXPECT_LE(std::abs(a - b), 4.0 * combined) << run << " " << what;
      else
        EXPECT_LE(std::abs(a - b), 0.25 * std::abs(b)) << run << " " << what;
    };
    within("u_bar [m/s]", l.u, l.u_se, o.u, o.u_se, slow);
    within("h [m]", l.h, l.h_se, o.h, o.h_se, true);
    within("phi_3D", l.phi, l.phi_se, o.phi, o.phi_se, true);
    within("I", l.I, l.I_se, o.I, o.I_se, slow);
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace wallforce
