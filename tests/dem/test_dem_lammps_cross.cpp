// Cross-code check (ctest label "long", ~25 s): a small periodic chute (L = 20 d, h ~ 10 d, theta = 21 deg) is
// run to steady state by our engine; from that identical state both our engine and LAMMPS (deck from
// lammps_deck(), `lmp` on PATH) run 4 s. The depth-averaged velocity u_bar and the bulk phi_3D, both measured
// by our own code on each code's samples (LAMMPS through a dump every 0.01 s), agree within three combined
// standard errors. Skipped, with a message, when lmp is not installed.
// Known contact-law differences (docs/dem.md): LAMMPS uses one global gamma_n (set for two mean grains) and
// caps the tangential force with the total normal force.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "dem/chute_scene.hpp"
#include "dem/lammps_deck.hpp"

using namespace wallforce::dem;

namespace {
struct Samples {
  std::vector<double> u_bar, phi_3d;
};

void measure(const Grains& g, const ProfileGrid& grid, double z_base, Samples& out) {
  double m = 0.0, p = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!g.fixed[i]) m += g.mass[i], p += g.mass[i] * g.vx[i];
  out.u_bar.push_back(p / m);
  const std::vector<double> phi = phi_2d_instant(grid, g);
  const double h = flow_depth(phi, grid, z_base);
  double sum = 0.0;
  int bins = 0;
  for (std::size_t b = 0; b < grid.bins; ++b) {
    const double zc = grid.z_min + (b + 0.5) * grid.bin_width - z_base;
    if (zc >= 0.25 * h && zc <= 0.75 * h) sum += phi[b], ++bins;
  }
  out.phi_3d.push_back(2.0 / 3.0 * sum / bins);
}
}  // namespace

TEST(LammpsCrossCheck, SmallChuteVelocityAndVolumeFraction) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0) GTEST_SKIP() << "lmp (LAMMPS) not on PATH: cross-code check skipped";
  ChuteConfig c;
  c.length_over_d = 20.0;
  c.depth_over_d = 10.0;
  c.slope_deg = 21.0;
  c.sample_interval = 0.01;
  c.steady_window = 0.25;
  c.max_transient = 3.0;
  c.averaging_time = 0.01;
  ChuteRunner runner(chute_build(c));
  while (runner.progress().phase == ChutePhase::transient) runner.run(2500);
  ASSERT_TRUE(runner.progress().steady_reached);
  const DemState start = runner.engine().state();
  const ProfileGrid grid = runner.profile_grid();
  const double z_base = 0.5 * c.material.diameter;
  const std::uint64_t per_sample = 2500, samples = 400;

  const DemSetup setup = chute_setup(c);
  Samples ours;
  DemEngine engine(setup, start);
  for (std::uint64_t k = 0; k < samples; ++k) {
    engine.advance(per_sample);
    measure(engine.state().grains, grid, z_base, ours);
  }

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("wallforce_dem_cross_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const double m_mean = grain_mass(c.material.diameter, c.material.density, c.material.shape);
  const LammpsDeck deck = lammps_deck(setup, start, per_sample * samples, m_mean, "chute.data");
  std::string input = deck.input.substr(0, deck.input.rfind("run "));
  input += fmt::format("dump samples mobile custom {} dump.txt id x y radius mass vx\ndump_modify samples sort id\n",
                       per_sample);
  input += fmt::format("run {}\n", per_sample * samples);
  std::ofstream(dir / "chute.data") << deck.data;
  std::ofstream(dir / "in.chute") << input;
  const std::string command = "cd '" + dir.string() + "' && lmp -in in.chute -log log.lammps > lmp.out 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "see " << dir;

  std::size_t mobile = 0;
  for (std::uint8_t f : start.grains.fixed) mobile += f ? 0 : 1;
  Samples lammps;
  std::ifstream dump(dir / "dump.txt");
  std::string line;
  int frame = 0;
  while (std::getline(dump, line)) {
    if (line.rfind("ITEM: ATOMS", 0) != 0) continue;
    Grains g;
    for (std::size_t k = 0; k < mobile && std::getline(dump, line); ++k) {
      std::istringstream in(line);
      double id, x, y, r, m, vx;
      in >> id >> x >> y >> r >> m >> vx;
      const std::size_t i = g.add(x, y, r, m, 1.0, false);
      g.vx[i] = vx;
    }
    if (frame++ > 0) measure(g, grid, z_base, lammps);  // frame 0 is the shared start
  }
  ASSERT_EQ(lammps.u_bar.size(), samples);
  const MeanWithError u_o = block_average(ours.u_bar, 10), u_l = block_average(lammps.u_bar, 10);
  const MeanWithError p_o = block_average(ours.phi_3d, 10), p_l = block_average(lammps.phi_3d, 10);
  std::printf("u_bar: ours %.4f +- %.4f, LAMMPS %.4f +- %.4f m/s\n", u_o.mean, u_o.standard_error, u_l.mean,
              u_l.standard_error);
  std::printf("phi_3D: ours %.4f +- %.4f, LAMMPS %.4f +- %.4f\n", p_o.mean, p_o.standard_error, p_l.mean,
              p_l.standard_error);
  EXPECT_NEAR(u_o.mean, u_l.mean, 3.0 * std::hypot(u_o.standard_error, u_l.standard_error));
  EXPECT_NEAR(p_o.mean, p_l.mean, 3.0 * std::hypot(p_o.standard_error, p_l.standard_error));
  std::filesystem::remove_all(dir);
}
