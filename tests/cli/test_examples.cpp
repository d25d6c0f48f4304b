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
      const nlohmann::json& out = run_with(args);
      ASSERT_TRUE(out.contains(field)) << scene.filename() << " " << args << ": no " << field;
      const double got = out.at(field).get<double>();
      EXPECT_NEAR(got, value, tolerance) << scene.filename() << " " << args << ": " << field << " (" << reference << ")";
      ++checks;
    }
  }
  EXPECT_GT(checks, 0);
  EXPECT_GE(verification_scenes, 11);  // issue 5: every verification case is a scene
}

}  // namespace
}  // namespace wallforce
