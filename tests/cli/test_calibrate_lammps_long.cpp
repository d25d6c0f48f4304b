// Long (label long, ~3-5 min on one shared core pair): the LAMMPS path of `wallforce calibrate` with a live
// `lmp`. Three slopes (the fits need three points) of the tiny calibration are exported, run by LAMMPS,
// imported and calibrated; their points are compared with our own engine's runs of the same chutes (same
// keys and seed, hence the same initial state), for six seeds.
//
// What is compared (docs/calibration.md, "Calibrating from LAMMPS runs", measured 2026-12-15):
// * The contact law LAMMPS computes: the deck gives every pair our normal damping (pair granular, tsuji,
//   frozen base), and LAMMPS caps the tangential force with the total normal force; so our runs here use
//   dem.coulomb_normal = "total". With the paper's cap (the default "elastic") our u_bar is 5-14 % higher
//   in these thin flows (1.7-3.5 seed-ensemble SE over 11 seeds): the cap, not the deck, was that gap.
// * Seed-ensemble means with the standard error from the spread over seeds. One run's block standard error
//   underestimates the run-to-run spread of these 2 s windows by about 2-3x (slow fluctuations of u_bar),
//   so a single seed cannot support a few-SE tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "src/report/chute_output.hpp"
#include "tests/cli/run_tool.hpp"

namespace wallforce {
namespace {

using test::run_tool;

struct Ensemble {
  double mean = 0.0, se = 0.0;
};

Ensemble over_seeds(const std::vector<double>& v) {
  Ensemble e;
  for (double x : v) e.mean += x;
  e.mean /= static_cast<double>(v.size());
  double s2 = 0.0;
  for (double x : v) s2 += (x - e.mean) * (x - e.mean);
  e.se = std::sqrt(s2 / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  return e;
}

bool lammps_finished(const std::filesystem::path& folder) {
  std::ifstream log(folder / "log.lammps");
  std::stringstream text;
  text << log.rdbuf();
  return text.str().find("Total wall time") != std::string::npos;
}

TEST(CalibrateLammps, ThreeLammpsRunsCalibrateAndAreComparedWithOurEngine) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH";
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("wallforce_test_lammps_long_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const char* runs[] = {"theta_21.5_h_6", "theta_23_h_6", "theta_24.5_h_6"};
  constexpr int kSeeds = 6;
  // per run, per quantity: one value per seed where both codes reached a steady flow
  std::map<std::string, std::map<std::string, std::vector<double>>> lammps, ours;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const std::string keys = fmt::format(
        " --set 'calibrate.slopes_deg=[21.5, 23.0, 24.5]' --set chute.averaging_time_s=2.0 --set dem.seed={}", seed);
    const std::string lammps_args = "calibrate examples/calibration_tiny.toml --set calibrate.engine=lammps" + keys +
                                    " --json --out '" + (out / fmt::format("lammps_{}.h5", seed)).string() + "'";
    const auto exported = run_tool(lammps_args);
    ASSERT_EQ(exported.exit_code, 0) << exported.err;
    const nlohmann::json folders = nlohmann::json::parse(exported.out)["awaiting_lammps"];
    ASSERT_EQ(folders.size(), 3u);
    std::string command;
    for (const auto& folder : folders)
      command += "(cd '" + folder.get<std::string>() + "' && lmp -in in.chute -log log.lammps > lmp.out 2>&1) & ";
    ASSERT_EQ(std::system((command + "wait").c_str()), 0);
    for (const auto& folder : folders) ASSERT_TRUE(lammps_finished(folder.get<std::string>())) << "lmp failed in " << folder;
    const auto imported = run_tool(lammps_args);
    const auto ours_run = run_tool("calibrate examples/calibration_tiny.toml" + keys +
                                   " --set dem.coulomb_normal=total --json --out '" +
                                   (out / fmt::format("ours_{}.h5", seed)).string() + "'");
    if (seed == 1) {
      // The calibration from the three LAMMPS runs goes through (other seeds may reject a run that does not
      // reach a steady state within chute.max_transient_s; the comparison below skips those).
      ASSERT_EQ(imported.exit_code, 0) << imported.err;
      const nlohmann::json calibration = nlohmann::json::parse(imported.out);
      EXPECT_EQ(calibration["points"].get<int>(), 3) << imported.err;
      EXPECT_EQ(calibration["rejected"].get<int>(), 0) << imported.out;
      EXPECT_TRUE(std::filesystem::exists(out / "lammps_1.h5"));
      ASSERT_EQ(ours_run.exit_code, 0) << ours_run.err;
    }
    for (const char* run : runs) {
      const auto lf = out / fmt::format("lammps_{}_runs", seed) / run / "chute.h5";
      const auto of = out / fmt::format("ours_{}_runs", seed) / run / "chute.h5";
      if (!std::filesystem::exists(lf) || !std::filesystem::exists(of)) continue;
      const ChuteSummary l = read_chute_summary(lf), o = read_chute_summary(of);
      EXPECT_TRUE(std::isnan(l.basal_friction));  // not measured from a dump
      if (!l.steady_reached || l.arrested || !o.steady_reached || o.arrested) continue;
      for (auto [code, s] : {std::pair{&lammps, &l}, std::pair{&ours, &o}}) {
        (*code)[run]["u_bar [m/s]"].push_back(s->u);
        (*code)[run]["h [m]"].push_back(s->h);
        (*code)[run]["phi_3D"].push_back(s->phi);
        (*code)[run]["I"].push_back(s->I);
      }
    }
  }
  // Asserted: seed-ensemble means within 4 combined standard errors, every slope and quantity (measured
  // with 11 seeds: all within 1.4).
  for (const char* run : runs) {
    ASSERT_GE(lammps[run]["I"].size(), 5u) << run << ": too few seeds with a steady flow in both codes";
    for (const char* what : {"u_bar [m/s]", "h [m]", "phi_3D", "I"}) {
      const Ensemble l = over_seeds(lammps[run][what]), o = over_seeds(ours[run][what]);
      const double combined = std::hypot(l.se, o.se);
      std::cout << fmt::format("{} {} ({} seeds): LAMMPS {:.4g} +- {:.2g}, ours {:.4g} +- {:.2g}, {:.1f} combined SE apart\n",
                               run, what, lammps[run][what].size(), l.mean, l.se, o.mean, o.se,
                               std::abs(l.mean - o.mean) / combined);
      EXPECT_LE(std::abs(l.mean - o.mean), 4.0 * combined) << run << " " << what;
    }
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace wallforce
