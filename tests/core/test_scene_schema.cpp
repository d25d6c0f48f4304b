// Scene files against their declared keys: every error names the file, the key and what is allowed.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <unistd.h>

#include "core/error.hpp"
#include "core/scene_schema.hpp"

namespace wallforce {
namespace {

SceneSchema test_schema() {
  SceneSchema s;
  s.real("slope.theta_deg", "deg", std::nullopt, Range::open(0.0, 90.0), "bed inclination")
      .real("material.d_m", "m", 1e-3, Range::positive(), "grain diameter")
      .integer("run.seed", 7, Range::at_least(0), "random seed")
      .text("closure.kind", "final", {"final", "implicit"}, "closure")
      .boolean("run.verbose", false, "talk")
      .optional_real("wall.height_m", "m", Range::positive(), "wall height")
      .optional_real_list("inflow.table_h1_m", "m", Range::positive(), "depths");
  return s;
}

// ctest runs each test in its own process, several at once: file names carry the process id.
std::filesystem::path write_scene(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("wallforce_test_" + name + "_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const SceneSchema schema = test_schema();
  try {
    Scene::load(schema, write_scene("err", text), overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneSchema, DefaultsAndGivenValues) {
  const SceneSchema schema = test_schema();
  const Scene s = Scene::load(schema, write_scene("ok", "[slope]\ntheta_deg = 20\n[closure]\nkind = 'implicit'\n"), {});
  EXPECT_DOUBLE_EQ(s.real("slope.theta_deg"), 20.0);  // an integer is accepted for a number
  EXPECT_DOUBLE_EQ(s.real("material.d_m"), 1e-3);
  EXPECT_EQ(s.integer("run.seed"), 7);
  EXPECT_EQ(s.text("closure.kind"), "implicit");
  EXPECT_FALSE(s.boolean("run.verbose"));
  EXPECT_FALSE(s.has("wall.height_m"));
  EXPECT_TRUE(s.given("slope.theta_deg"));
  EXPECT_FALSE(s.given("material.d_m"));
}

TEST(SceneSchema, UnknownKeyIsAnErrorNamingFileKeyAndNeighbours) {
  const std::string e = error_of("[slope]\ntheta_deg = 20\nthetadeg = 3\n");
  EXPECT_NE(e.find("wallforce_test_err_"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'slope.thetadeg'"), std::string::npos) << e;
  EXPECT_NE(e.find("keys of [slope]: theta_deg"), std::string::npos) << e;
  EXPECT_NE(error_of("[slope]\ntheta_deg = 20\n[bogus]\nx = 1\n").find("known tables"), std::string::npos);
}

TEST(SceneSchema, OutOfRangeNamesTheAllowedRangeAndUnit) {
  const std::string e = error_of("[slope]\ntheta_deg = 95\n");
  EXPECT_NE(e.find("key 'slope.theta_deg' = 95.0 is outside the allowed range (0.0, 90.0) deg"), std::string::npos) << e;
  EXPECT_NE(error_of("[slope]\ntheta_deg = 20\n[material]\nd_m = -1\n").find("allowed range > 0.0 m"), std::string::npos);
  EXPECT_NE(error_of("[slope]\ntheta_deg = 20\n[inflow]\ntable_h1_m = [0.1, -2]\n").find("element -2.0"),
            std::string::npos);
}

TEST(SceneSchema, WrongTypeChoiceAndMissingRequiredKey) {
  EXPECT_NE(error_of("[slope]\ntheta_deg = 'steep'\n").find("must be a number in deg"), std::string::npos);
  EXPECT_NE(error_of("[slope]\ntheta_deg = 20\n[closure]\nkind = 'other'\n").find("is not one of: final, implicit"),
            std::string::npos);
  const std::string e = error_of("[material]\nd_m = 0.002\n");
  EXPECT_NE(e.find("required key 'slope.theta_deg' is missing"), std::string::npos) << e;
  EXPECT_NE(error_of("[slope]\ntheta_deg = 20\n[run]\nseed = 1.5\n").find("must be a integer"), std::string::npos);
  EXPECT_NE(error_of("[slope\n").find("is not valid TOML"), std::string::npos);
}

TEST(SceneSchema, OverridesReplaceFileValuesAndAreChecked) {
  const SceneSchema schema = test_schema();
  const auto file = write_scene("ov", "[slope]\ntheta_deg = 20\n");
  const Scene s = Scene::load(schema, file, {"slope.theta_deg=22.5", "closure.kind=implicit", "wall.height_m=0.03"});
  EXPECT_DOUBLE_EQ(s.real("slope.theta_deg"), 22.5);
  EXPECT_EQ(s.text("closure.kind"), "implicit");  // a bare word is text
  EXPECT_DOUBLE_EQ(*s.optional_real("wall.height_m"), 0.03);
  EXPECT_NE(error_of("[slope]\ntheta_deg = 20\n", {"slope.theta=1"}).find("--set: unknown key 'slope.theta'"),
            std::string::npos);
  EXPECT_NE(error_of("[slope]\ntheta_deg = 20\n", {"wall.height_m=-1"}).find("--set: key 'wall.height_m'"),
            std::string::npos);
  EXPECT_NE(error_of("[slope]\ntheta_deg = 20\n", {"novalue"}).find("expected key=value"), std::string::npos);
}

TEST(SceneSchema, ResolvedSceneReadsBackToTheSameValues) {
  const SceneSchema schema = test_schema();
  const Scene a = Scene::load(schema, write_scene("rt", "[slope]\ntheta_deg = 21.25\n"), {"inflow.table_h1_m=[0.01, 0.02]"});
  const Scene b = Scene::load(schema, write_scene("rt2", a.resolved_toml()), {});
  EXPECT_EQ(a.resolved_toml(), b.resolved_toml());
  EXPECT_DOUBLE_EQ(b.real("slope.theta_deg"), 21.25);
  EXPECT_EQ(b.real_list("inflow.table_h1_m").size(), 2u);
  EXPECT_TRUE(b.given("material.d_m"));  // every default is written out explicitly
}

TEST(SceneSchema, ReferenceListsEveryKeyWithUnitDefaultAndRange) {
  const std::string md = test_schema().reference_markdown();
  EXPECT_NE(md.find("| `slope.theta_deg` | number | deg | required | (0.0, 90.0) | bed inclination |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `closure.kind` | text |  | \"final\" | final \\| implicit | closure |"), std::string::npos) << md;
}

TEST(SceneSchema, RangeDescriptions) {
  EXPECT_EQ(Range::open(0, 90).describe(), "(0.0, 90.0)");
  EXPECT_EQ(Range::left_open(0, 1).describe(), "(0.0, 1.0]");
  EXPECT_EQ(Range::at_least(2).describe(), ">= 2.0");
  EXPECT_TRUE(Range::left_open(0, 1).contains(1.0));
  EXPECT_FALSE(Range::left_open(0, 1).contains(0.0));
  EXPECT_FALSE(Range::any().contains(std::nan("")));
}

}  // namespace
}  // namespace wallforce
