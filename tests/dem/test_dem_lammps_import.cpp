// Import of LAMMPS chute dumps (dem/lammps_dump.hpp, chute_result_from_frames): frames of our own engine
// written in the dump format give the same results as our engine measured them; bad dumps are refused
// with the file and the line.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include <fmt/format.h>

#include "dem/chute_scene.hpp"
#include "dem/lammps_deck.hpp"
#include "dem/lammps_dump.hpp"

namespace wallforce::dem {
namespace {

ChuteConfig tiny_chute() {  // examples/calibration_tiny.toml at 23 deg
  ChuteConfig c;
  c.length_over_d = 16.0;
  c.depth_over_d = 6.0;
  c.slope_deg = 23.0;
  c.sample_interval = 0.005;
  c.steady_window = 0.05;
  c.max_transient = 1.0;
  c.averaging_time = 0.2;
  return c;
}

TEST(LammpsImport, OurFramesInDumpFormatGiveOurOwnResults) {
  const ChuteCheckpoint built = chute_build(tiny_chute());
  ChuteRunner runner(built);
  const auto per_sample = static_cast<std::uint64_t>(std::llround(built.config.sample_interval / built.config.time_step));
  std::string dump = lammps_dump_frame_text(0, runner.engine().state().grains, built.grid.length_x);
  while (!runner.finished()) {
    runner.run(per_sample);
    dump += lammps_dump_frame_text(runner.engine().state().step, runner.engine().state().grains, built.grid.length_x);
  }
  for (int k = 0; k < 5; ++k) {  // LAMMPS runs a fixed time: frames after the averaging window are ignored
    dump += lammps_dump_frame_text(runner.engine().state().step + (k + 1) * per_sample, runner.engine().state().grains,
                                   built.grid.length_x);
  }
  std::istringstream in(dump);
  const ChuteResult imported = chute_result_from_frames(built, lammps_dump_read(in, "ours.txt", built.config.material.shape));
  const ChuteResult ours = runner.result();
  ASSERT_TRUE(ours.steady_reached);
  EXPECT_TRUE(imported.finished);
  EXPECT_EQ(imported.steady_reached, ours.steady_reached);
  EXPECT_EQ(imported.steady_time, ours.steady_time);
  EXPECT_EQ(imported.averaging_time, ours.averaging_time);
  EXPECT_EQ(imported.series.time, ours.series.time);
  EXPECT_EQ(imported.mean_velocity, ours.mean_velocity);  // bitwise: the same measuring code on the same state
  EXPECT_EQ(imported.flow_depth, ours.flow_depth);
  EXPECT_EQ(imported.phi_3d_bulk, ours.phi_3d_bulk);
  EXPECT_EQ(imported.kinetic_energy, ours.kinetic_energy);
  EXPECT_EQ(imported.inertial_number, ours.inertial_number);
  EXPECT_GT(imported.inertial_number.standard_error, 0.0);
  EXPECT_TRUE(std::isnan(imported.basal_friction.mean));  // not in a dump
}

TEST(LammpsImport, TheExportedDeckDumpsWhatTheReaderNeeds) {
  const ChuteCheckpoint built = chute_build(tiny_chute());
  const LammpsDeck deck = lammps_chute_deck(built);
  EXPECT_NE(deck.input.find(std::string("custom 1250 dump.txt ") + kLammpsDumpColumns), std::string::npos) << deck.input;
  EXPECT_NE(deck.input.find("run 300000\n"), std::string::npos) << deck.input;  // (1 + 0.2) s / 4e-6 s
  EXPECT_NE(deck.input.find("read_data chute.data"), std::string::npos);
}

TEST(LammpsImport, TheDeckGivesEveryPairOurNormalDampingAndFreezesTheBase) {
  const ChuteConfig config = tiny_chute();
  const ChuteCheckpoint built = chute_build(config);
  const LammpsDeck deck = lammps_chute_deck(built);
  const ContactLaw law = make_contact_law(config.contact);
  // Tsuji damping eta_n = alpha(e') sqrt(m_eff kn) with alpha(e') = 2 zeta: our Cn = 2 zeta sqrt(kn m_eff).
  const double e_prime = lammps_tsuji_restitution(2.0 * law.zeta);
  EXPECT_NEAR(lammps_tsuji_alpha(e_prime), 2.0 * law.zeta, 1e-12);
  EXPECT_NE(deck.input.find("pair_style granular\n"), std::string::npos) << deck.input;
  EXPECT_NE(deck.input.find(fmt::format("pair_coeff * * hooke {:.17g} {:.17g} tangential linear_history {:.17g} 0 "
                                        "{:.17g} damping tsuji limit_damping\n",
                                        law.kn, e_prime, law.kt, law.mu)),
            std::string::npos)
      << deck.input;
  // m_eff against a base grain = the mobile grain's mass (ours: base grains of infinite mass); base-base
  // pairs stay excluded and the base is still not integrated.
  EXPECT_NE(deck.input.find("fix base_frozen base freeze\n"), std::string::npos);
  EXPECT_NE(deck.input.find("exclude type 2 2"), std::string::npos);
  EXPECT_NE(deck.input.find("fix integrate mobile nve/sphere"), std::string::npos);
  // The alpha fit decreases on [0, 1]; a damping it cannot express is refused.
  EXPECT_DOUBLE_EQ(lammps_tsuji_alpha(0.0), 1.2728);
  EXPECT_GT(lammps_tsuji_alpha(0.3), lammps_tsuji_alpha(0.6));
  EXPECT_THROW(lammps_tsuji_restitution(1.5), std::invalid_argument);
  // The former deck stays available (the benchmark's throughput reference).
  const LammpsDeck old = lammps_deck(chute_setup(config), built.dem, 10, 1e-6, "chute.data",
                                     LammpsContactStyle::hooke_history);
  EXPECT_NE(old.input.find("pair_style gran/hooke/history"), std::string::npos);
  EXPECT_EQ(old.input.find("freeze"), std::string::npos);
}

std::string refusal(const std::string& text) {
  std::istringstream in(text);
  try {
    lammps_dump_read(in, "run/dump.txt", GrainShape::sphere);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(LammpsImport, BadDumpsAreRefusedWithTheFileAndTheLine) {
  const std::string head = "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp fm pp\n0 1\n0 1\n-1 1\n";
  const std::string columns = std::string("ITEM: ATOMS ") + kLammpsDumpColumns + "\n";
  const std::string atom = "1 0.1 0.2 0.0005 1e-6 0.3 0 0\n";
  std::istringstream good(head + columns + atom + "2 0.3 0.2 0.0005 1e-6 0.1 0.2 5\n");
  const std::vector<LammpsDumpFrame> frames = lammps_dump_read(good, "run/dump.txt", GrainShape::sphere);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].timestep, 100u);
  EXPECT_EQ(frames[0].grains.z[1], 0.2);
  EXPECT_EQ(frames[0].grains.omega[1], 5.0);

  EXPECT_EQ(refusal(head + "ITEM: ATOMS id x y radius mass vx\n" + atom + atom),
            "LAMMPS dump 'run/dump.txt', line 9: column 'vy' missing; the deck must dump `id x y radius mass vx vy omegaz`");
  EXPECT_EQ(refusal(head + columns + atom), "LAMMPS dump 'run/dump.txt', line 10: the file ends inside a frame (expected atom 2 of 2)");
  EXPECT_EQ(refusal(head + columns + atom + "2 0.3 nan 0.0005 1e-6 0.1 0.2 5\n"),
            "LAMMPS dump 'run/dump.txt', line 11: value 'nan' is not finite");
  EXPECT_EQ(refusal(head + columns + atom + "2 0.3 0.2\n"),
            "LAMMPS dump 'run/dump.txt', line 11: 3 values on an atom line, the header names 8");
  EXPECT_EQ(refusal("ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n"),
            "LAMMPS dump 'run/dump.txt', line 3: the file ends inside a frame (expected the atom count)");
  EXPECT_EQ(refusal(""), "LAMMPS dump 'run/dump.txt' holds no frame");
}

}  // namespace
}  // namespace wallforce::dem
