// The periodic chute: exact momentum accounting, bitwise restart, configuration errors, and the pieces the
// scene is made of (steady-state criterion, block averages, coarse graining, flow depth).
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/block_average.hpp"
#include "dem/chute_scene.hpp"
#include "dem/grain_sizes.hpp"
#include "core/steady_state.hpp"

using namespace wallforce::dem;
using namespace wallforce;

namespace {
ChuteConfig small_chute() {
  ChuteConfig c;
  c.length_over_d = 20.0;
  c.depth_over_d = 6.0;
  c.slope_deg = 24.0;
  c.sample_interval = 0.002;
  c.steady_window = 0.01;
  c.max_transient = 0.02;
  c.averaging_time = 0.02;
  return c;
}

double flowing_momentum(const Grains& g, int axis) {
  double p = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!g.fixed[i]) p += g.mass[i] * (axis == 0 ? g.vx[i] : g.vz[i]);
  return p;
}

double flowing_mass(const Grains& g) {
  double m = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!g.fixed[i]) m += g.mass[i];
  return m;
}
}  // namespace

TEST(ChuteMomentum, FlowMomentumChangeEqualsWeightMinusBasalImpulse) {
  // dP/dt = M g - F_base over any interval, transient included: checks that pair forces are equal and
  // opposite, that the base receives exactly what the flow loses, and the trapezoid impulse accounting.
  const ChuteConfig c = small_chute();
  ChuteCheckpoint cp = chute_build(c);
  DemEngine engine(chute_setup(c), cp.dem);
  engine.advance(2000);  // let the lattice collapse onto the base
  const Grains& g = engine.state().grains;
  const double m = flowing_mass(g);
  const double px0 = flowing_momentum(g, 0), pz0 = flowing_momentum(g, 1);
  const Eigen::Vector2d i0 = engine.state().fixed_impulse;
  const std::uint64_t steps = 5000;
  engine.advance(steps);
  const double t = steps * c.time_step;
  const Eigen::Vector2d di = engine.state().fixed_impulse - i0;
  ASSERT_GT(std::abs(di.y()), 0.1 * m * 9.81 * t);  // the base carries the layer
  const Eigen::Vector2d gvec = chute_setup(c).gravity;
  EXPECT_NEAR(flowing_momentum(g, 0) - px0, m * gvec.x() * t - di.x(), 1e-9 * m * 9.81 * t);
  EXPECT_NEAR(flowing_momentum(g, 1) - pz0, m * gvec.y() * t - di.y(), 1e-9 * m * 9.81 * t);
}

TEST(ChuteRestart, CheckpointResumeIsBitwise) {
  for (int threads : {1, 2}) {
    ChuteConfig c = small_chute();
    c.threads = threads;
    // On an oversubscribed machine each OpenMP barrier can cost a scheduler time slice: keep the 2-thread
    // run short (samples every 50 steps so that both legs still sample).
    if (threads > 1) c.sample_interval = c.steady_window = 50 * c.time_step;
    const std::uint64_t total = threads == 1 ? 9000 : 120, stop = threads == 1 ? 4321 : 57;
    ChuteRunner straight(chute_build(c));
    ChuteRunner first_leg(chute_build(c));
    straight.run(total);
    first_leg.run(stop);  // stop between samples
    const ChuteCheckpoint saved = first_leg.checkpoint();
    ChuteRunner resumed(saved);
    resumed.run(total - stop);
    EXPECT_TRUE(resumed.engine().state() == straight.engine().state()) << threads;
    EXPECT_TRUE(resumed.progress() == straight.progress()) << threads;
    EXPECT_GE(straight.progress().series.time.size(), 1u);
    if (threads > 1) continue;
    // Run both to the end: identical results.
    straight.run();
    resumed.run();
    ASSERT_TRUE(straight.finished());
    const ChuteResult a = straight.result(), b = resumed.result();
    EXPECT_EQ(a.mean_velocity, b.mean_velocity);
    EXPECT_EQ(a.basal_friction, b.basal_friction);
    EXPECT_EQ(a.profiles.velocity_x, b.profiles.velocity_x);
    EXPECT_EQ(a.series, b.series);
  }
}

TEST(Threads, ResultsIdenticalForAnyThreadCount) {
  // A collapsed chute (many contacts, base grains, gravity): 1 and 2 threads give bitwise equal states.
  const ChuteConfig c = small_chute();
  DemEngine settle(chute_setup(c), chute_build(c).dem);
  settle.advance(20000);  // the lattice collapses onto the base
  DemSetup setup = chute_setup(c);
  DemEngine one(setup, settle.state());
  const std::uint64_t builds_before = one.state().neighbors.builds;
  // Calls of several lengths (one step, odd counts, long runs) and enough steps for list rebuilds inside
  // the parallel region; 3 threads give blocks of unequal size and a thread with two lower neighbours.
  const std::vector<std::uint64_t> calls{1, 7, 60, 1, 1500, 433};
  for (const int threads : {2, 3}) {
    setup.threads = threads;
    DemEngine many(setup, settle.state());
    DemEngine serial(chute_setup(c), settle.state());
    for (const std::uint64_t steps : calls) {
      serial.advance(steps);
      many.advance(steps);
      ASSERT_TRUE(serial.state() == many.state()) << threads << " threads, after a call of " << steps;
    }
    EXPECT_EQ(serial.pair_forces().fx, many.pair_forces().fx);
    EXPECT_EQ(serial.pair_forces().branch_z, many.pair_forces().branch_z);
    EXPECT_EQ(serial.pair_forces().touching, many.pair_forces().touching);
    EXPECT_GT(contact_count(many), 20u);
    EXPECT_GE(many.state().neighbors.builds, builds_before + 3) << "the run must rebuild the list on the team";
  }
}

TEST(ChuteConfigCheck, BadKeysNamedWithRange) {
  auto message = [](const ChuteConfig& c) -> std::string {
    try {
      chute_validate(c);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  ChuteConfig c = small_chute();
  c.slope_deg = 95.0;
  EXPECT_NE(message(c).find("key 'slope.theta_deg' = 95 must be in (0, 90)"), std::string::npos) << message(c);
  c = small_chute();
  c.material.polydispersity = 0.7;
  EXPECT_NE(message(c).find("key 'material.polydispersity' = 0.7 is outside the allowed range [0.0, 0.5)"),
            std::string::npos) << message(c);
  c = small_chute();
  c.length_over_d = 5.0;
  EXPECT_NE(message(c).find("key 'chute.length_over_d' = 5.0 is outside the allowed range >= 10.0"), std::string::npos)
      << message(c);
  c = small_chute();
  c.contact.normal_stiffness = -5.0;
  EXPECT_NE(message(c).find("key 'material.kn_N_m'"), std::string::npos) << message(c);
  c = small_chute();
  c.contact.restitution = 1.2;
  EXPECT_NE(message(c).find("key 'material.restitution'"), std::string::npos) << message(c);
  c = small_chute();
  c.time_step = 1e-5;
  try {
    chute_build(c);
    ChuteRunner r(chute_build(c));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("key 'dem.time_step_s'"), std::string::npos) << e.what();
  }
}

TEST(ChuteBuild, GeometryAndReportedCollisionTime) {
  const ChuteConfig c = small_chute();
  const ChuteCheckpoint cp = chute_build(c);
  const double d = c.material.diameter;
  // Base row tiles the period: sum of diameters plus gaps equals L, gaps below d_max / n.
  double used = 0.0;
  for (std::size_t i = 0; i < cp.base_grains; ++i) {
    EXPECT_TRUE(cp.dem.grains.fixed[i]);
    EXPECT_EQ(cp.dem.grains.z[i], 0.0);
    used += 2.0 * cp.dem.grains.radius[i];
  }
  const double gap = (c.length_over_d * d - used) / static_cast<double>(cp.base_grains);
  EXPECT_GE(gap, 0.0);
  EXPECT_LT(gap, 1.1 * d / static_cast<double>(cp.base_grains));
  for (std::size_t i = 0; i < cp.dem.grains.size(); ++i) {
    EXPECT_GE(cp.dem.grains.radius[i], 0.45 * d * (1.0 - 1e-12));
    EXPECT_LE(cp.dem.grains.radius[i], 0.55 * d * (1.0 + 1e-12));
  }
  ChuteRunner r(cp);
  const ChuteResult res = r.result();
  EXPECT_NEAR(res.collision_time, collision_time_no_tension(1e4, 0.5 * grain_mass(d, 2450.0, GrainShape::sphere),
                                                            damping_ratio_no_tension(0.5)), 1e-15);
  EXPECT_NEAR(res.collision_time_over_dt, res.collision_time / 4e-6, 1e-12);
  EXPECT_GT(res.time_step_limit, 4e-6);
}

TEST(SteadyState, CriterionOnSyntheticSeries) {
  std::vector<double> w{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  EXPECT_EQ(steady_verdict(w, 0.02, 1e-9), SteadyVerdict::not_yet);  // steady growth
  w = {5.0, 5.3, 4.8, 5.1, 4.9, 5.2};
  EXPECT_EQ(steady_verdict(w, 0.02, 1e-9), SteadyVerdict::steady);   // noise, no drift
  w = {5.0, 5.0, 5.0, 5.0};
  EXPECT_EQ(steady_verdict(w, 0.02, 1e-9), SteadyVerdict::not_yet);  // too few windows
  w = {5.0, 1.0, 1e-12};
  EXPECT_EQ(steady_verdict(w, 0.02, 1e-9), SteadyVerdict::arrested);
}

TEST(BlockAverage, StandardErrorOfIndependentSamples) {
  SplitMix64 rng{42};
  std::vector<double> v(100000);
  for (double& x : v) x = rng.uniform();  // variance 1/12
  const MeanWithError m = block_average(v, 20);
  EXPECT_NEAR(m.mean, 0.5, 4.0 * std::sqrt(1.0 / 12.0 / v.size()));
  // SE of 20 block means is itself uncertain by ~1/sqrt(2*19) = 16 %.
  EXPECT_NEAR(m.standard_error, std::sqrt(1.0 / 12.0 / v.size()), 0.5 * std::sqrt(1.0 / 12.0 / v.size()));
  // Correlated series (each value repeated 1000 times): the block SE sees the true, larger error.
  std::vector<double> c;
  for (int k = 0; k < 100; ++k) c.insert(c.end(), 1000, rng.uniform());
  EXPECT_GT(block_average(c, 10).standard_error, 5.0 * std::sqrt(1.0 / 12.0 / c.size()));
}

TEST(DepthProfiles, DiskSlabAreasAndFlowDepth) {
  const double r = 0.5e-3;
  EXPECT_NEAR(disk_area_in_slab(0.0, r, -r, r), M_PI * r * r, 1e-18);
  EXPECT_NEAR(disk_area_in_slab(0.0, r, 0.0, 1.0), 0.5 * M_PI * r * r, 1e-18);
  double sum = 0.0;
  for (int k = -4; k < 4; ++k) sum += disk_area_in_slab(0.1e-3, r, k * 0.25e-3, (k + 1) * 0.25e-3);
  EXPECT_NEAR(sum, M_PI * r * r, 1e-18);
  // One row of touching disks of diameter d on a line: phi_2D over the slab [z - d/2, z + d/2] is pi/4.
  ProfileGrid grid{0.0, 1e-3, 3, 10e-3, 1e-3};
  Grains g;
  for (int i = 0; i < 10; ++i) g.add((i + 0.5) * 1e-3, 1.5e-3, r, 1.0, 1.0, false);
  const std::vector<double> phi = phi_2d_instant(grid, g);
  EXPECT_NEAR(phi[1], M_PI / 4.0, 1e-12);
  EXPECT_EQ(phi[0], 0.0);
  // Flow depth: a plateau of 0.8 from z = 0 to 10 and zero above gives h = 10 (half crossing at the edge).
  ProfileGrid tall{-1.0, 1.0, 20, 1.0, 1.0};
  std::vector<double> plateau(20, 0.0);
  for (int b = 1; b <= 10; ++b) plateau[b] = 0.8;
  plateau[11] = 0.4;  // bin centred at z = 10.5 half full: crossing at its centre
  EXPECT_NEAR(flow_depth(plateau, tall, 0.0), 10.5, 1e-12);
}

TEST(ChuteDisks, DiskOptionMassInertiaAndRun) {
  ChuteConfig c = small_chute();
  c.material.shape = GrainShape::disk;
  c.time_step = 1e-4;  // disks per metre of thickness are far heavier: t_c ~ 4e-3 s
  const ChuteCheckpoint cp = chute_build(c);
  const Grains& g = cp.dem.grains;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double d = 2.0 * g.radius[i];
    EXPECT_NEAR(g.mass[i], 2450.0 * M_PI * d * d / 4.0, 1e-12 * g.mass[i]);
    if (!g.fixed[i]) {
      EXPECT_NEAR(1.0 / g.inv_inertia[i], g.mass[i] * d * d / 8.0, 1e-12 * g.mass[i] * d * d);
    }
  }
  EXPECT_EQ(cp.grid.thickness, 1.0);
  ChuteRunner r(cp);
  r.run();  // 0.02 s transient cap + 0.02 s average at dt = 1e-4 s
  EXPECT_TRUE(r.finished());
  EXPECT_GT(r.progress().series.time.size(), 5u);
  EXPECT_GT(r.progress().series.basal_normal.back(), 0.0);
}
