// The wallforce command as a user meets it: output formats, files, exit codes and messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/folder_lock.hpp"
#include "core/hdf5_file.hpp"
#include "src/compare/validation_set.hpp"
#include "src/report/wall_output.hpp"
#include "src/runners/wall_sweep.hpp"
#include "tests/cli/run_tool.hpp"

namespace wallforce {
namespace {

using test::run_tool;

TEST(Cli, PredictFlagsOnlyPrintsOneJsonObjectWithEveryKey) {
  const auto run = run_tool("predict --theta 20 --h1 0.02 --u1 0.3 --wall-height 0.02 --phi 0.55 --rho-p 2450 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);  // exactly one object: parse fails on trailing text
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["model"], "control_volume");
  for (const char* key : {"Fn", "Ft", "F_dyn", "F_pressure", "F_weight_friction", "R_y", "V0", "L", "alpha_sl_deg",
                          "alpha_zm_deg", "alpha_deg", "delta_u", "delta_h", "F0_hydro", "F0_dyn", "Fn_over_F0hydro",
                          "Fn_over_F0dyn", "I", "Fr"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    ASSERT_TRUE(j[key].is_number()) << key;
    EXPECT_TRUE(std::isfinite(j[key].get<double>())) << key;
  }
  EXPECT_NEAR(j["alpha_zm_deg"].get<double>(), 6.0, 1e-12);
  EXPECT_NEAR(j["Fn"].get<double>(), j["F_dyn"].get<double>() + j["F_pressure"].get<double>() +
                                         j["F_weight_friction"].get<double>(), 1e-12);
  EXPECT_EQ(j["units"]["Fn"], "N/m");
}

TEST(Cli, PredictWithoutJsonPrintsATable) {
  const auto run = run_tool("predict --theta 22 --h1 0.02 --u1 0.4");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("Fn_over_F0hydro"), std::string::npos);
  EXPECT_NE(run.out.find("N/m"), std::string::npos);
}

TEST(Cli, PredictSceneFileWithOverride) {
  const auto a = run_tool("predict examples/paper_default.toml --json");
  const auto b = run_tool("predict examples/paper_default.toml --set slope.theta_deg=26 --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(nlohmann::json::parse(a.out)["theta_deg"], 20.0);
  EXPECT_EQ(nlohmann::json::parse(b.out)["theta_deg"], 26.0);
}

struct BadCase {
  const char* arguments;
  int exit_code;
  const char* message;
};

TEST(Cli, InvalidInputsExitNonZeroWithTheirMessages) {
  const BadCase cases[] = {
      {"predict --theta 14 --h1 0.02 --u1 0.3", 3, "at or below theta_min = 14 deg: no steady flow"},
      {"predict --theta 10 --h1 0.02 --u1 0.3", 3, "dead zone grows without bound"},
      {"predict --theta 90 --h1 0.02 --u1 0.3", 2, "key 'slope.theta_deg' = 90.0 is outside the allowed range [0.0, 90.0) deg"},
      {"verify examples/verify_ritter.toml --set verification.case=nope", 2, "key 'verification.case': unknown case 'nope'"},
      {"verify examples/paper_default.toml", 2, "`wallforce verify` needs a verification case"},
      // Issue 20, item 3: waves that reach the domain's ends are refused, not measured (an L1 error of 0.10
      // with exit 0 before); the message names the key and the longest run that fits (0.3883 s here).
      {"verify examples/verify_mangeney.toml --set verification.t_end_s=15", 2,
       "key 'verification.t_end_s': mangeney: by t_end = 15 s the exact solution's waves reach the ends"},
      {"verify examples/verify_stoker.toml --set verification.t_end_s=1", 2, "set verification.t_end_s to at most 0.92"},
      {"verify examples/verify_ritter.toml --set verification.t_end_s=0.3", 2, "verification.t_end_s to at most 0.2"},
      {"verify examples/verify_parabolic_cap.toml --set verification.t_end_s=2", 2, "key 'verification.t_end_s': parabolic_cap"},
      {"verify examples/verify_bore_reflection.toml --set verification.t_end_s=60", 2, "key 'verification.t_end_s': bore_reflection"},
      {"verify examples/verify_ritter.toml --set shallow.cfl=0.9", 2, "key 'shallow.cfl': 0.9 exceeds 0.5"},
      {"verify examples/verify_stoker.toml --set shallow.cfl=1.1", 2, "key 'shallow.cfl' = 1.1 is outside the allowed range (0.0, 1.0]"},
      {"verify examples/verify_stoker.toml --set verification.downstream_depth_m=3", 2, "key 'verification.downstream_depth_m': stoker: needs 0 < h_right < h_left"},
      {"predict --theta 20 --h1 0 --u1 0.3", 2, "key 'inflow.h1_m' = 0.0 is outside the allowed range > 0.0 m"},
      {"predict --theta 20 --h1 0.02 --u1 -0.3", 2, "key 'inflow.u1_m_s' = -0.3 is outside the allowed range > 0.0 m/s"},
      {"predict --theta 20 --h1 0.02 --u1 0.3 --wall-height 0", 2, "key 'wall.height_m' = 0.0 is outside the allowed range"},
      {"predict --theta 80 --h1 0.02 --u1 0.3 --set closure.kappa=0.99", 3, "delta_u = 1 - kappa alpha"},
      {"predict --theta 20 --h1 0.02", 2, "key 'inflow.u1_m_s': inflow.rule = 'velocity' needs this key"},
      {"predict --theta 20 --h1 0.02 --u1 0.3 --set wall.hieght_m=1", 2, "unknown key 'wall.hieght_m'"},
      {"predict examples/does_not_exist.toml", 2, "does not exist"},
      {"sweep examples/paper_default.toml --theta 30:20:1 --out /tmp/wallforce_bad", 2, "--theta '30:20:1'"},
      {"sweep examples/paper_default.toml --theta 5:12:1 --out /tmp/wallforce_bad", 3, "no slope of 5:12:1"},
  };
  for (const BadCase& c : cases) {
    const auto run = run_tool(c.arguments);
    EXPECT_EQ(run.exit_code, c.exit_code) << c.arguments << "\n" << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.arguments << "\nstderr: " << run.err;
    EXPECT_EQ(run.out.find("nan"), std::string::npos);
  }
}

// Issue 18, items 9 and 11: every way a user can get the input wrong exits 2 (README) with a message
// naming what is wrong, and predict reports the slope as given.
// Issue 18, item 7. With the MC limiter at cfl = cfl_limit = 0.5 a step's retries shrank dt by rounding
// only and never ended (the run "stalled at 67 %"); now each retry shortens dt by at least 10 %, and the run
// finishes with the force of the minmod run (the limiter changes the answer by far less than 1 %).
// A CFL number of 1e-300 was accepted and never ended; a run that cannot finish within its step budget now
// stops at once with exit 4 and the numbers that put it there.
TEST(Cli, ShallowRunsEitherFinishOrStopWithExitFourAndSayWhy) {
  const std::string scene = "shallow examples/paper_default.toml --set slope.theta_deg=25 --set shallow.cfl=0.5 --json "
                            "--out '" + (std::filesystem::temp_directory_path() / ("wallforce_shallow_" + std::to_string(::getpid()))).string() + "'";
  const auto mc = run_tool(scene + " --set 'shallow.limiter=\"mc\"'");
  ASSERT_EQ(mc.exit_code, 0) << mc.err;
  const auto minmod = run_tool(scene + " --set 'shallow.limiter=\"minmod\"'");
  ASSERT_EQ(minmod.exit_code, 0) << minmod.err;
  const double fn_mc = nlohmann::json::parse(mc.out)["Fn"], fn_minmod = nlohmann::json::parse(minmod.out)["Fn"];
  EXPECT_NEAR(fn_mc / fn_minmod, 1.0, 0.01);

  const auto tiny = run_tool(scene + " --set shallow.cfl=1e-300");
  EXPECT_EQ(tiny.exit_code, 4) << tiny.err;
  EXPECT_NE(tiny.err.find("the run cannot finish"), std::string::npos) << tiny.err;
  EXPECT_NE(tiny.err.find("shallow.cfl = 1e-300"), std::string::npos) << tiny.err;
}

// Issue 18, item 8: the finite-volume path at 89.9 deg printed Fn = -1.56e8 N/m with exit 0 (the
// reflective wall), and 3.7e5 N/m for a 2 cm flow (the dead zone). Every model now refuses with exit 3.
TEST(Cli, ImpossibleFlowsAreOutsideEveryModelsDomain) {
  const std::string out = "--out '" + (std::filesystem::temp_directory_path() / ("wallforce_domain_" + std::to_string(::getpid()))).string() + "'";
  for (const std::string obstacle : {"reflective_wall", "dead_zone_closure"}) {
    const auto run = run_tool("shallow examples/paper_default.toml --set slope.theta_deg=89.9 --set 'shallow.obstacle=\"" +
                              obstacle + "\"' " + out);
    EXPECT_EQ(run.exit_code, 3) << obstacle << ": " << run.out << run.err;
    EXPECT_NE(run.err.find("describe dense flows"), std::string::npos) << run.err;
  }
  const auto analytic = run_tool("predict --theta 80 --h1 0.02 --u1 0.3 --wall-height 0.02");
  EXPECT_EQ(analytic.exit_code, 3) << analytic.out;
  const auto underflow = run_tool("predict examples/paper_default.toml --u1 1e-300");
  EXPECT_EQ(underflow.exit_code, 3) << underflow.out;
  EXPECT_EQ(underflow.out.find("inf"), std::string::npos) << underflow.out;
}

// Issue 18, item 5. A full disk (here: a file-size limit of 8 blocks, with SIGXFSZ ignored, so every
// write past it fails as on a full disk) used to leave truncated files and a half-updated folder, and a
// failed HDF5 close crashed the tool at exit. Now: exit 2 naming the file, the folder's earlier outputs
// whole and unchanged, and no temporary left behind.
TEST(Cli, AFullDiskLeavesTheEarlierOutputsWholeAndNoTemporaries) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wallforce_full_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string full_disk = "trap '' XFSZ; ulimit -f 8;";
  const auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const auto temporaries = [&] {
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.path().string().find(".tmp.") != std::string::npos;
    return n;
  };
  ASSERT_EQ(run_tool("sweep examples/paper_default.toml --theta 16:32:2 --out '" + dir.string() + "'").exit_code, 0);
  const std::string csv = bytes(dir / "sweep.csv"), h5 = bytes(dir / "sweep.h5");
  const auto full = run_tool("sweep examples/paper_default.toml --theta 16:30:2 --out '" + dir.string() + "'", full_disk);
  EXPECT_EQ(full.exit_code, 2) << full.err;
  EXPECT_NE(full.err.find("cannot write '" + (dir / "sweep.h5").string() + "'"), std::string::npos) << full.err;
  EXPECT_EQ(bytes(dir / "sweep.csv"), csv) << "the table was replaced without its HDF5 file";
  EXPECT_EQ(bytes(dir / "sweep.h5"), h5);
  EXPECT_EQ(temporaries(), 0);

  const auto shallow = run_tool("shallow examples/paper_default.toml --out '" + (dir / "shallow").string() + "'", full_disk);
  EXPECT_EQ(shallow.exit_code, 2) << "exit " << shallow.exit_code << " (139: the HDF5 crash at exit): " << shallow.err;
  EXPECT_FALSE(fs::exists(dir / "shallow" / "shallow.h5"));
  EXPECT_FALSE(fs::exists(dir / "shallow" / "shallow.xdmf"));
  EXPECT_EQ(temporaries(), 0);
  fs::remove_all(dir);
}

// Issue 18, item 6: two runs into one folder at once both exited 0 and left a mix. Every command that
// writes a folder holds its lock (here held as another wallforce would) and a second one is refused.
TEST(Cli, EveryOutputFolderIsLockedAgainstASecondRun) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("wallforce_locked_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const FolderLock held(dir);
  const std::string out = " --out '" + dir.string() + "'";
  for (const std::string& command :
       {"sweep examples/paper_default.toml --theta 16:20:2" + out, "shallow examples/paper_default.toml" + out,
        "compare examples/calibrated_default.toml --sweep theta=16:20:2 --models analytic" + out,
        "dem chute examples/dem_chute_small.toml" + out, "dem wall examples/dem_wall_tiny.toml" + out}) {
    const auto run = run_tool(command);
    EXPECT_EQ(run.exit_code, 2) << command << ": " << run.err;
    EXPECT_NE(run.err.find("is in use by another wallforce run"), std::string::npos) << command << ": " << run.err;
  }
  const auto report = run_tool("cross-validate examples/calibrated_default.toml --bands none --models analytic --report '" +
                               (dir.parent_path() / (dir.filename().string() + ".md")).string() + "'");
  EXPECT_EQ(report.exit_code, 2) << report.err;
  std::filesystem::remove_all(dir);
}

TEST(Cli, BadInputOfEveryKindExitsTwoAndNamesIt) {
  const auto expect_two = [](const std::string& args, const std::string& says) {
    const auto run = run_tool(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.err;
    EXPECT_NE(run.err.find(says), std::string::npos) << args << "\n" << run.err;
  };
  expect_two("predict --thetaa 20", "--thetaa");                        // a CLI11 parse error (was 109)
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("wallforce_a_file_" + std::to_string(::getpid()));
  std::ofstream(file) << "x";
  expect_two("sweep examples/paper_default.toml --theta 16:20:2 --out '" + file.string() + "'", file.string());  // was 1
  std::filesystem::remove(file);
  expect_two("predict examples/", "is not a file");                      // was std::bad_alloc
  expect_two("dem hstop examples/dem_chute_small.toml --set 'hstop.slopes_deg=[]'", "hstop.slopes_deg");  // was 0
  expect_two("verify examples/verify_ritter.toml --set verification.depth_m=1e300", "verification.depth_m");  // was 1
  expect_two("predict examples/paper_default.toml --set rheology.phi_min=0.6", "rheology.phi_min");  // was accepted
  expect_two("compare examples/calibrated_default.toml --sweep theta=16:x", "--sweep theta= '16:x'");  // named --theta
  EXPECT_EQ(run_tool("--help").exit_code, 0);
  const auto predict = run_tool("predict --theta 30 --h1 0.02 --u1 0.3 --json");
  ASSERT_EQ(predict.exit_code, 0) << predict.err;
  EXPECT_EQ(nlohmann::json::parse(predict.out)["theta_deg"].get<double>(), 30.0);  // was 29.999999999999996
}

// Issue 18, item 12: cross-validate --json prints one JSON object (it printed file names), with the
// fields issue 16 asks for; each figure follows from the per-slope rows it summarises.
TEST(Cli, CrossValidateJsonIsOneObjectOfErrorsPerModel) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("wallforce_cv_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto run = run_tool("cross-validate examples/calibrated_default.toml --bands none --models analytic,steady "
                            "--report '" + (dir / "cv.md").string() + "' --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);  // throws (fails) unless stdout is one JSON value
  ASSERT_TRUE(j["models"].contains("analytic"));
  ASSERT_TRUE(j["models"].contains("steady"));
  EXPECT_FALSE(j["models"].contains("dem"));  // the reference
  for (const auto& [name, m] : j["models"].items()) {
    // The committed reference (16-32 deg) and, flagged, the held-out set (17, 21, 25, 29 deg), each
    // summarised apart.
    for (const bool heldout : {false, true}) {
      double sum = 0, worst = 0;
      std::size_t n = 0;
      for (const auto& s : m["slopes"]) {
        if (s["heldout"].get<bool>() != heldout) continue;
        const double e = (s["Fn"].get<double>() - s["Fn_dem"].get<double>()) / s["Fn_dem"].get<double>();
        EXPECT_NEAR(s["relative_error"].get<double>(), e, 1e-12) << name;
        sum += std::abs(e);
        worst = std::max(worst, std::abs(e));
        ++n;
      }
      ASSERT_EQ(n, heldout ? 4u : 9u) << name;
      const std::string prefix = heldout ? "heldout_" : "";
      EXPECT_NEAR(m[prefix + "mean_abs_error"].get<double>(), sum / static_cast<double>(n), 1e-12) << name;
      EXPECT_NEAR(m[prefix + "max_abs_error"].get<double>(), worst, 1e-12) << name;
      EXPECT_LE(m[prefix + "band_covers_dem"].get<std::size_t>(), n) << name;
    }
  }
  std::ifstream md(dir / "cv.md");
  const std::string report((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("## Held-out slopes"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(j["files"][0].get<std::string>()));
  std::filesystem::remove_all(dir);
}

TEST(Cli, SweepWritesTablesPlotsAndProvenance) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "wallforce_test_sweep";
  std::filesystem::remove_all(out);
  const auto run = run_tool("sweep examples/paper_default.toml --theta 16:32:0.5 --out '" + out.string() + "' --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["slopes"], 33);
  EXPECT_EQ(j["skipped"], 0);
  const Hdf5Reader h5(out / "sweep.h5");
  EXPECT_EQ(h5.read_dataset("/sweep/Fn").size(), 33u);
  EXPECT_EQ(h5.read_dataset("/sweep/theta_deg").back(), 32.0);
  EXPECT_NE(h5.read_string_attribute("/", "scene_toml")->find("theta_deg = 20.0"), std::string::npos);
  EXPECT_FALSE(h5.read_string_attribute("/", "git_commit")->empty());
  std::ifstream csv(out / "sweep.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("theta_deg,h1,u1,", 0), 0u) << header;
  for (const char* png : {"fn_vs_theta.png", "fn_over_f0_vs_I.png", "ry_vs_I.png"}) {
    std::ifstream f(out / png, std::ios::binary);
    ASSERT_TRUE(f) << png;
    char signature[8] = {};
    f.read(signature, 8);
    EXPECT_EQ(std::string(signature + 1, 3), "PNG") << png;
    EXPECT_GT(std::filesystem::file_size(out / png), 10000u) << png;
  }
  for (const auto& entry : std::filesystem::directory_iterator(out))
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << "left behind: " << entry.path();
}

// Issue 18's reproducer: a colleague's scene whose name and output folder try to make gnuplot run a
// command ('!' lines, backquotes, system()). The sweep must draw its figures and run nothing.
TEST(Cli, SweepOfAHostileSceneRunsNoCommand) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("wallforce_hostile_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ifstream in(std::string(WALLFORCE_SOURCE_DIR) + "/examples/paper_default.toml");
  std::string scene((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string m = dir.string() + "/PWNED";
  const auto replace_line = [&](const std::string& key, const std::string& value) {
    const std::size_t at = scene.find("\n" + key + " = ");
    ASSERT_NE(at, std::string::npos) << key;
    scene.replace(at + 1, scene.find('\n', at + 1) - at - 1, key + " = " + value);
  };
  replace_line("name", "\"x\\\"\\n!touch " + m + "1\\n`touch " + m + "2`'.system('touch " + m + "3').'\"");
  replace_line("output_dir", "\"" + dir.string() + "/out\\n!touch " + m + "4\\n\\\"`touch " + m + "5`\"");
  const std::filesystem::path scene_path = dir / "hostile.toml";
  std::ofstream(scene_path) << scene;
  const auto run = run_tool("sweep '" + scene_path.string() + "' --theta 16:20:2");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  for (int k = 1; k <= 5; ++k)  // '/' in the folder name makes folders, so only a file is a marker
    EXPECT_FALSE(std::filesystem::is_regular_file(m + std::to_string(k))) << "the scene ran a command (" << k << ")";
  std::size_t pngs = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) pngs += entry.path().extension() == ".png";
  EXPECT_EQ(pngs, 3u);
  std::filesystem::remove_all(dir);
}

TEST(Cli, ShallowRunsTheWallSceneAndWritesFieldsAndForces) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "wallforce_test_shallow";
  std::filesystem::remove_all(out);
  const auto run = run_tool("shallow examples/paper_default.toml --set shallow.cells=120 --set shallow.flow_throughs=4 "
                            "--out '" + out.string() + "' --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["model"], "shallow");
  EXPECT_LT(j["mass_error"].get<double>(), 1e-12);  // mass conserved to round-off, checked every step
  EXPECT_GT(j["Fn"].get<double>(), 0.0);
  EXPECT_NEAR(j["Fn"].get<double>(),
              j["F_dyn"].get<double>() + j["F_pressure"].get<double>() + j["F_weight_friction"].get<double>(), 1e-9);
  EXPECT_LT(j["Fn_relative_spread"].get<double>(), 0.01);  // steady over the averaging window
  EXPECT_NEAR(j["rho1"].get<double>(), 0.55 * 2450.0, 1e-9);       // the scene's incoming density, as predict uses
  const Hdf5Reader h5(out / "shallow.h5");
  EXPECT_EQ(h5.dataset_shape("/fields/h")[1], 120u);
  EXPECT_EQ(h5.dataset_shape("/fields/h")[0], h5.read_dataset("/fields/t").size());
  EXPECT_EQ(*h5.read_double_attribute("/mean", "Fn"), j["Fn"].get<double>());
  EXPECT_TRUE(std::filesystem::exists(out / "shallow.xdmf"));
  const auto bad = run_tool("shallow examples/paper_default.toml --set slope.theta_deg=13 --out '" + out.string() + "'");
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_NE(bad.err.find("outside the model's domain: no steady uniform flow at theta = 13 deg"), std::string::npos) << bad.err;
}

TEST(Cli, ShallowFiniteAvalancheGivesTheWallForceHistory) {
  // shallow.release = 'finite_avalanche': a block of the incoming flow (h1, u1, length L) released at the
  // closed upstream end runs into the reflective wall 2 L downstream. No face force before the block
  // can arrive, a peak after, mass conserved in the closed channel, the history in the HDF5 file.
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("wallforce_test_avalanche_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const auto run = run_tool("shallow examples/paper_default.toml --set shallow.release=finite_avalanche "
                            "--set 'shallow.obstacle=\"reflective_wall\"' --set shallow.cells=200 --set shallow.t_end_s=2 "
                            "--out '" + out.string() + "' --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_LT(j["mass_error"].get<double>(), 1e-13);
  EXPECT_GT(j["F_face_peak"].get<double>(), 0.0);
  const Hdf5Reader h5(out / "shallow.h5");
  const std::vector<double> t = h5.read_dataset("/wall_force/t"), face = h5.read_dataset("/wall_force/F_face");
  ASSERT_EQ(t.size(), face.size());
  // first snapshot (t = 0.01 s): the block front is 0.38 m upstream of the wall
  EXPECT_EQ(face.front(), 0.0);
  EXPECT_GT(*std::max_element(face.begin(), face.end()), 0.0);
  EXPECT_GT(j["F_face_peak_time"].get<double>(), t.front());
  const auto stray = run_tool("shallow examples/paper_default.toml --set shallow.avalanche_length_m=0.1 --out '" + out.string() + "'");
  EXPECT_EQ(stray.exit_code, 2);
  EXPECT_NE(stray.err.find("used only with shallow.release = 'finite_avalanche'"), std::string::npos) << stray.err;
  std::filesystem::remove_all(out);
}

// A seed whose first channel jammed at the inlet wrote no wall.h5 there, only in its grown channel_1/ (the
// reference's 20 deg seed 12): the sweep must still find that run when it re-reads the folder. And a chain
// whose growth stopped at a channel clear of the inlet gives that channel, not a longer one kept beside it
// (the reference's 16 deg seed 11: clear at 1052 d, its 1200 d channel kept as the check).
TEST(Cli, TheResultOfAGrowthChainIsTheAttemptItStoppedAt) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("wallforce_attempts_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "channel_1");
  const auto every_reached = [](const std::filesystem::path&) { return true; };
  EXPECT_TRUE(growth_result_file(dir, every_reached).empty());
  std::ofstream(dir / "channel_1" / "wall.h5") << "x";
  EXPECT_EQ(growth_result_file(dir, every_reached), dir / "channel_1" / "wall.h5");
  std::ofstream(dir / "wall.h5") << "x";
  EXPECT_EQ(growth_result_file(dir, every_reached), dir / "channel_1" / "wall.h5");
  std::filesystem::create_directories(dir / "channel_2");  // running: no result yet
  EXPECT_EQ(growth_result_file(dir, every_reached), dir / "channel_1" / "wall.h5");
  std::ofstream(dir / "channel_2" / "wall.h5") << "x";
  EXPECT_EQ(growth_result_file(dir, every_reached), dir / "channel_2" / "wall.h5");
  const auto clear_at_1 = [&](const std::filesystem::path& f) { return f != dir / "channel_1" / "wall.h5"; };
  EXPECT_EQ(growth_result_file(dir, clear_at_1), dir / "channel_1" / "wall.h5");
  const auto clear_at_0 = [&](const std::filesystem::path& f) { return f != dir / "wall.h5"; };
  EXPECT_EQ(growth_result_file(dir, clear_at_0), dir / "wall.h5");
  std::filesystem::remove_all(dir);
  // The committed 16 deg: each result's own inlet_reached decides.
  const std::filesystem::path sixteen = std::filesystem::path(WALLFORCE_SOURCE_DIR) / "data/dem_wall_reference/theta_16";
  EXPECT_EQ(growth_result_file(sixteen), sixteen / "channel_1" / "wall.h5");
}

TEST(Cli, TheCommittedDemWallReferenceClosesItsBudgetAtEverySlope) {
  // Issue 15's acceptance, on the reference every continuum model is judged against and the closure is fitted
  // to (data/dem_wall_reference/wall_sweep.h5, 16-32 deg): at every slope the wall phase is steady, the
  // influence zone stays clear of the inlet (S1 in undisturbed flow), and the measured budget closes: |Fn - budget|
  // within the combined 95 % interval and within 5 % of Fn. Regenerating a slope badly (a channel too short, a
  // budget that misses a term) fails here before it reaches a fit.
  const Hdf5Reader data(std::filesystem::path(WALLFORCE_SOURCE_DIR) / "data/dem_wall_reference/wall_sweep.h5");
  const auto column = [&](const char* name) { return data.read_dataset(std::string("/sweep/") + name); };
  const std::vector<double> theta = column("theta_deg"), Fn = column("Fn"), Fn_ci = column("Fn_ci"),
                            budget = column("Fn_budget"), budget_ci = column("Fn_budget_ci"),
                            residual = column("budget_residual"), steady = column("steady_reached"),
                            inlet = column("inlet_reached"), seeds = column("seeds");
  std::vector<double> slopes;
  for (double t = 16.0; t <= 32.0; t += 2.0) slopes.push_back(t);
  ASSERT_EQ(theta, slopes);
  double seeded = 0;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    SCOPED_TRACE(fmt::format("theta = {} deg", theta[k]));
    EXPECT_EQ(steady[k], 1.0);
    EXPECT_EQ(inlet[k], 0.0);
    EXPECT_LE(std::abs(Fn[k] - budget[k]), std::hypot(Fn_ci[k], budget_ci[k]));
    EXPECT_LE(std::abs(residual[k]), 0.05);
    EXPECT_NEAR(residual[k], (Fn[k] - budget[k]) / Fn[k], 1e-12);
    if (seeds[k] >= 2.0) ++seeded;
  }
  EXPECT_GE(seeded, 3) << "two seeds at three slopes at least, for the seed-to-seed spread";
}

TEST(Cli, CompareReadsTheCommittedDemSweepAndChoosesByTolerance) {
  // The default scene against the committed DEM wall reference (data/dem_wall_reference): the DEM answer is the record,
  // bit for bit, it is the reference, and the continuum models see its control flow.
  const auto run = run_tool("compare examples/calibrated_default.toml --set slope.theta_deg=20 --models analytic,dem --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["reference"], "dem");
  const Hdf5Reader data(std::filesystem::path(WALLFORCE_SOURCE_DIR) / "data/dem_wall_reference/wall_sweep.h5");
  const std::vector<double> theta = data.read_dataset("/sweep/theta_deg"), Fn = data.read_dataset("/sweep/Fn");
  std::size_t k = 0;
  while (k < theta.size() && theta[k] != 20.0) ++k;
  ASSERT_LT(k, theta.size());
  EXPECT_EQ(j["models"][1]["Fn"].get<double>(), Fn[k]);
  EXPECT_TRUE(j["models"][1]["recorded_cost"].get<bool>());
  EXPECT_NE(j["inflow"].get<std::string>().find("DEM control flow"), std::string::npos);
  // --tolerance (issue 21, item 8): from the committed validation set (data/validation_set.h5), the cheapest
  // continuum model's known error at 28 deg and its bound (|error| + 95 % uncertainty). A tolerance below
  // every continuum model's bound leaves the DEM record on disk; one just above the cheapest model's bound
  // chooses that model.
  const ValidationSet set = read_validation_set(std::filesystem::path(WALLFORCE_SOURCE_DIR) / "data/validation_set.h5");
  const ModelValidation* cheapest = nullptr;
  double lowest_bound = INFINITY;
  for (const ModelValidation& m : set.models) {
    if (m.model == "dem") continue;
    const std::optional<KnownError> e = known_error(m, 28.0);
    ASSERT_TRUE(e.has_value()) << m.model;
    lowest_bound = std::min(lowest_bound, e->bound());
    if (!cheapest || median_wall_seconds(m) < median_wall_seconds(*cheapest)) cheapest = &m;
  }
  ASSERT_NE(cheapest, nullptr);
  const KnownError known = *known_error(*cheapest, 28.0);
  const auto strict = run_tool(fmt::format("compare examples/calibrated_default.toml --set slope.theta_deg=28 "
                                           "--tolerance {:.6f} --json", 0.9 * lowest_bound));
  ASSERT_EQ(strict.exit_code, 0) << strict.err;
  const nlohmann::json cs = nlohmann::json::parse(strict.out);
  ASSERT_EQ(cs["models"].size(), 1u);
  EXPECT_EQ(cs["models"][0]["model"], "dem");
  EXPECT_NE(cs["selection"].get<std::string>().find(fmt::format("{}: known error {:.1f} % +- {:.1f} %", cheapest->model,
                                                                100 * known.relative_error, 100 * known.uncertainty)),
            std::string::npos)
      << cs["selection"];
  const auto chosen = run_tool(fmt::format("compare examples/calibrated_default.toml --set slope.theta_deg=28 "
                                           "--tolerance {:.6f} --json", known.bound() + 1e-4));
  ASSERT_EQ(chosen.exit_code, 0) << chosen.err;
  const nlohmann::json c = nlohmann::json::parse(chosen.out);
  ASSERT_EQ(c["models"].size(), 1u);
  EXPECT_EQ(c["models"][0]["model"], cheapest->model);
  EXPECT_NE(c["selection"].get<std::string>().find("within the tolerance"), std::string::npos);
  // Outside every validated slope: said, exit status 3, no guess.
  const auto outside = run_tool("compare examples/calibrated_default.toml --set slope.theta_deg=34 --tolerance 0.3");
  EXPECT_EQ(outside.exit_code, 3);
  EXPECT_NE(outside.err.find("outside every model's validated range"), std::string::npos) << outside.err;
}

TEST(Cli, CompareRunsTheDemWallSceneWhereNoRecordAnswers) {
  // compare.run_dem: no data set names this slope, so the comparator runs the tiny wall scene in the scene's
  // output folder; a second call finds the finished run there and gives the same answer.
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("wallforce_test_run_dem_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const std::string args = "compare examples/dem_wall_tiny.toml --models analytic,dem --set compare.run_dem=true "
                           "--set 'scene.output_dir=\"" + out.string() + "\"' --json";
  const auto first = run_tool(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const nlohmann::json a = nlohmann::json::parse(first.out);
  EXPECT_EQ(a["reference"], "dem");
  EXPECT_FALSE(a["models"][1]["recorded_cost"].get<bool>());
  EXPECT_GT(a["models"][1]["Fn"].get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(out / "dem_wall" / "theta_24" / "wall.h5"));
  const auto second = run_tool(args);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(nlohmann::json::parse(second.out)["models"][1]["Fn"], a["models"][1]["Fn"]);
  std::filesystem::remove_all(out);
}

TEST(Cli, CompareMatchesEachModelsOwnOutputExactly) {
  const std::string scene = "examples/paper_default.toml --set shallow.cells=120 --set shallow.flow_throughs=4";
  const auto compare = run_tool("compare " + scene + " --models analytic,shallow --reference analytic --json");
  const auto predict = run_tool("predict " + scene + " --json");
  const auto shallow = run_tool("shallow " + scene + " --out /tmp/wallforce_test_compare --json");
  ASSERT_EQ(compare.exit_code, 0) << compare.err;
  const nlohmann::json c = nlohmann::json::parse(compare.out);
  const nlohmann::json p = nlohmann::json::parse(predict.out);
  const nlohmann::json s = nlohmann::json::parse(shallow.out);
  ASSERT_EQ(c["models"].size(), 2u);
  for (const char* key : {"Fn", "F_dyn", "F_pressure", "F_weight_friction", "L", "Fn_over_F0hydro"}) {
    EXPECT_EQ(c["models"][0][key].get<double>(), p[key].get<double>()) << key;  // bitwise: no re-computation drift
    EXPECT_EQ(c["models"][1][key].get<double>(), s[key].get<double>()) << key;
  }
  EXPECT_EQ(c["models"][0]["relative_difference"].get<double>(), 0.0);
  EXPECT_NEAR(c["models"][1]["relative_difference"].get<double>(), s["Fn"].get<double>() / p["Fn"].get<double>() - 1, 1e-15);
  EXPECT_TRUE(c["models"][1]["Ft"].is_null());  // the shallow model does not give Ft
  const auto bad = run_tool("compare examples/paper_default.toml --models analytic,lammps");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown model 'lammps'; known: analytic, steady, shallow, dem"), std::string::npos) << bad.err;
  // The steady path needs the dead-zone closure: with the reflective wall it has no answer, which the
  // comparison reports while the other models answer.
  const auto with_steady =
      run_tool("compare " + scene + " --set 'shallow.obstacle=\"reflective_wall\"' --models analytic,steady --json");
  ASSERT_EQ(with_steady.exit_code, 0) << with_steady.err;
  const nlohmann::json w = nlohmann::json::parse(with_steady.out);
  EXPECT_TRUE(w["models"][1].contains("no_answer"));
  EXPECT_TRUE(w["models"][0].contains("Fn"));
}

TEST(Cli, DemChuteRunsResumesAndRefusesAnUnstableTimeStep) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "wallforce_test_chute";
  std::filesystem::remove_all(out);
  const std::string scene = "examples/dem_chute_small.toml --set chute.max_transient_s=0.05 --set chute.averaging_time_s=0.05 "
                            "--out '" + out.string() + "'";
  const auto run = run_tool("dem chute " + scene + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  for (const char* key : {"theta_deg", "h_over_d", "u_mean", "I", "phi_2d", "phi_3d", "tau_over_sigma", "steps",
                          "wall_seconds", "particle_steps_per_second", "collision_time_over_dt"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["u_mean"].get<double>(), 0.0);
  EXPECT_NEAR(j["phi_2d"].get<double>(), 1.5 * j["phi_3d"].get<double>(), 1e-12);
  EXPECT_NE(run.err.find("t_c/dt ="), std::string::npos);  // every run states its time resolution
  for (const char* file : {"chute.h5", "particles.h5", "particles.xdmf", "chute.checkpoint.h5"})
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  EXPECT_EQ(Hdf5Reader(out / "chute.h5").read_dataset("/result/mean_velocity")[0], j["u_mean"].get<double>());

  // Resuming a finished run reproduces its result; resuming with other physics is refused.
  const auto again = run_tool("dem chute " + scene + " --resume --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["u_mean"], j["u_mean"]);
  const auto other = run_tool("dem chute " + scene + " --resume --set slope.theta_deg=25");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("was made with another scene"), std::string::npos) << other.err;

  const auto short_average = run_tool("dem chute " + scene + " --set chute.averaging_time_s=0.02");
  EXPECT_EQ(short_average.exit_code, 2);
  EXPECT_NE(short_average.err.find("key 'chute.averaging_time_s': holds 4 samples"), std::string::npos) << short_average.err;

  // Issue 18, item 6: a run without --resume no longer discards the folder's checkpoint silently, and a
  // second run into a folder in use is refused (the lock held here, as another wallforce would).
  const auto afresh = run_tool("dem chute " + scene);
  EXPECT_EQ(afresh.exit_code, 2);
  EXPECT_NE(afresh.err.find("holds the checkpoint of an earlier run"), std::string::npos) << afresh.err;
  {
    const FolderLock held(out);
    const auto busy = run_tool("dem chute " + scene + " --resume");
    EXPECT_EQ(busy.exit_code, 2);
    EXPECT_NE(busy.err.find("is in use by another wallforce run"), std::string::npos) << busy.err;
  }
  EXPECT_EQ(run_tool("dem chute " + scene + " --resume").exit_code, 0);  // released with its holder

  const std::filesystem::path fresh = out.string() + "_unstable";
  std::filesystem::remove_all(fresh);
  const auto unstable = run_tool("dem chute examples/dem_chute_small.toml --out '" + fresh.string() +
                                 "' --set dem.time_step_s=2e-5");
  EXPECT_EQ(unstable.exit_code, 2);
  EXPECT_NE(unstable.err.find("dem.time_step_s"), std::string::npos) << unstable.err;
  std::filesystem::remove_all(fresh);
}

TEST(Cli, DemWallPrintsTheAgreedJsonFieldsAndWritesTheSameSummary) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("wallforce_test_wall_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const std::string scene = "examples/dem_wall_tiny.toml --out '" + out.string() + "'";
  const auto run = run_tool("dem wall " + scene + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(run.out);
  // Exactly these names, in this order: the comparator and the closure calibration read them.
  const std::vector<std::string> fields = {
      "theta_deg", "H", "h1", "u1", "phi1", "rho1", "I", "Fr", "Fn", "Fn_ci", "Ft", "Ft_ci", "L", "alpha_zm_deg",
      "alpha_sl_deg", "alpha_deg", "h2", "mu_zm", "steady_reached", "averaging_time_s", "grains", "domain",
      "wall_seconds",
      // the measured budget and the geometry the models need (issue 15), then its terms
      "Fn_budget", "Fn_budget_ci", "budget_residual", "Fn_budget_paper", "Fn_budget_paper_ci", "budget_residual_paper",
      "S1_x", "L_influence", "L_dead_zone", "dead_zone_area", "beta_in", "k_in", "beta_out", "k_out", "mu_dead_zone",
      "mu_influence_zone", "h2_normal", "h1_channel", "u1_channel", "q_channel", "q_control", "h_undisturbed",
      "inlet_reached", "seeds", "L_channel", "grains_absorbed", "Fn_seed_spread", "budget_flux_in", "budget_stress_in", "budget_flux_out",
      "budget_stress_out", "budget_weight", "budget_basal_shear", "budget_momentum_change", "budget_bed_normal_load",
      "budget_weight_normal", "budget_mass", "budget", "budget_paper"};
  std::vector<std::string> got;
  for (auto it = j.begin(); it != j.end(); ++it) got.push_back(it.key());
  EXPECT_EQ(got, fields);
  EXPECT_EQ(j["domain"], "minimal");
  EXPECT_GT(j["Fn"].get<double>(), 0.0);
  EXPECT_EQ(j["H"].get<double>(), j["h1"].get<double>());  // default H = h1 (paper)
  for (const char* file : {"wall.h5", "particles.h5", "particles.xdmf", "wall.checkpoint.h5"})
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  const WallSummary s = read_wall_summary(out / "wall.h5");
  EXPECT_EQ(s.Fn, j["Fn"].get<double>());
  EXPECT_EQ(s.mu_zm, j["mu_zm"].get<double>());
  EXPECT_EQ(s.Fn_budget, j["Fn_budget"].get<double>());
  EXPECT_EQ(j["budget"]["wall_force"].get<double>(), j["Fn_budget"].get<double>());
  for (const char* file : {"flow_geometry.png", "budget.png"}) EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  // A finished run resumed reproduces its result; other physics is refused.
  const auto again = run_tool("dem wall " + scene + " --resume --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["Fn"], j["Fn"]);
  const auto other = run_tool("dem wall " + scene + " --resume --set slope.theta_deg=25");
  EXPECT_EQ(other.exit_code, 2);
  const auto below = run_tool("dem wall " + scene + " --set slope.theta_deg=12");
  EXPECT_EQ(below.exit_code, 2);
  EXPECT_NE(below.err.find("wall_dem.theta_min_deg"), std::string::npos) << below.err;
  std::filesystem::remove_all(out);
}

TEST(Cli, DemWallInThePaperGeometryRunsFromItsReservoirAndResumes) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("wallforce_test_reservoir_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const std::string scene = "examples/dem_wall_reservoir_tiny.toml --out '" + out.string() + "'";
  const auto run = run_tool("dem wall " + scene + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["domain"], "paper_reservoir");
  EXPECT_GT(j["Fn"].get<double>(), 0.0);
  EXPECT_GT(j["h1"].get<double>(), 0.0);
  EXPECT_NE(run.err.find("control flow done"), std::string::npos) << run.err;
  EXPECT_TRUE(std::filesystem::exists(out / "wall.checkpoint.h5"));
  EXPECT_FALSE(std::filesystem::exists(out / "control.checkpoint.h5"));
  const auto again = run_tool("dem wall " + scene + " --resume --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["Fn"], j["Fn"]);
  const auto closed = run_tool("dem wall " + scene + " --set wall_reservoir.aperture_over_d=15");
  EXPECT_EQ(closed.exit_code, 2);
  EXPECT_NE(closed.err.find("wall_reservoir.fill_over_d"), std::string::npos) << closed.err;
  std::filesystem::remove_all(out);
}

TEST(Cli, DemWallLammpsDeckWritesTheDeckOrRefusesNamingTheKey) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("wallforce_test_wall_deck_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const auto run = run_tool("dem wall examples/dem_wall_lammps_tiny.toml --lammps-deck '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(std::filesystem::exists(out / "wall.data"));
  EXPECT_TRUE(std::filesystem::exists(out / "in.wall"));
  EXPECT_NE(run.out.find("cd " + out.string() + " && mpirun -np N lmp -in in.wall"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("cd " + out.string() + " && lmp -in in.wall"), std::string::npos) << run.out;
  EXPECT_FALSE(std::filesystem::exists(out / "wall.h5"));  // written, not run
  const auto cell = run_tool("dem wall examples/dem_wall_tiny.toml --lammps-deck '" + out.string() + "'");
  EXPECT_EQ(cell.exit_code, 2);
  EXPECT_NE(cell.err.find("wall_dem.feed"), std::string::npos) << cell.err;
  const auto no_height = run_tool("dem wall examples/dem_wall_reservoir_tiny.toml --lammps-deck '" + out.string() + "'");
  EXPECT_EQ(no_height.exit_code, 2);
  EXPECT_NE(no_height.err.find("wall.height_m"), std::string::npos) << no_height.err;
  std::filesystem::remove_all(out);
}

TEST(Cli, DemWallSweepWritesOneValuePerSlopeAndReusesFinishedSlopes) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("wallforce_test_wall_sweep_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const std::string args = "dem wall-sweep examples/dem_wall_tiny.toml --theta 23:24:1 --out '" + out.string() + "' --json";
  const auto first = run_tool(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(nlohmann::json::parse(first.out)["ran"], 2);
  const Hdf5Reader h5(out / "wall_sweep.h5");
  EXPECT_EQ(h5.read_string_attribute("/", "schema").value_or(""), "wallforce.dem_wall_sweep");
  for (const char* field : {"theta_deg", "Fn", "Fn_ci", "L", "mu_zm", "steady_reached", "wall_seconds"})
    EXPECT_EQ(h5.read_dataset(std::string("/sweep/") + field).size(), 2u) << field;
  EXPECT_EQ(h5.read_dataset("/sweep/theta_deg"), (std::vector<double>{23.0, 24.0}));
  EXPECT_TRUE(std::filesystem::exists(out / "theta_23" / "wall.h5"));
  const auto second = run_tool(args);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(nlohmann::json::parse(second.out)["reused"], 2);
  // A call for one slope still writes the whole sweep: the other slope's finished run is found on disk.
  const auto one = run_tool("dem wall-sweep examples/dem_wall_tiny.toml --theta 24:24:1 --out '" + out.string() + "' --json");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(nlohmann::json::parse(one.out)["reused"], 1);
  EXPECT_EQ(nlohmann::json::parse(one.out)["found"], 1);
  EXPECT_EQ(Hdf5Reader(out / "wall_sweep.h5").read_dataset("/sweep/theta_deg"), (std::vector<double>{23.0, 24.0}));
  std::filesystem::remove_all(out);
}

TEST(Cli, DemWallSweepGrowsTheChannelWhileTheInfluenceZoneReachesTheInlet) {
  // A 20 d channel (H / tan(24 - 4 deg) = 17 d, raised to upstream_min) is too short for the tiny scene's
  // influence zone (issue 15, item 5): with growth 1.5 the slope runs again in channel_1 (30 d), then at the
  // 45 d cap if need be, and the sweep keeps the last.
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("wallforce_test_wall_growth_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const std::string args = "dem wall-sweep examples/dem_wall_tiny.toml --theta 24:24:1 --out '" + out.string() +
                           "' --json --set wall_dem.upstream_growth=1.5 --set wall_dem.upstream_max_over_d=45 "
                           "--set wall_dem.upstream_factor=1 --set wall_dem.upstream_margin_over_d=0 "
                           "--set wall_dem.theta_min_deg=4";
  const auto run = run_tool(args);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const WallSummary first = read_wall_summary(out / "theta_24" / "wall.h5");
  ASSERT_EQ(first.inlet_reached, 1.0) << "the test needs a first channel too short";
  EXPECT_NEAR(first.L_channel / 1e-3, 20.0, 0.5);
  const WallSummary second = read_wall_summary(out / "theta_24" / "channel_1" / "wall.h5");
  EXPECT_NEAR(second.L_channel / 1e-3, 30.0, 0.5);
  const std::filesystem::path third = out / "theta_24" / "channel_2" / "wall.h5";
  EXPECT_EQ(std::filesystem::exists(third), second.inlet_reached == 1.0);
  const WallSummary last = std::filesystem::exists(third) ? read_wall_summary(third) : second;
  const Hdf5Reader h5(out / "wall_sweep.h5");
  EXPECT_EQ(h5.read_dataset("/sweep/L_channel"), (std::vector<double>{last.L_channel}));
  EXPECT_EQ(h5.read_dataset("/sweep/Fn_budget"), (std::vector<double>{last.Fn_budget}));
  const auto refused = run_tool(args + " --set wall_dem.upstream_growth=1.1");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("wall_dem.upstream_growth"), std::string::npos) << refused.err;
  std::filesystem::remove_all(out);
}

TEST(WallSweep, MergesTheSeedsOfASlopeAndWidensTheIntervalToTheirSpread) {
  WallSummary a, b;
  a.Fn = 5.0, a.Fn_ci = 0.3, a.Fn_budget = 5.2, a.Fn_budget_ci = 0.4, a.steady_reached = true, a.wall_seconds = 10;
  b.Fn = 6.0, b.Fn_ci = 0.4, b.Fn_budget = 5.6, b.Fn_budget_ci = 0.3, b.steady_reached = false, b.wall_seconds = 20;
  b.inlet_reached = 1.0;
  const WallSummary m = merge_seed_runs({a, b});
  EXPECT_DOUBLE_EQ(m.Fn, 5.5);
  EXPECT_DOUBLE_EQ(m.Fn_seed_spread, 0.5);
  // Block intervals alone: sqrt(0.3^2 + 0.4^2) / 2 = 0.25, below half the seeds' range (0.5), which wins.
  EXPECT_DOUBLE_EQ(m.Fn_ci, 0.5);
  EXPECT_DOUBLE_EQ(m.Fn_budget, 5.4);
  EXPECT_DOUBLE_EQ(m.Fn_budget_ci, 0.25);  // sqrt(0.4^2 + 0.3^2) / 2 = 0.25 above half the range, 0.2
  EXPECT_DOUBLE_EQ(m.budget_residual, (5.5 - 5.4) / 5.5);
  EXPECT_EQ(m.seeds, 2.0);
  EXPECT_FALSE(m.steady_reached);
  EXPECT_EQ(m.inlet_reached, 1.0);
  EXPECT_DOUBLE_EQ(m.wall_seconds, 30.0);
  EXPECT_DOUBLE_EQ(merge_seed_runs({a}).Fn_ci, 0.3);
}

TEST(Cli, DemWallSweepRunsMoreSeedsAndMergesThem) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("wallforce_test_wall_seeds_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const std::string args = "dem wall-sweep examples/dem_wall_tiny.toml --theta 24:24:1 --out '" + out.string() + "' --json";
  const auto run = run_tool(args + " --seeds 4");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["ran"], 2);
  const WallSummary base = read_wall_summary(out / "theta_24" / "wall.h5");
  const WallSummary other = read_wall_summary(out / "theta_24" / "seed_4" / "wall.h5");
  EXPECT_NE(base.Fn, other.Fn);  // another seed is another flow
  {
    const Hdf5Reader h5(out / "wall_sweep.h5");
    EXPECT_EQ(h5.read_dataset("/sweep/seeds"), std::vector<double>{2.0});
    EXPECT_DOUBLE_EQ(h5.read_dataset("/sweep/Fn").at(0), 0.5 * (base.Fn + other.Fn));
    EXPECT_GE(h5.read_dataset("/sweep/Fn_ci").at(0), 0.5 * std::abs(base.Fn - other.Fn));
  }
  // A later call without --seeds still finds the seed's folder and merges it.
  const auto again = run_tool(args);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["reused"], 1);
  const Hdf5Reader h5b(out / "wall_sweep.h5");
  EXPECT_EQ(h5b.read_dataset("/sweep/seeds"), std::vector<double>{2.0});
  std::filesystem::remove_all(out);
}

TEST(Cli, CalibrateRunsATinySweepEndToEndAndReusesFinishedRuns) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "wallforce_test_calibration";
  std::filesystem::remove_all(out);
  const std::string args = "calibrate examples/calibration_tiny.toml --out '" + (out / "rheology.h5").string() + "' --json";
  const auto first = run_tool(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const nlohmann::json a = nlohmann::json::parse(first.out);
  EXPECT_EQ(a["runs_ran"].get<int>(), 4);  // every run of the plan, none found finished
  EXPECT_EQ(a["points"].get<int>() + a["rejected"].get<int>(), 4);  // each run a point or a rejection
  EXPECT_GE(a["points"].get<int>(), 3);
  EXPECT_GT(a["eq2"]["b"].get<double>(), 0.0);  // friction rises with I
  for (const char* file : {"rheology.h5", "mu_of_I.png", "phi_of_I.png"})
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  // Interrupted or repeated: finished runs are read back, not recomputed, and give the same fit.
  const auto second = run_tool(args);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const nlohmann::json b = nlohmann::json::parse(second.out);
  EXPECT_EQ(b["runs_ran"], 0);
  EXPECT_EQ(b["runs_reused"], 4);
  EXPECT_EQ(b["eq2"]["b"], a["eq2"]["b"]);
  // Issue 18: runs made with another material are not reused (they were, labelled with the new mu), and
  // one slope repeated is no calibration (it was fitted with a covariance of 1e27 and exit 0).
  const auto other_material = run_tool(args + " --set material.friction_coefficient=0.3");
  EXPECT_EQ(other_material.exit_code, 2);
  EXPECT_NE(other_material.err.find("was made with material.friction_coefficient = 0.5, this calibration has "
                                    "material.friction_coefficient = 0.3"),
            std::string::npos)
      << other_material.err;
  const auto one_slope = run_tool(args + " --set 'calibrate.slopes_deg=[23.0, 23.0, 23.0]'");
  EXPECT_EQ(one_slope.exit_code, 2);
  EXPECT_NE(one_slope.err.find("1 distinct slope(s)"), std::string::npos) << one_slope.err;
  // h_stop slopes join the same pool and the same resumable folder: only they run now.
  const auto with_hstop = run_tool(args + " --set calibrate.hstop=true --set 'hstop.slopes_deg=[18.0, 30.0]' "
                                          "--set hstop.depth_max_over_d=4 --set hstop.bisections=1");
  ASSERT_EQ(with_hstop.exit_code, 0) << with_hstop.err;
  const nlohmann::json h = nlohmann::json::parse(with_hstop.out);
  EXPECT_EQ(h["runs_ran"], 2);
  EXPECT_EQ(h["runs_reused"], 4);
  EXPECT_TRUE(std::filesystem::exists(out / "rheology_runs" / "hstop_theta_18" / "hstop.h5"));
  EXPECT_TRUE(std::filesystem::exists(out / "hstop_of_theta.png"));
  EXPECT_EQ(Hdf5Reader(out / "rheology.h5").read_dataset("/hstop/theta_deg").size(), 2u);
  // A scene can then point at the file (relative to the scene's folder).
  std::ofstream(out / "scene.toml") << "[slope]\ntheta_deg = 22.0\n[inflow]\nrule = 'uniform_flow'\nh1_m = 0.02\n"
                                       "[rheology]\nsource = 'file'\nfile = 'rheology.h5'\n";
  const auto predict = run_tool("predict '" + (out / "scene.toml").string() + "' --json");
  ASSERT_EQ(predict.exit_code, 0) << predict.err;
  EXPECT_GT(nlohmann::json::parse(predict.out)["I"].get<double>(), 0.0);
  const auto both = run_tool("predict '" + (out / "scene.toml").string() + "' --set rheology.b=0.4");
  EXPECT_EQ(both.exit_code, 2);  // law keys and a file at once are refused
  EXPECT_NE(both.err.find("the rheology comes from rheology.file"), std::string::npos) << both.err;
}

TEST(Cli, CalibrateWithLammpsExportsDecksAndReportsThemAsAwaitingLammps) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("wallforce_test_lammps_calibration_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const std::string args = "calibrate examples/calibration_tiny.toml --set calibrate.engine=lammps --out '" +
                           (out / "rheology.h5").string() + "'";
  const auto first = run_tool(args + " --json");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const nlohmann::json a = nlohmann::json::parse(first.out);
  ASSERT_EQ(a["awaiting_lammps"].size(), 4u) << first.out;
  for (const char* file : {"in.chute", "chute.data"})
    EXPECT_TRUE(std::filesystem::exists(out / "rheology_runs" / "theta_20_h_6" / file)) << file;
  EXPECT_FALSE(std::filesystem::exists(out / "rheology.h5"));  // nothing to fit yet
  const auto table = run_tool(args);
  EXPECT_EQ(table.exit_code, 0);
  EXPECT_NE(table.out.find("4 of 4 chute runs await LAMMPS"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("theta_24.5_h_6"), std::string::npos) << table.out;
  // A broken dump is a rejected run whose reason names the file and the line; the others still wait.
  std::ofstream(out / "rheology_runs" / "theta_20_h_6" / "dump.txt") << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n";
  const auto broken = run_tool(args);
  EXPECT_EQ(broken.exit_code, 0);
  EXPECT_NE(broken.out.find("3 of 4 chute runs await LAMMPS"), std::string::npos) << broken.out;
  EXPECT_NE(broken.err.find("theta_20_h_6/dump.txt', line 3: the file ends inside a frame"), std::string::npos) << broken.err;
  std::filesystem::remove_all(out);
}

TEST(Cli, SteadyPathAgreesWithTheFiniteVolumeSteadyState) {
  // The same steady state (how much faster the steady path is, is measured by shallow_benchmark, not
  // here: no timing in unit tests, issue 21 item 6). At 24 deg both integrate
  // Eq. 4 over the dead-zone bed (supercritical throughout); 1 % is the FV solver's discretisation error
  // at 400 cells (docs/shallow.md, dead-zone test). At the default 20 deg the dead zone chokes the
  // inflow: the steady path places a standing jump (shallow/steady_profile_jump.hpp) and the FV forms
  // one; measured differences 1.4, 0.9, 0.6 % at 200, 400, 800 cells (the FV depth at the wall top
  // converges like sqrt(dx) to the critical depth), hence 1.5 % at the default 400.
  for (const auto& [args, tolerance] : {std::pair{std::string("--set slope.theta_deg=24"), 0.01}, std::pair{std::string(""), 0.015}}) {
    const auto run = run_tool("compare examples/paper_default.toml " + args + " --models steady,shallow --reference shallow --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    ASSERT_TRUE(j["models"][0].contains("relative_difference")) << run.out;
    EXPECT_LT(std::abs(j["models"][0]["relative_difference"].get<double>()), tolerance) << args;
    for (int m : {0, 1}) EXPECT_GE(j["models"][m]["wall_seconds"].get<double>(), 0.0);  // reported, not judged
  }
}

TEST(Cli, DemHstopBracketsTheStoppingDepth) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "wallforce_test_hstop";
  const auto run = run_tool("dem hstop examples/dem_chute_small.toml --set 'hstop.slopes_deg=[20.0]' "
                            "--set hstop.depth_max_over_d=8 --set hstop.bisections=2 --set chute.length_over_d=12 "
                            "--out '" + out.string() + "' --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["slopes"].size(), 1u);
  const auto& s = j["slopes"][0];
  EXPECT_TRUE(s["bracketed"].get<bool>());  // a 1 d layer stops and an 8 d layer flows at 20 deg
  EXPECT_LE(s["bracket_low_over_d"].get<double>(), s["hstop_over_d"].get<double>());
  EXPECT_GE(s["bracket_high_over_d"].get<double>(), s["hstop_over_d"].get<double>());
  EXPECT_NEAR(s["bracket_high_over_d"].get<double>() - s["bracket_low_over_d"].get<double>(), 7.0 / 4.0, 1e-12);
  EXPECT_TRUE(std::filesystem::exists(out / "hstop.h5"));
  const auto bad = run_tool("dem hstop examples/dem_chute_small.toml --set hstop.depth_max_over_d=0.5");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("hstop.depth_max_over_d"), std::string::npos) << bad.err;
}

TEST(Cli, KeysDocumentsEveryScene) {
  const auto run = run_tool("keys");
  ASSERT_EQ(run.exit_code, 0);
  for (const char* key : {"`slope.theta_deg`", "`inflow.rule`", "`closure.kappa`", "`rheology.file`", "`wall.height_m`",
                          "`shallow.cells`", "`shallow.obstacle`"})
    EXPECT_NE(run.out.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace wallforce
