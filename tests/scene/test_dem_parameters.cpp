// The DEM's parameter tables (dem::*_parameters()) as a scene uses them: every key sets its own member
// (two keys on one member, or a key on the wrong struct, would show as a value not read back), a scene
// with no DEM keys gives the structs' defaults, and a bad value is named by its scene key.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/scene_keys.hpp"

namespace wallforce {
namespace {

// A value inside `range`, different for each index k of n (integers: as far as the range allows).
double distinct_value(const Range& r, std::size_t k, std::size_t n, bool integer) {
  const double frac = 0.1 + 0.8 * (static_cast<double>(k) + 0.5) / static_cast<double>(n);
  double v = std::isfinite(r.min) && std::isfinite(r.max) ? r.min + (r.max - r.min) * frac
             : std::isfinite(r.min)                       ? r.min + 1.0 + 0.37 * static_cast<double>(k)
                                                          : 1.0 + 0.37 * static_cast<double>(k);
  if (integer) v = std::clamp(std::round(v), std::ceil(r.min + (r.min_open ? 0.5 : 0.0)), r.max);
  return v;
}

template <class Config>
void expect_every_key_sets_its_own_member(const ParameterTable<Config>& table) {
  std::vector<std::string> overrides = {"slope.theta_deg=20"};
  std::vector<SceneValue> expected;
  const auto& entries = table.entries();
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const KeySpec& s = entries[k].spec;
    SceneValue v;
    if (s.path == "slope.theta_deg") v = 20.0;
    else if (s.type == KeyType::real) v = distinct_value(s.range, k, entries.size(), false);
    else if (s.type == KeyType::integer) v = static_cast<long long>(distinct_value(s.range, k, entries.size(), true));
    else if (s.type == KeyType::boolean) v = !std::get<bool>(entries[k].get(Config{}));
    else if (s.type == KeyType::text) v = s.choices.back();
    expected.push_back(v);
    if (s.path != "slope.theta_deg") overrides.push_back(s.path + "=" + format_scene_value(v));
  }
  const Config c = table.read(Scene::load(scene_keys(), std::nullopt, overrides));
  for (std::size_t k = 0; k < entries.size(); ++k)
    EXPECT_EQ(entries[k].get(c), expected[k]) << entries[k].spec.path << " does not set its own member";
}

TEST(DemParameters, EveryKeySetsItsOwnMember) {
  expect_every_key_sets_its_own_member(dem::wall_parameters());
  expect_every_key_sets_its_own_member(dem::hstop_parameters());
}

TEST(DemParameters, ASceneWithoutDemKeysGivesTheStructDefaults) {
  const Scene scene = Scene::load(scene_keys(), std::nullopt, {"slope.theta_deg=20"});
  dem::WallConfig defaults;
  defaults.control.slope_deg = 20.0;
  const dem::WallConfig read = dem::wall_parameters().read(scene);
  for (const auto& e : dem::wall_parameters().entries())
    EXPECT_EQ(e.get(read), e.get(defaults)) << e.spec.path;
}

TEST(DemParameters, TheOneWallHeightKeySetsTheDemWall) {
  const auto load = [](std::vector<std::string> o) {
    o.push_back("slope.theta_deg=20");
    return build_wall_dem_config(Scene::load(scene_keys(), std::nullopt, o));
  };
  EXPECT_DOUBLE_EQ(load({"wall.height_m=0.015", "material.d_m=0.002"}).wall_height_over_d, 7.5);
  EXPECT_EQ(load({}).wall_height_over_d, 0.0);  // not given: H = h1 of the control flow, as the analytic model
}

TEST(DemParameters, LibraryErrorsNameTheSceneKey) {
  const auto error = [](const std::vector<std::string>& extra) -> std::string {
    std::vector<std::string> o = {"slope.theta_deg=20"};
    o.insert(o.end(), extra.begin(), extra.end());
    try {
      build_wall_dem_config(Scene::load(scene_keys(), std::nullopt, o));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  // Cross-key checks, which only the library can make, name the keys as a scene spells them.
  EXPECT_NE(error({"wall_dem.upstream_min_over_d=50", "wall_dem.upstream_max_over_d=40"})
                .find("key 'wall_dem.upstream_max_over_d' = 40 must be in [wall_dem.upstream_min_over_d, inf)"),
            std::string::npos)
      << error({"wall_dem.upstream_min_over_d=50", "wall_dem.upstream_max_over_d=40"});
  const std::string e = error({"material.restitution=0.1"});
  EXPECT_NE(e.find("key 'material.restitution' = 0.1"), std::string::npos) << e;
  EXPECT_NE(e.find("dem.damping = \"tensile_formula\""), std::string::npos) << e;
  // A code-built config is held to the declared ranges.
  dem::WallConfig w;
  w.blocks = 1;
  try {
    dem::wall_validate(w);
    FAIL() << "blocks = 1 passed";
  } catch (const std::invalid_argument& x) {
    EXPECT_NE(std::string(x.what()).find("key 'wall_dem.blocks' = 1 is outside the allowed range >= 2"),
              std::string::npos)
        << x.what();
  }
}

}  // namespace
}  // namespace wallforce
