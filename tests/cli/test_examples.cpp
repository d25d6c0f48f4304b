// Every scene under examples/ runs, and each with an <name>.expected.toml beside it meets the figures
// listed there, each with its tolerance and the independent reference it comes from. A wall scene runs
// through `wallforce predict`; a scene with a [verification] table (a verification case of the shallow
// solver) through `wallforce verify`, which measures the case against its reference.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <toml.hpp>

#include <map>

#include "tests/cli/run_tool.hpp"

namespace wallforce {
namespace {

std::vector<std::filesystem::path> example_scenes() {
  std::vector<std::filesystem::path> scenes;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(WALLFORCE_SOURCE_DIR) / "examples")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".toml" && name.find(".expected.") == std::string::npos) scenes.push_back(e.path());
  }
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

TEST(Examples, EverySceneRunsAndEveryExpectedFigureHolds) {
  int checks = 0, verification_scenes = 0;
  for (const auto& scene : example_scenes()) {
    const bool verification = toml::parse(scene.string()).contains("verification");
    verification_scenes += verification;
    const std::string command = verification ? "verify '" : "predict '";
    std::map<std::string, nlohmann::json> outputs;  // by extra arguments: each distinct run once
    const auto run_with = [&](const std::string& args) -> const nlohmann::json& {
      if (!outputs.count(args)) {
        const auto r = test::run_tool(command + scene.string() + "' " + args + " --json");
        EXPECT_EQ(r.exit_code, 0) << scene << " " << args << "\n" << r.err;
        outputs[args] = r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
      }
      return outputs[args];
    };
    ASSERT_FALSE(run_with("").empty()) << scene;
    auto expected = scene;
    expected.replace_extension(".expected.toml");
    if (!std::filesystem::exists(expected)) continue;
    const toml::value doc = toml::parse(expected.string());
    for (const auto& check : toml::find<std::vector<toml::value>>(doc, "check")) {
      const std::string args = toml::find_or<std::string>(check, "args", "");
      const std::string field = toml::find<std::string>(check, "field");
      const double value = toml::find<double>(check, "expected");
      const double tolerance = toml::find<double>(check, "tolerance");
      const std::string reference = toml::find<std::string>(check, "reference");
      // Every reference says what it is (issue 21): independent (paper, exact solution, by hand),
      // cross_method (another of our methods), or regression (a recorded output: say how to regenerate it).
      const std::string kind = toml::find_or<std::string>(check, "kind", "");
      EXPECT_TRUE(kind == "independent" || kind == "cross_method" || kind == "regression")
          << expected.filename() << " " << field << ": kind '" << kind << "'";
      if (kind == "regression") {
        EXPECT_FALSE(toml::find_or<std::string>(check, "regenerate", "").empty()) << expected.filename() << " " << field;
      }
      const nlohmann::json& out = run_with(args);
      ASSERT_TRUE(out.contains(field)) << scene.filename() << " " << args << ": no " << field;
      const double got = out.at(field).get<double>();
      EXPECT_NEAR(got, value, tolerance) << scene.filename() << " " << args << ": " << field << " (" << reference << ")";
      ++checks;
    }
  }
  EXPECT_GT(checks, 0);
  EXPECT_GE(verification_scenes, 12);  // issue 5: every verification case is a scene (issue 20: stoker the 12th)
}

// The DEM scenes as written, through the command they are for (issue 21, item 9: only `predict` ran
// them), each with one physical expectation: the chute flows down the slope (u > 0, 0 < phi_3D < 0.74, the
// densest packing of spheres), the wall is pushed (Fn > 0; its known answers are in tests/dem/test_dem_wall.cpp).
// dem_wall_reservoir_tiny.toml and calibration_tiny.toml run as
// written in Cli.DemWallInThePaperGeometryRunsFromItsReservoirAndResumes and
// Cli.CalibrateRunsATinySweepEndToEndAndReusesFinishedRuns; calibration_paper.toml is the long
// calibration (docs/calibration.md).
TEST(Examples, TheDemScenesRunAsWrittenThroughTheirCommands) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("wallforce_examples_dem_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  const auto chute = test::run_tool("dem chute examples/dem_chute_small.toml --json --out '" + (out / "chute").string() + "'");
  ASSERT_EQ(chute.exit_code, 0) << chute.err;
  const nlohmann::json c = nlohmann::json::parse(chute.out);
  EXPECT_GT(c["u_mean"].get<double>(), 0.0);
  EXPECT_GT(c["phi_3d"].get<double>(), 0.0);
  EXPECT_LT(c["phi_3d"].get<double>(), 0.7405);
  const auto wall = test::run_tool("dem wall examples/dem_wall_tiny.toml --json --out '" + (out / "wall").string() + "'");
  ASSERT_EQ(wall.exit_code, 0) << wall.err;
  const nlohmann::json w = nlohmann::json::parse(wall.out);
  EXPECT_GT(w["Fn"].get<double>(), 0.0);
  std::filesystem::remove_all(out);
}

// paper_closure_file.toml reads the paper's closure from data/closure_paper.h5; it must give the built-in
// closure's numbers exactly, at every slope of the paper's range (what its expected file used to claim
// without checking).
TEST(Examples, ThePapersClosureFileGivesTheBuiltInClosureBitForBit) {
  for (int theta = 16; theta <= 32; theta += 2) {
    const std::string args = " --theta " + std::to_string(theta) + " --json";
    const auto built_in = test::run_tool("predict examples/paper_default.toml" + args);
    const auto from_file = test::run_tool("predict examples/paper_closure_file.toml" + args);
    ASSERT_EQ(built_in.exit_code, 0) << built_in.err;
    ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
    const nlohmann::json a = nlohmann::json::parse(built_in.out), b = nlohmann::json::parse(from_file.out);
    for (const char* field : {"Fn", "F_dyn", "F_pressure", "F_weight_friction", "L", "V0"})
      EXPECT_EQ(a[field], b[field]) << theta << " deg, " << field;
  }
}

}  // namespace
}  // namespace wallforce
