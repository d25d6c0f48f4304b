// Cross-code check (ctest label "long", ~25 s; tests/dem/lammps_cross_case.hpp): our engine and LAMMPS run the
// same small chute from the same steady state for 4 s; u_bar and the bulk phi_3D, measured by our code on each
// code's samples, agree within three combined standard errors (block averages of 10 blocks: 99.7 % for
// Gaussian block means). LAMMPS runs when `lmp` is installed; otherwise the stored reference
// data/lammps_reference/small_chute_21deg.h5 (made by make_lammps_reference with LAMMPS) stands in for it.
// The deck gives every pair our normal damping (dem/lammps_deck.hpp), and from the shared start our engine
// caps the tangential force with the total normal force as LAMMPS does (dem.coulomb_normal = "total"), so the
// two codes run the same law.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/block_average.hpp"
#include "tests/dem/lammps_cross_case.hpp"

using namespace wallforce::dem;
using namespace wallforce;

TEST(LammpsCrossCheck, SmallChuteVelocityAndVolumeFraction) {
  const auto c = make_cross_case();
  ASSERT_TRUE(c.has_value()) << "the chute did not reach steady state";
  const CrossSamples ours = run_ours(*c);
  std::string why;
  std::optional<CrossSamples> lammps = run_lammps(*c, why);
  const char* source = "LAMMPS run now";
  if (!lammps) {
    const std::filesystem::path stored = std::filesystem::path(WALLFORCE_SOURCE_DIR) / "data/lammps_reference/small_chute_21deg.h5";
    ASSERT_TRUE(std::filesystem::exists(stored)) << why << ", and no stored reference at " << stored;
    lammps = read_lammps_reference(stored);
    source = "stored LAMMPS reference";
  }
  ASSERT_EQ(lammps->u_bar.size(), c->samples);
  const MeanWithError u_o = block_average(ours.u_bar, 10), u_l = block_average(lammps->u_bar, 10);
  const MeanWithError p_o = block_average(ours.phi_3d, 10), p_l = block_average(lammps->phi_3d, 10);
  std::printf("%s\nu_bar: ours %.4f +- %.4f, LAMMPS %.4f +- %.4f m/s\n", source, u_o.mean, u_o.standard_error,
              u_l.mean, u_l.standard_error);
  std::printf("phi_3D: ours %.4f +- %.4f, LAMMPS %.4f +- %.4f\n", p_o.mean, p_o.standard_error, p_l.mean,
              p_l.standard_error);
  EXPECT_NEAR(u_o.mean, u_l.mean, 3.0 * std::hypot(u_o.standard_error, u_l.standard_error));
  EXPECT_NEAR(p_o.mean, p_l.mean, 3.0 * std::hypot(p_o.standard_error, p_l.standard_error));
}
