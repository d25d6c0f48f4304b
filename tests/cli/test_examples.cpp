// Every scene under examples/ runs, and each with an <name>.expected.toml beside it meets the figures
// listed there, each with its tolerance and the independent reference it comes from.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <toml.hpp>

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
  int checks = 0;
  for (const auto& scene : example_scenes()) {
    const auto run = test::run_tool("predict '" + scene.string() + "' --json");
    ASSERT_EQ(run.exit_code, 0) << scene << "\n" << run.err;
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
      const auto r = test::run_tool("predict '" + scene.string() + "' " + args + " --json");
      ASSERT_EQ(r.exit_code, 0) << scene << " " << args << "\n" << r.err;
      const double got = nlohmann::json::parse(r.out).at(field).get<double>();
      EXPECT_NEAR(got, value, tolerance) << scene.filename() << " " << args << ": " << field << " (" << reference << ")";
      ++checks;
    }
  }
  EXPECT_GT(checks, 0);
}

}  // namespace
}  // namespace wallforce
