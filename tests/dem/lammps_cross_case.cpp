#include "tests/dem/lammps_cross_case.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "dem/lammps_deck.hpp"
#include "dem/lammps_dump.hpp"
#include "core/checksum.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce::dem {
namespace {

void measure(const ChuteConfig& config, const Grains& g, const ProfileGrid& grid, CrossSamples& out) {
  std::uint64_t flowing = 0;
  for (std::uint8_t f : g.fixed) flowing += f ? 0 : 1;
  const ChuteFrameMeasures m = chute_measure_frame(config, grid, g, flowing);
  out.u_bar.push_back(m.mean_velocity);
  out.phi_3d.push_back(m.phi_3d_bulk);
}

}  // namespace

std::optional<CrossCase> make_cross_case(std::uint64_t seed) {
  CrossCase c;
  ChuteConfig& cfg = c.config;
  cfg.seed = seed;
  cfg.length_over_d = 20.0;
  cfg.depth_over_d = 10.0;
  cfg.slope_deg = 21.0;
  cfg.sample_interval = 0.01;
  cfg.steady_window = 0.25;
  cfg.max_transient = 3.0;
  cfg.averaging_time = 0.01;
  ChuteRunner runner(chute_build(cfg));
  while (runner.progress().phase == ChutePhase::transient) runner.run(2500);
  if (!runner.progress().steady_reached) return std::nullopt;
  c.start = runner.engine().state();
  // From this shared start both codes run the same law: LAMMPS caps the tangential force with the total
  // normal force, so ours does too here (dem.coulomb_normal = "total"; docs/dem.md).
  cfg.contact.coulomb_normal = CoulombNormal::total;
  c.grid = runner.profile_grid();
  c.z_base = 0.5 * cfg.material.diameter;
  return c;
}

std::string start_checksum(const CrossCase& c) {
  Checksum sum;
  const Grains& g = c.start.grains;
  for (const std::vector<double>* v : {&g.x, &g.z, &g.vx, &g.vz, &g.omega, &g.radius})
    for (double x : *v) sum.add(x);
  return sum.hex();
}

CrossSamples run_ours(const CrossCase& c) {
  CrossSamples ours;
  DemEngine engine(chute_setup(c.config), c.start);
  for (std::uint64_t k = 0; k < c.samples; ++k) {
    engine.advance(c.per_sample);
    measure(c.config, engine.state().grains, c.grid, ours);
  }
  return ours;
}

std::optional<CrossSamples> run_lammps(const CrossCase& c, std::string& why_not) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0) {
    why_not = "lmp (LAMMPS) is not on PATH";
    return std::nullopt;
  }
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("wallforce_dem_cross_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const DemSetup setup = chute_setup(c.config);
  const double m_mean = grain_mass(c.config.material.diameter, c.config.material.density, c.config.material.shape);
  const LammpsDeck deck = lammps_deck(setup, c.start, c.per_sample * c.samples, m_mean, "chute.data");
  const std::string input = lammps_input_with_dump(deck.input, c.per_sample, c.per_sample * c.samples);
  std::ofstream(dir / "chute.data") << deck.data;
  std::ofstream(dir / "in.chute") << input;
  const std::string command = "cd '" + dir.string() + "' && lmp -in in.chute -log log.lammps > lmp.out 2>&1";
  if (std::system(command.c_str()) != 0) {
    why_not = "lmp failed; see " + dir.string();
    return std::nullopt;
  }
  CrossSamples lammps;
  std::ifstream dump(dir / "dump.txt");
  for (const LammpsDumpFrame& frame : lammps_dump_read(dump, (dir / "dump.txt").string(), c.config.material.shape))
    if (frame.timestep > 0) measure(c.config, frame.grains, c.grid, lammps);  // step 0 is the shared start
  std::filesystem::remove_all(dir);
  return lammps;
}

void write_lammps_reference(const std::filesystem::path& path, const std::vector<StoredLammpsRun>& runs,
                            const std::string& version) {
  Hdf5Writer file(path);
  file.set_attribute("/", "schema", "wallforce.lammps_reference");
  file.set_attribute("/", "schema_version", 2.0);
  file.set_attribute("/", "lammps_version", version);
  file.set_attribute("/", "case", "periodic chute L = 20 d, h ~ 10 d, theta = 21 deg, 4 s sampled every 0.01 s, one "
                                  "run per seed (tests/dem/lammps_cross_case.hpp)");
  std::vector<double> seeds;
  for (const StoredLammpsRun& r : runs) {
    const std::string g = "/seed_" + std::to_string(r.seed);
    file.write_dataset(g + "/u_bar", r.samples.u_bar, "m/s", "depth-averaged velocity per sample");
    file.write_dataset(g + "/phi_3d", r.samples.phi_3d, "1", "bulk volume fraction per sample");
    file.set_attribute(g, "start_checksum", r.start_checksum);
    seeds.push_back(static_cast<double>(r.seed));
  }
  file.write_dataset("/seeds", seeds, "1", "the seeds of the ensemble");
  file.commit();
}

std::vector<StoredLammpsRun> read_lammps_reference(const std::filesystem::path& path) {
  const Hdf5Reader file(path);
  std::vector<StoredLammpsRun> runs;
  if (!file.exists("/seeds")) return runs;  // the one-run reference of schema 1: no start checksum, not usable
  for (double seed : file.read_dataset("/seeds")) {
    StoredLammpsRun r;
    r.seed = static_cast<std::uint64_t>(seed);
    const std::string g = "/seed_" + std::to_string(r.seed);
    r.start_checksum = file.read_string_attribute(g, "start_checksum").value_or("");
    r.samples = {file.read_dataset(g + "/u_bar"), file.read_dataset(g + "/phi_3d")};
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace wallforce::dem
