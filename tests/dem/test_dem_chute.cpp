// The periodic chute: exact momentum accounting, bitwise restart, configuration errors, and the pieces the
// scene is made of (steady-state criterion, block averages, coarse graining, flow depth).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/block_average.hpp"
#include "dem/chute_scene.hpp"
#include "dem/grain_exchange.hpp"
#include "dem/wall/wall_config.hpp"
#include "core/steady_state.hpp"
#include "tests/support/portable_normal.hpp"
#include "dem/plane_wall.hpp"
#include "tests/support/small_chute.hpp"

using namespace wallforce::dem;
using namespace wallforce;

namespace {
using wallforce::test::small_chute;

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
    c.min_grains_per_thread = 1;  // the small chute on a team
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
    setup.min_grains_per_thread = 1;  // the small chute on a team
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

TEST(Threads, APlaneWallMovingAlongItsNormalGivesTheOneThreadStateOnATeam) {
  // A ceiling pressed down into the collapsed chute, brought to rest under gravity normal to the bed: a wall
  // moving along its normal visits every mobile grain at every step, so every grain of every slab goes
  // through the engine's arrays at the step's serial end (advance_slabs(), slab_list_synced()). The grains at
  // rest keep the list from being rebuilt, so the wall meets grains that were not its candidates at the build.
  // 2 and 3 threads must give the one-thread states bitwise.
  const ChuteConfig c = small_chute();
  DemEngine settle(chute_setup(c), chute_build(c).dem);
  settle.advance(20000);
  DemState pressed = settle.state();
  Grains& g = pressed.grains;
  std::fill(g.vx.begin(), g.vx.end(), 0.0);
  std::fill(g.vz.begin(), g.vz.end(), 0.0);
  std::fill(g.omega.begin(), g.omega.end(), 0.0);
  std::vector<double> tops;
  for (std::size_t i = 0; i < g.size(); ++i) tops.push_back(g.z[i] + g.radius[i]);
  std::sort(tops.begin(), tops.end());
  PlaneWall ceiling;
  // Half a diameter above the highest grain, beyond the reach of the first build's wall candidates.
  ceiling.point = Eigen::Vector2d(0.0, tops.back() + 0.5 * c.material.diameter);
  ceiling.normal = Eigen::Vector2d(0.0, -1.0);
  ceiling.velocity = Eigen::Vector2d(0.0, -0.3);  // m/s: 1.25 d over the 1043 steps
  pressed.walls.push_back(ceiling);
  pressed.forces_current = false;
  DemSetup setup = chute_setup(c);
  setup.gravity = Eigen::Vector2d(0.0, -9.81);
  const std::vector<std::uint64_t> calls{1, 37, 600, 5, 400};
  for (const int threads : {2, 3}) {
    DemEngine serial(setup, pressed);
    DemSetup team = setup;
    team.threads = threads;
    team.min_grains_per_thread = 1;
    DemEngine many(team, pressed);
    for (const std::uint64_t steps : calls) {
      serial.advance(steps);
      many.advance(steps);
      ASSERT_TRUE(serial.state() == many.state()) << threads << " threads, after a call of " << steps;
    }
    EXPECT_EQ(many.work_shares().size(), static_cast<std::size_t>(threads)) << "the team stepped on slabs";
    EXPECT_GT(many.state().walls.front().contacts.size(), 3u) << "the ceiling must press on grains";
    EXPECT_EQ(serial.state().walls.front().contacts.size(), many.state().walls.front().contacts.size());
  }
}

namespace {

// The collapsed chute with a segment wall across it, and hooks that lift and lower a run of base grains (the
// first, fixed ones, in the first fifth of the chute), with a side task.
struct LiftedChute {
  ChuteConfig c = small_chute();
  DemState walled;
  std::uint32_t lifted_end = 0;
  std::vector<double> z_rest;

  LiftedChute() {
    DemEngine settle(chute_setup(c), chute_build(c).dem);
    settle.advance(2000);
    walled = settle.state();
    const Grains& g0 = settle.state().grains;
    const double d = c.material.diameter, length = c.length_over_d * d;
    SegmentWall wall;  // above the base, through the flow: the grains it cuts are taken out
    wall.bottom = Eigen::Vector2d(0.75 * length, 1.5 * d);
    wall.top = Eigen::Vector2d(0.75 * length, 4.0 * d);
    std::vector<std::uint8_t> keep(g0.size(), 1);
    for (std::size_t i = 0; i < g0.size(); ++i)
      if (segment_contact(g0.x[i], g0.z[i], g0.radius[i], wall).overlap > 0.02 * d) {
        EXPECT_FALSE(g0.fixed[i]);
        keep[i] = 0;
      }
    grains_remove(walled, keep);
    walled.segments.push_back(wall);
    for (std::size_t i = 0; i < walled.grains.size(); ++i)  // onto the wall within the tests' steps
      if (!walled.grains.fixed[i]) walled.grains.vx[i] += 0.3;
    walled.forces_current = false;
    while (lifted_end < g0.size() && g0.fixed[lifted_end] && g0.x[lifted_end] < 0.2 * length) ++lifted_end;
    z_rest.assign(g0.z.begin(), g0.z.begin() + lifted_end);
  }

  DemEngine engine(int threads) const {
    DemSetup setup = chute_setup(c);
    setup.threads = threads;
    setup.min_grains_per_thread = 1;
    return DemEngine(setup, walled);
  }

  // done: the steps of the calls before; side_done: the side task's last step; out_of_order: steps whose
  // after_step ran before their side task.
  StepHooks hooks(DemEngine& engine, const std::uint64_t& done, std::uint64_t& side_done,
                  std::uint64_t& out_of_order, bool declared) const {
    const double d = c.material.diameter, dt = c.time_step;
    auto lift = [d](std::uint64_t step) { return 0.05 * d * (1.0 - std::cos(2e-3 * static_cast<double>(step))); };
    StepHooks h;
    h.before_step = [this, &engine, &done, lift, dt](std::uint64_t k) {
      Grains& g = engine.prescribed_state().grains;
      for (std::uint32_t i = 0; i < lifted_end; ++i) g.vz[i] = (z_rest[i] + lift(done + k + 1) - g.z[i]) / dt;
    };
    h.after_step = [this, &engine, &done, &side_done, &out_of_order, lift](std::uint64_t k) {
      Grains& g = engine.prescribed_state().grains;
      for (std::uint32_t i = 0; i < lifted_end; ++i) g.z[i] = z_rest[i] + lift(done + k + 1);
      out_of_order += side_done != done + k + 1;
    };
    h.side = [&done, &side_done](std::uint64_t k) { side_done = done + k + 1; };
    if (declared) h.prescribed_end = lifted_end;
    return h;
  }
};

}  // namespace

TEST(Threads, HooksAndAWallOnTheirOwnSlabsGiveTheOneThreadStateWithoutASerialEnd) {
  // Where the hooks declare the grains they prescribe (StepHooks::prescribed_begin) and one slab owns them and
  // another the wall's candidates, each step ends on those slabs' threads, with no serial end and no barrier
  // after the forces; where they declare none, on one thread. Both must give the one-thread state bitwise,
  // with the side task of each step before that step's after_step on any thread count.
  const LiftedChute chute;
  ASSERT_GT(chute.lifted_end, 2u);
  const double d = chute.c.material.diameter;
  auto run = [&](int threads, bool declared, std::uint64_t& serial_ends) {
    DemEngine engine = chute.engine(threads);
    std::uint64_t done = 0, side_done = 0, out_of_order = 0;
    const StepHooks hooks = chute.hooks(engine, done, side_done, out_of_order, declared);
    for (const std::uint64_t steps : {1u, 37u, 600u, 5u, 900u}) {
      engine.advance(steps, true, hooks);
      done += steps;
    }
    EXPECT_EQ(out_of_order, 0u) << threads << " threads";
    serial_ends = engine.serial_step_ends();
    return engine.state();
  };
  std::uint64_t serial_ends = 0;
  const DemState one = run(1, true, serial_ends);
  EXPECT_GT(one.segments.front().impulse.x(), 0.0) << "the flow must press on the wall";
  EXPECT_GT(std::abs(one.grains.z[0] - chute.z_rest[0]), 1e-3 * d) << "the hooks must move the lifted grains";
  EXPECT_TRUE(one == run(2, true, serial_ends));
  // The cut follows the threads' measured speed, so a slow thread may have a slab boundary split the lifted
  // grains or the wall's candidates at some cut: then a step ends on one thread.
  EXPECT_LT(serial_ends, 1543u) << "steps end on the slabs' own threads";
  EXPECT_TRUE(one == run(2, false, serial_ends));
  EXPECT_EQ(serial_ends, 1543u) << "undeclared hooks: every step ends on one thread";
  DemEngine engine = chute.engine(1);
  StepHooks mobile;
  mobile.prescribed_begin = chute.lifted_end;  // a range reaching past the base grains
  mobile.prescribed_end = static_cast<std::uint32_t>(chute.walled.grains.size());
  EXPECT_THROW(engine.advance(1, true, mobile), std::invalid_argument);
}

TEST(Threads, AnOverlapWhereStepsEndOnTheSlabsThreadsIsReportedAsOnOneThread) {
  // Where each step ends on the slabs' own threads, a deep overlap of step k is learnt after step k + 1's
  // barrier, once the hooks of step k have run and the grains have drifted on: the report must still name
  // the step, the pair and the pair's values of step k, as one thread does (the scene is then discarded,
  // StepHooks). Two grains of the slab far from the hooks' one, and two in the hooks' own, are driven into
  // each other; the calls of 1 and of 7 steps find it at a call's last step and inside one.
  const LiftedChute chute;
  const double length = chute.c.length_over_d * chute.c.material.diameter;
  const Grains& g = chute.walled.grains;
  const NeighborList& nl = chute.walled.neighbors;
  for (const double near_x : {0.1 * length, 0.5 * length})
    for (const std::uint64_t calls : {1u, 7u}) {
      // The listed pair of two mobile grains closest to near_x.
      std::size_t best = nl.pair_count();
      for (std::size_t p = 0; p < nl.pair_count(); ++p)
        if (!g.fixed[nl.first[p]] && !g.fixed[nl.second[p]] &&
            (best == nl.pair_count() || std::abs(g.x[nl.first[p]] - near_x) < std::abs(g.x[nl.first[best]] - near_x)))
          best = p;
      ASSERT_LT(best, nl.pair_count());
      const std::uint32_t a = nl.first[best], b = nl.second[best];
      std::vector<std::string> messages;
      std::vector<std::size_t> pairs;
      std::uint64_t serial_ends = 0;
      for (const int threads : {1, 2}) {
        DemEngine engine = chute.engine(threads);
        std::uint64_t done = 0, side_done = 0, out_of_order = 0;
        const StepHooks hooks = chute.hooks(engine, done, side_done, out_of_order, true);
        engine.advance(20, false, hooks);  // a few steps ended on the slabs' threads first
        done = 20;
        Grains& s = engine.prescribed_state().grains;
        const double ux = s.x[b] - s.x[a], uz = s.z[b] - s.z[a], r = std::hypot(ux, uz);
        for (const auto& [i, sign] : {std::pair{a, 1.0}, std::pair{b, -1.0}}) {
          s.vx[i] = sign * 200.0 * ux / r;
          s.vz[i] = sign * 200.0 * uz / r;
        }
        try {
          for (int k = 0; k < 400; k += static_cast<int>(calls)) {
            engine.advance(calls, false, hooks);
            done += calls;
          }
          FAIL() << "no error on " << threads << " threads";
        } catch (const OverlapExploded& e) {
          messages.push_back(e.what());
          pairs.push_back(e.a * g.size() + e.b);
        }
        if (threads == 2) serial_ends = engine.serial_step_ends();
      }
      ASSERT_EQ(messages.size(), 2u);
      EXPECT_EQ(messages[0], messages[1]) << "near x = " << near_x << ", calls of " << calls;
      EXPECT_EQ(pairs[0], pairs[1]);
      EXPECT_LT(serial_ends, 20u) << "the steps before must have ended on the slabs' threads";
    }
}

TEST(Threads, RenumberingTheGrainsInSpaceChangesOnlyTheOrderOfTheSums) {
  // A renumbering (DemSetup::reorder_interval) carries every grain, spring and wall spring along: against a run
  // that never renumbers, the grains (told apart by their radius, all different) differ only by the rounding of
  // sums taken in another order, for the steps after several renumberings. A lost contact or spring would
  // move a grain by a good part of an overlap (1e-6 m) in a few steps. And it is the same on any thread count.
  const ChuteConfig c = small_chute();
  DemEngine settle(chute_setup(c), chute_build(c).dem);
  settle.advance(20000);
  DemSetup plain = chute_setup(c), renumbered = plain;
  plain.reorder_interval = 0;
  renumbered.reorder_interval = 40;
  DemEngine a(plain, settle.state()), b(renumbered, settle.state());
  renumbered.threads = 2;
  renumbered.min_grains_per_thread = 1;
  DemEngine b2(renumbered, settle.state());
  const Grains& ga = a.state().grains;
  const Grains& gb = b.state().grains;
  bool reordered = false;
  for (int call = 0; call < 6; ++call) {
    a.advance(25);
    b.advance(25);
    b2.advance(25);
    ASSERT_TRUE(b.state() == b2.state()) << "two threads renumber as one does";
    std::vector<std::size_t> in_b(ga.size());
    std::vector<std::pair<double, std::size_t>> by_radius;
    for (std::size_t i = 0; i < gb.size(); ++i) by_radius.emplace_back(gb.radius[i], i);
    std::sort(by_radius.begin(), by_radius.end());
    double dx = 0.0, dv = 0.0;
    for (std::size_t i = 0; i < ga.size(); ++i) {
      const auto it = std::lower_bound(by_radius.begin(), by_radius.end(), std::make_pair(ga.radius[i], std::size_t{0}));
      ASSERT_TRUE(it != by_radius.end() && it->first == ga.radius[i]);
      const std::size_t j = it->second;
      reordered |= j != i;
      EXPECT_EQ(ga.fixed[i], gb.fixed[j]);
      if (ga.fixed[i]) {
        EXPECT_EQ(i, j) << "fixed grains keep their index";
      }
      dx = std::max({dx, std::abs(ga.x[i] - gb.x[j]), std::abs(ga.z[i] - gb.z[j])});
      dv = std::max({dv, std::abs(ga.vx[i] - gb.vx[j]), std::abs(ga.vz[i] - gb.vz[j])});
    }
    EXPECT_LT(dx, 1e-13) << "after call " << call;
    EXPECT_LT(dv, 1e-10) << "after call " << call;
  }
  EXPECT_TRUE(reordered) << "the run must renumber";
  EXPECT_EQ(b.state().step, a.state().step);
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
  // Independent reference (issue 21, item 5: this was the code's own formula and division): the binary
  // collision of two mean grains (m_eff = m/2 = 6.4141e-7 kg, kn = 1e4 N/m) integrated directly, in
  // Python (RK4, step 2e-10 s), as m_eff x'' = -kn x - c x' until the normal force kn x + c x' reaches
  // zero (no tension), with c = 2 zeta sqrt(kn m_eff) and zeta found by bisection to give e = 0.5:
  // zeta = 0.25527564, t_c = 2.1746203e-5 s, t_c/dt = 5.4365509 at dt = 4e-6 s.
  EXPECT_NEAR(res.collision_time / 2.1746203466e-5, 1.0, 1e-6);
  EXPECT_NEAR(res.collision_time_over_dt, 5.43655087, 1e-5);
  EXPECT_NEAR(damping_ratio_no_tension(0.5), 0.2552756364, 1e-7);
  EXPECT_GT(res.time_step_limit, 4e-6);
}

// Issue 21, item 4: statistics tests with power. Ensembles are drawn from tests/support/portable_normal.hpp,
// whose stream is the same with every standard library, so every threshold below is met or missed the same
// way everywhere; each threshold sits several of its own standard deviations from the correct value and from
// the wrong values the comments name.
using wallforce::test::PortableNormal;

// Six windows with a linear drift whose halves differ by `relative_step` of their level (and no noise).
std::vector<double> drifting_windows(double relative_step) {
  std::vector<double> w;
  for (int i = 0; i < 6; ++i) w.push_back(1.0 + relative_step * (i - 2.5) / 3.0);
  return w;
}

TEST(SteadyState, CriterionOnSyntheticSeries) {
  std::vector<double> w{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  EXPECT_EQ(steady_verdict(w, 0.02, 1e-9), SteadyVerdict::not_yet);  // steady growth
  w = {5.0, 5.0, 5.0, 5.0};
  EXPECT_EQ(steady_verdict(w, 0.02, 1e-9), SteadyVerdict::not_yet);  // too few windows
  w = {5.0, 1.0, 1e-12};
  EXPECT_EQ(steady_verdict(w, 0.02, 1e-9), SteadyVerdict::arrested);
  // The case: a 10 % drift over six windows (halves 6 % apart) is no steady state.
  EXPECT_EQ(steady_verdict(drifting_windows(0.06), 0.02, -1.0), SteadyVerdict::not_yet);
}

// The tolerance the chute and the wall runs use, at its edge: halves that differ by 1.5 tol (noise-free)
// are not steady, by 0.5 tol are. A tolerance doubled (or halved) in either default or in steady_verdict
// moves one of them across the edge.
TEST(SteadyState, TheDefaultTolerancesSeparateADriftFromASteadyState) {
  for (const double tol : {ChuteConfig{}.steady_tolerance, WallConfig{}.steady_tolerance}) {
    SCOPED_TRACE(tol);
    EXPECT_EQ(steady_verdict(drifting_windows(1.5 * tol), tol, -1.0), SteadyVerdict::not_yet);
    EXPECT_EQ(steady_verdict(drifting_windows(0.5 * tol), tol, -1.0), SteadyVerdict::steady);
  }
  EXPECT_EQ(ChuteConfig{}.steady_tolerance, 0.02);  // the values the edges above were set for
  EXPECT_EQ(WallConfig{}.steady_tolerance, 0.05);
}

// Rates over 2000 seeded series of six noisy windows (noise sd 1 % of the level), tolerance 0.02. The
// expected rates come from an independent Monte Carlo of the criterion (1e5 series, Python's generator):
// - stationary: steady in 98.7 % (the halves' difference, sd 0.0082, exceeds 0.02 in 1.4 %); required
//   >= 96 % (binomial sd over 2000: 0.25 %);
// - halves 0.04 apart: seen (not steady) in 89.2 %, required >= 85 % (sd 0.7 %); the drift also widens
//   the within-half variances, hence less than the noise-free edge. With the tolerance doubled only
//   45.5 % are seen.
TEST(SteadyState, RatesOfFalseAlarmsAndMissedDriftsOverAnEnsemble) {
  PortableNormal normal_deviate(20261217);
  const double tol = ChuteConfig{}.steady_tolerance, noise = 0.01;
  int steady_when_stationary = 0, drift_seen = 0;
  const int series = 2000;
  for (int k = 0; k < series; ++k) {
    std::vector<double> stationary, drifting = drifting_windows(0.04);
    for (int i = 0; i < 6; ++i) stationary.push_back(1.0 + noise * normal_deviate());
    for (double& x : drifting) x += noise * normal_deviate();
    steady_when_stationary += steady_verdict(stationary, tol, -1.0) == SteadyVerdict::steady;
    drift_seen += steady_verdict(drifting, tol, -1.0) == SteadyVerdict::not_yet;
  }
  EXPECT_GE(steady_when_stationary, 0.96 * series);
  EXPECT_GE(drift_seen, 0.85 * series);
}

// Ensemble of 400 series of 4000 independent normal samples (sd 1), 20 blocks each. The block SE of one
// series estimates 1/sqrt(4000) = 0.01581 with a relative scatter of 1/sqrt(2 * 19) = 16 %, so the ensemble
// mean of the SE is known to 16 % / sqrt(400) = 0.8 %; its expectation is c4(20) = 0.9869 times the true
// SE (the bias of a sample standard deviation). Accepting +-4 % (5 sigma) refuses an SE off by sqrt(2)
// (+41 %) or by 38 %. The coverage of mean +- t(0.975, 19) SE (t = 2.093) is 95 %, known to
// sqrt(0.95 0.05 / 400) = 1.1 %: accepted in [91 %, 99 %].
TEST(BlockAverage, StandardErrorAndCoverageOverAnEnsembleOfIndependentSeries) {
  PortableNormal normal_deviate(42);
  const std::size_t n = 4000, blocks = 20, members = 400;
  const double true_se = 1.0 / std::sqrt(static_cast<double>(n)), c4 = 0.9869;
  double se_sum = 0.0;
  int covered = 0;
  std::vector<double> v(n);
  for (std::size_t m = 0; m < members; ++m) {
    for (double& x : v) x = normal_deviate();
    const MeanWithError r = block_average(v, blocks);
    se_sum += r.standard_error;
    covered += std::abs(r.mean) <= 2.093 * r.standard_error;
  }
  EXPECT_NEAR(se_sum / members / (c4 * true_se), 1.0, 0.04);
  EXPECT_GE(covered, 0.91 * members);
  EXPECT_LE(covered, 0.99 * members);
}

// An AR(1) series x_k = rho x_{k-1} + sqrt(1 - rho^2) e_k (unit variance, correlation time
// (1 + rho)/(1 - rho) = 19 samples at rho = 0.9): the variance of the mean of n samples is
// (1 + rho)/(1 - rho)/n for n >> 19 (e.g. Priestley, Spectral Analysis and Time Series, 1981, Sec. 5.3),
// 4.36 times the naive 1/sqrt(n). Blocks of 1000 samples >> 19 see it: 200 members, the ensemble mean SE
// within +-6 % (finite-block bias ~ 19/1000 = 2 %, scatter 16 %/sqrt(200) = 1.1 %). An SE 4.5 times too
// small (the naive one) or sqrt(2) off is refused.
TEST(BlockAverage, StandardErrorOfACorrelatedSeriesIsTheTrueOne) {
  PortableNormal normal_deviate(7);
  const double rho = 0.9;
  const std::size_t n = 20000, blocks = 20, members = 200;
  const double true_se = std::sqrt((1.0 + rho) / (1.0 - rho) / static_cast<double>(n)), c4 = 0.9869;
  double se_sum = 0.0;
  std::vector<double> v(n);
  for (std::size_t m = 0; m < members; ++m) {
    double x = normal_deviate();
    for (double& y : v) y = x = rho * x + std::sqrt(1.0 - rho * rho) * normal_deviate();
    se_sum += block_average(v, blocks).standard_error;
  }
  EXPECT_NEAR(se_sum / members / (c4 * true_se), 1.0, 0.06);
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

TEST(DepthProfiles, ValueAtAHeightIsLinearBetweenCentresAndHeldBeyondThem) {
  const std::vector<double> z{0.5, 1.5, 2.5}, v{1.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(profile_at(z, v, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(profile_at(z, v, 2.25), 3.75);
  EXPECT_DOUBLE_EQ(profile_at(z, v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(profile_at(z, v, 9.0), 4.0);
  EXPECT_DOUBLE_EQ(profile_at({}, {}, 1.0), 0.0);
}
