// Cross-code check of the wall scene (issue 19, item 4; ctest label "long", ~8 min with lmp): the shipped tiny
// reservoir scene examples/dem_wall_lammps_tiny.toml run by our engine (`wallforce dem wall`) and by LAMMPS from
// the same deck (`--lammps-deck`, `lmp -in in.wall`, then `--from-lammps`: the user's own commands), for each
// seed of an ensemble; the two codes agree when their ensemble means of Fn and of the dead-zone length L differ
// by less than the two-sample Student interval at 95 % built from each side's seed-to-seed spread (one run's
// block interval understates the run-to-run spread, docs/dem_wall.md), L's widened to its resolution (one
// 1 d column). The scene caps the tangential force with the total normal force as LAMMPS does
// (dem.coulomb_normal = "total"), so both run the same contact law; what still differs is listed in
// dem/wall/lammps_wall_deck.hpp (square-edged 0.01 d walls, the refill's size generator).
// Without `lmp` the stored LAMMPS side data/lammps_reference/tiny_wall_28deg.h5 stands in, used only for the
// very deck today's code writes (a checksum of the deck per seed; WALLFORCE_USE_STORED_LAMMPS=1 forces that path).
// Regenerate it on a machine with lmp:
//   WALLFORCE_WRITE_LAMMPS_WALL_REFERENCE=data/lammps_reference/tiny_wall_28deg.h5 build/tests/test_lammps_wall_cross_long
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include <fmt/format.h>
#include <gsl/gsl_statistics_double.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "core/checksum.hpp"
#include "core/hdf5_file.hpp"
#include "core/statistics.hpp"
#include "dem/wall/lammps_wall_deck.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/scene_keys.hpp"
#include "tests/cli/run_tool.hpp"

namespace wallforce {
namespace {

using test::run_tool;

const std::string kScene = "examples/dem_wall_lammps_tiny.toml";
constexpr std::uint64_t kSeeds[] = {3, 4, 5, 6};
const std::filesystem::path kStored = std::filesystem::path(WALLFORCE_SOURCE_DIR) / "data/lammps_reference/tiny_wall_28deg.h5";

struct Answer {
  double Fn = 0.0, Fn_ci = 0.0, L = 0.0;
  bool steady = false;
};

Answer answer_of(const std::string& json) {
  const nlohmann::json j = nlohmann::json::parse(json);
  return {j["Fn"].get<double>(), j["Fn_ci"].get<double>(), j["L"].get<double>(), j["steady_reached"].get<bool>()};
}

// The deck both codes start from, as today's code writes it for this seed.
std::string deck_checksum(std::uint64_t seed) {
  const Scene scene = Scene::load(scene_keys(), std::string(WALLFORCE_SOURCE_DIR) + "/" + kScene,
                                  {"dem.seed=" + std::to_string(seed)});
  const dem::WallConfig config = build_wall_dem_config(scene);
  const dem::LammpsWallDeck deck = dem::lammps_wall_deck(config, dem::WallRunner(config).checkpoint());
  Checksum c;
  c.add(deck.deck.data);
  c.add(deck.deck.input);
  return c.hex();
}

double mean_of(const std::vector<double>& v) { return gsl_stats_mean(v.data(), 1, v.size()); }
double variance_of(const std::vector<double>& v) { return gsl_stats_variance(v.data(), 1, v.size()); }

TEST(LammpsWallCrossCheck, TinyReservoirWallForceAndDeadZoneOverAnEnsembleOfSeeds) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("wallforce_wall_cross_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  // WALLFORCE_USE_STORED_LAMMPS=1 reads the stored side even where lmp is installed (to check that path).
  const bool live = !std::getenv("WALLFORCE_USE_STORED_LAMMPS") && std::system("command -v lmp > /dev/null 2>&1") == 0;
  const char* write_to = std::getenv("WALLFORCE_WRITE_LAMMPS_WALL_REFERENCE");
  if (write_to && !live) FAIL() << "WALLFORCE_WRITE_LAMMPS_WALL_REFERENCE needs lmp on PATH";
  std::optional<Hdf5Reader> stored;
  if (!live) {
    ASSERT_TRUE(std::filesystem::exists(kStored)) << "lmp is not on PATH, and no stored reference at " << kStored;
    stored.emplace(kStored);
  }
  std::vector<double> fn_ours, fn_lammps, l_ours, l_lammps;
  std::vector<Answer> lammps_answers;
  std::vector<std::string> checksums;
  for (std::uint64_t seed : kSeeds) {
    const std::string set = " --set dem.seed=" + std::to_string(seed);
    const auto ours_run = run_tool("dem wall " + kScene + set + " --out '" + (dir / fmt::format("ours_{}", seed)).string() +
                                   "' --json");
    ASSERT_EQ(ours_run.exit_code, 0) << ours_run.err;
    const Answer ours = answer_of(ours_run.out);
    const std::string checksum = deck_checksum(seed);
    Answer lammps;
    if (live) {
      const std::filesystem::path deck = dir / fmt::format("lammps_{}", seed);
      const auto made = run_tool("dem wall " + kScene + set + " --lammps-deck '" + deck.string() + "'");
      ASSERT_EQ(made.exit_code, 0) << made.err;
      const std::string command = "cd '" + deck.string() + "' && lmp -in in.wall -log log.lammps > lmp.out 2>&1";
      ASSERT_EQ(std::system(command.c_str()), 0) << "lmp failed; see " << deck;
      const auto imported = run_tool("dem wall " + kScene + set + " --from-lammps '" + deck.string() + "' --out '" +
                                     (dir / fmt::format("imported_{}", seed)).string() + "' --json");
      ASSERT_EQ(imported.exit_code, 0) << imported.err;
      lammps = answer_of(imported.out);
      std::filesystem::remove_all(deck);  // its dumps: a few hundred MB
    } else {
      const std::string g = fmt::format("/seed_{}", seed);
      ASSERT_TRUE(stored->exists(g)) << "seed " << seed << " is not in " << kStored;
      ASSERT_EQ(stored->read_string_attribute(g, "deck_checksum").value_or(""), checksum)
          << "seed " << seed << ": the stored LAMMPS run was made from another deck than today's code writes; "
          << "regenerate " << kStored << " (see the head of this file; needs lmp)";
      lammps = {*stored->read_double_attribute(g, "Fn"), *stored->read_double_attribute(g, "Fn_ci"),
                *stored->read_double_attribute(g, "L"), *stored->read_double_attribute(g, "steady_reached") != 0.0};
    }
    lammps_answers.push_back(lammps);
    checksums.push_back(checksum);
    fn_ours.push_back(ours.Fn), fn_lammps.push_back(lammps.Fn);
    l_ours.push_back(ours.L), l_lammps.push_back(lammps.L);
    std::printf("seed %llu: Fn ours %.4f +- %.4f (steady %d), LAMMPS %.4f +- %.4f (steady %d) N/m; L ours %.1f, "
                "LAMMPS %.1f d\n", static_cast<unsigned long long>(seed), ours.Fn, ours.Fn_ci, ours.steady, lammps.Fn,
                lammps.Fn_ci, lammps.steady, ours.L / 1e-3, lammps.L / 1e-3);
  }
  if (write_to) {
    Hdf5Writer file(write_to);
    file.set_attribute("/", "schema", "wallforce.lammps_wall_reference");
    file.set_attribute("/", "schema_version", 1.0);
    file.set_attribute("/", "case", kScene + ": LAMMPS runs of its deck per seed, measured by --from-lammps "
                                             "(tests/cli/test_lammps_wall_cross_long.cpp)");
    std::vector<double> seeds;
    for (std::size_t k = 0; k < lammps_answers.size(); ++k) {
      const std::string g = fmt::format("/seed_{}", kSeeds[k]);
      file.set_attribute(g, "Fn", lammps_answers[k].Fn);
      file.set_attribute(g, "Fn_ci", lammps_answers[k].Fn_ci);
      file.set_attribute(g, "L", lammps_answers[k].L);
      file.set_attribute(g, "steady_reached", lammps_answers[k].steady ? 1.0 : 0.0);
      file.set_attribute(g, "deck_checksum", checksums[k]);
      seeds.push_back(static_cast<double>(kSeeds[k]));
    }
    file.write_dataset("/seeds", seeds, "1", "the seeds of the ensemble");
    file.commit();
  }
  // Two samples of n = 4 seeds, pooled variance: Student's t(0.975, 2n - 2 = 6).
  const double n = static_cast<double>(fn_ours.size()), t = student_t_975(2 * fn_ours.size() - 2), cell = 1e-3;
  const auto interval = [&](const std::vector<double>& a, const std::vector<double>& b) {
    return t * std::sqrt(0.5 * (variance_of(a) + variance_of(b)) * 2.0 / n);
  };
  const double fn_interval = interval(fn_ours, fn_lammps), l_interval = std::max(interval(l_ours, l_lammps), cell);
  std::printf("%s: Fn %.4f vs %.4f N/m (+- %.4f), L %.1f vs %.1f d (+- %.1f)\n", live ? "LAMMPS run now" : "stored LAMMPS",
              mean_of(fn_ours), mean_of(fn_lammps), fn_interval, mean_of(l_ours) / cell, mean_of(l_lammps) / cell,
              l_interval / cell);
  EXPECT_NEAR(mean_of(fn_ours), mean_of(fn_lammps), fn_interval);
  EXPECT_NEAR(mean_of(l_ours), mean_of(l_lammps), l_interval);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wallforce
