// Cross-code check (ctest label "long", ~2 min; tests/dem/lammps_cross_case.hpp): our engine and LAMMPS run
// the same small chute from the same steady state for 4 s, for each seed of an ensemble of realisations
// (kCrossSeeds); u_bar and the bulk phi_3D are measured by our code on each code's samples. The two codes
// agree when their ensemble means differ by less than the two-sample Student interval at 99 % built from
// the seed-to-seed spread of each side (not from one run's block SE, which understates the run-to-run
// spread 2-3x, issue 21 item 3). LAMMPS runs when `lmp` is installed; otherwise the stored reference
// data/lammps_reference/small_chute_21deg.h5 (make_lammps_reference) stands in for it, and is used only
// if it was run from the very start state our engine builds today (a checksum per seed, stored with it).
// The deck gives every pair our normal damping (dem/lammps_deck.hpp), and from the shared start our
// engine caps the tangential force with the total normal force as LAMMPS does (dem.coulomb_normal =
// "total"), so the two codes run the same law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "tests/dem/lammps_cross_case.hpp"

using namespace wallforce::dem;

namespace {

double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

double variance_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return s / static_cast<double>(v.size() - 1);
}

}  // namespace

TEST(LammpsCrossCheck, SmallChuteVelocityAndVolumeFractionOverAnEnsembleOfSeeds) {
  const std::filesystem::path stored_path = std::filesystem::path(WALLFORCE_SOURCE_DIR) / "data/lammps_reference/small_chute_21deg.h5";
  std::vector<StoredLammpsRun> stored;
  std::vector<double> u_ours, u_lammps, phi_ours, phi_lammps;
  const char* source = "LAMMPS run now";
  for (std::uint64_t seed : kCrossSeeds) {
    const auto c = make_cross_case(seed);
    ASSERT_TRUE(c.has_value()) << "seed " << seed << ": the chute did not reach steady state";
    const CrossSamples ours = run_ours(*c);
    std::string why;
    std::optional<CrossSamples> lammps = run_lammps(*c, why);
    if (!lammps) {
      if (stored.empty()) {
        ASSERT_TRUE(std::filesystem::exists(stored_path)) << why << ", and no stored reference at " << stored_path;
        stored = read_lammps_reference(stored_path);
        ASSERT_FALSE(stored.empty()) << stored_path << " holds no seed ensemble: regenerate it with make_lammps_reference";
      }
      source = "stored LAMMPS reference";
      const auto run = std::find_if(stored.begin(), stored.end(), [&](const StoredLammpsRun& r) { return r.seed == seed; });
      ASSERT_NE(run, stored.end()) << "seed " << seed << " is not in " << stored_path;
      ASSERT_EQ(run->start_checksum, start_checksum(*c))
          << "seed " << seed << ": the stored LAMMPS run started from another state than our engine builds today; "
          << "regenerate " << stored_path << " with make_lammps_reference (needs lmp)";
      lammps = run->samples;
    }
    ASSERT_EQ(lammps->u_bar.size(), c->samples);
    u_ours.push_back(mean_of(ours.u_bar)), u_lammps.push_back(mean_of(lammps->u_bar));
    phi_ours.push_back(mean_of(ours.phi_3d)), phi_lammps.push_back(mean_of(lammps->phi_3d));
    std::printf("seed %llu: u_bar ours %.4f LAMMPS %.4f m/s, phi_3D ours %.4f LAMMPS %.4f\n",
                static_cast<unsigned long long>(seed), u_ours.back(), u_lammps.back(), phi_ours.back(), phi_lammps.back());
  }
  // Two samples of n = 4 seeds each, pooled variance: t(0.995, 2n - 2 = 6) = 3.707 (Student tables).
  const double n = static_cast<double>(u_ours.size()), t = 3.707;
  const auto interval = [&](const std::vector<double>& a, const std::vector<double>& b) {
    return t * std::sqrt(0.5 * (variance_of(a) + variance_of(b)) * 2.0 / n);
  };
  std::printf("%s: u_bar %.4f vs %.4f m/s (+- %.4f), phi_3D %.4f vs %.4f (+- %.4f)\n", source, mean_of(u_ours),
              mean_of(u_lammps), interval(u_ours, u_lammps), mean_of(phi_ours), mean_of(phi_lammps),
              interval(phi_ours, phi_lammps));
  EXPECT_NEAR(mean_of(u_ours), mean_of(u_lammps), interval(u_ours, u_lammps));
  EXPECT_NEAR(mean_of(phi_ours), mean_of(phi_lammps), interval(phi_ours, phi_lammps));
}
