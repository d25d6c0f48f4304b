// The wall scene in a tiny domain: the segment-wall contact geometry, grain removal keeping the contact
// history, and a short run (positive mean Fn, |Ft| small against Fn, mass balance to the grain, bitwise restart).
// Known answers for the wall force (issue 21, item 2): a grain held against the wall on an incline pushes
// with m g sin(theta), and the scene's Fn is the wall's own impulse over the averaging records.
#include <cmath>

#include <gtest/gtest.h>

#include <map>

#include "dem/contact_parameters.hpp"
#include "dem/dem_engine.hpp"
#include "dem/grain_exchange.hpp"
#include "dem/grain_shape.hpp"
#include "dem/segment_wall.hpp"
#include "dem/wall/inlet_absorption.hpp"
#include "dem/wall/wall_runner.hpp"
#include "tests/dem/tiny_wall_config.hpp"

using namespace wallforce::dem;

namespace {

WallConfig tiny_wall() { return test::tiny_wall_config(); }

// Runs `run` to its end step by step, keeping the wall's impulse at every step, and checks the scene's Fn:
// the mean over the averaging records the block average uses (blocks x records per block, the leftovers
// dropped) of each record's impulse over its interval, per unit width. With records equally spaced it is
// the wall's impulse over those records divided by their duration and the width.
WallResult finish_and_check_fn_against_the_walls_impulse(WallRunner& run, std::size_t blocks) {
  std::map<double, Eigen::Vector2d> impulse_at;
  while (!run.finished()) {
    run.run(1);
    impulse_at[run.channel()->time()] = run.channel()->state().segments.front().impulse;
  }
  const WallResult r = run.result();
  const std::vector<double>& t = r.series.time;
  std::size_t first = 0;
  while (first < t.size() && t[first] <= r.steady_time) ++first;
  const std::size_t used = (t.size() - first) / blocks * blocks;
  EXPECT_GE(first, 1u);
  EXPECT_GE(used, blocks);
  if (first < 1 || used < blocks) return r;
  const auto at = [&](double time) {
    const auto it = impulse_at.lower_bound(time - 1e-12);
    EXPECT_TRUE(it != impulse_at.end() && std::abs(it->first - time) < 1e-12) << time;
    return it == impulse_at.end() ? Eigen::Vector2d::Zero().eval() : it->second;
  };
  const double t0 = t[first - 1], t1 = t[first + used - 1];
  const double fn = (at(t1) - at(t0)).x() / (t1 - t0) / run.geometry().thickness;
  EXPECT_NEAR(r.normal_force.mean / fn, 1.0, 1e-9);
  return r;
}

}  // namespace

TEST(SegmentWall, FacesAndTopEnd) {
  SegmentWall w;
  w.bottom = Eigen::Vector2d(0.0, 0.0);
  w.top = Eigen::Vector2d(0.0, 1.0);
  const SegmentGeometry up = segment_contact(-0.4, 0.5, 0.5, w);
  EXPECT_EQ(up.face, SegmentFace::upstream);
  EXPECT_NEAR(up.overlap, 0.1, 1e-15);
  EXPECT_NEAR(up.nx, -1.0, 1e-15);
  const SegmentGeometry down = segment_contact(0.3, 0.5, 0.5, w);
  EXPECT_EQ(down.face, SegmentFace::downstream);
  EXPECT_NEAR(down.nx, 1.0, 1e-15);
  const SegmentGeometry tip = segment_contact(0.3, 1.4, 0.6, w);
  EXPECT_EQ(tip.face, SegmentFace::top);
  EXPECT_NEAR(tip.overlap, 0.1, 1e-12);
  EXPECT_NEAR(tip.nx, 0.6, 1e-12);
  EXPECT_NEAR(tip.nz, 0.8, 1e-12);
  EXPECT_LE(segment_contact(-0.6, 0.5, 0.5, w).overlap, 0.0);
}

// A grain at rest on a base inclined at theta, against the upstream face of a segment wall, all contacts
// frictionless (so the base cannot carry any of the load along the slope): statics gives the wall the
// weight's component along the slope, m g sin(theta) (Newton's second law with zero acceleration; the
// base carries m g cos(theta)). The dashpots bring the grain to rest within a few hundred t_c.
TEST(SegmentWall, AGrainHeldOnAnInclinePushesWithItsWeightAlongTheSlope) {
  const double theta = 30.0 * M_PI / 180.0, g = 9.81, d = 1e-3, r = 0.5 * d;
  ContactTargets targets;
  targets.friction = 0.0;
  targets.restitution = 0.3;
  DemSetup setup;
  setup.law = make_contact_law(targets);
  setup.time_step = 1e-6;
  setup.gravity = Eigen::Vector2d(g * std::sin(theta), -g * std::cos(theta));
  setup.length_x = 0.1;
  setup.skin = 0.2 * d;
  DemState state;
  const double m = grain_mass(d, 2450.0, GrainShape::sphere);
  const double x_wall = 0.05;
  state.grains.add(x_wall - r, r, r, m, grain_inertia(m, d, GrainShape::sphere), false);
  PlaneWall base;  // z = 0, facing up
  state.walls.push_back(base);
  SegmentWall wall;
  wall.bottom = Eigen::Vector2d(x_wall, 0.0);
  wall.top = Eigen::Vector2d(x_wall, 5.0 * d);
  state.segments.push_back(wall);
  DemEngine engine(setup, state);
  engine.advance(100000);  // 0.1 s, about 4000 collision times
  const SegmentWall& w = engine.state().segments.front();
  EXPECT_NEAR(w.force.x() / (m * g * std::sin(theta)), 1.0, 1e-6);
  EXPECT_NEAR(w.force.y(), 0.0, 1e-9 * m * g);
  EXPECT_NEAR(engine.state().walls.front().force.y() / (-m * g * std::cos(theta)), 1.0, 1e-6);
  // The impulse the scene reads is the time integral of that force.
  const Eigen::Vector2d before = w.impulse;
  engine.advance(10000);
  EXPECT_NEAR((engine.state().segments.front().impulse - before).x() / (10000 * 1e-6) / (m * g * std::sin(theta)), 1.0, 1e-6);
}

TEST(GrainExchange, RemovalKeepsSurvivingSprings) {
  WallConfig w = tiny_wall();
  ChuteCheckpoint cp = chute_build(w.control);
  DemEngine engine(chute_setup(w.control), cp.dem);
  engine.advance(20000);
  DemState s = engine.state();
  // Remember each touching pair's spring by grain identity (positions are unique).
  std::vector<std::uint8_t> keep(s.grains.size(), 1);
  for (std::size_t i = cp.base_grains; i < s.grains.size(); i += 7) keep[i] = 0;
  std::vector<std::tuple<double, double, double>> before;
  const NeighborList& nl = s.neighbors;
  for (std::size_t p = 0; p < nl.pair_count(); ++p)
    if (keep[nl.first[p]] && keep[nl.second[p]] && nl.spring[p] != 0.0)
      before.emplace_back(s.grains.x[nl.first[p]], s.grains.x[nl.second[p]], nl.spring[p]);
  ASSERT_GT(before.size(), 10u);
  const std::size_t removed = grains_remove(s, keep);
  EXPECT_GT(removed, 0u);
  DemEngine after(chute_setup(w.control), s);  // rebuilds the list, carrying springs
  const NeighborList& n2 = after.state().neighbors;
  std::size_t found = 0;
  for (const auto& [xa, xb, spring] : before)
    for (std::size_t p = 0; p < n2.pair_count(); ++p)
      if (after.state().grains.x[n2.first[p]] == xa && after.state().grains.x[n2.second[p]] == xb) {
        EXPECT_EQ(n2.spring[p], spring);
        ++found;
      }
  EXPECT_EQ(found, before.size());
}

// The inlet's absorption of grains the feed's ghosts press into (dem/wall/inlet_absorption.hpp): a free grain
// a ghost overlaps beyond the limit is marked, and nothing else -- not a free grain touching a ghost within
// it, not one pressed as deep by a base grain (the bed's contacts are the flow's own), not one already marked,
// not a ghost. Radii 0.5 mm, so the overlaps are exact fractions of r_a + r_b = 1 mm.
TEST(WallInlet, OnlyAFreeGrainAGhostPressesBeyondTheLimitIsAbsorbed) {
  Grains g;
  const double r = 0.5e-3, m = 1e-6;
  g.add(0.0, 0.0, r, m, 1.0, true);            // 0: base
  g.add(0.01, 0.0, r, m, 1.0, true);           // 1: ghost
  g.add(0.02, 0.0, r, m, 1.0, true);           // 2: ghost
  g.add(0.03, 0.0, r, m, 1.0, true);           // 3: ghost
  g.add(0.01 + 0.94e-3, 0.0, r, m, 1.0, false);  // 4: 0.06 into ghost 1: marked
  g.add(0.02, 0.96e-3, r, m, 1.0, false);        // 5: 0.04 into ghost 2: within the limit
  g.add(0.0, 0.90e-3, r, m, 1.0, false);         // 6: 0.10 into the base only
  g.add(0.03 - 0.90e-3, 0.0, r, m, 1.0, false);  // 7: 0.10 into ghost 3, already marked
  NeighborList list;
  neighbor_list_build(list, g, 1.0, 0.3e-3, 0);
  std::vector<std::uint8_t> keep(g.size(), 1);
  keep[7] = 0;
  EXPECT_EQ(mark_pressed_by_ghosts(g, list, 1, 4, 0.05, keep), 1u);
  EXPECT_EQ(keep, (std::vector<std::uint8_t>{1, 1, 1, 1, 0, 1, 1, 0}));
  // A stricter limit takes the shallower grain too; no list yet marks nothing.
  EXPECT_EQ(mark_pressed_by_ghosts(g, list, 1, 4, 0.03, keep), 1u);
  EXPECT_EQ(keep[5], 0);
  std::vector<std::uint8_t> all(g.size(), 1);
  EXPECT_EQ(mark_pressed_by_ghosts(g, NeighborList{}, 1, 4, 0.01, all), 0u);
}

// A jammed inlet is told by the stream of grains the ghosts press into, before any overlap stops the run: at
// 20 deg a wall 14 d high (the cell is 6 d deep) 5 d from the inlet holds the flow back into the feed, whose
// ghosts keep coming at the cell's speed; without the stop, 3 % of the grains in were absorbed over 1.5 s
// (and a wall 20 d high at 22 deg ended in an overlap of 0.73 (r_a + r_b) at 0.75 s). The run ends as an inlet
// jam by the absorbed fraction (the message says so), the absorbed grains counted in the grains out.
TEST(WallInlet, AFlowHeldBackToTheInletIsAnInletJamByTheGrainsAbsorbed) {
  WallConfig w = tiny_wall();
  w.control.slope_deg = 20.0;
  w.wall_height_over_d = 14.0;
  w.upstream_min_over_d = 5.0;
  w.upstream_max_over_d = 5.0;
  w.max_transient = 2.0;
  w.averaging_time = 2.0;  // the pile keeps growing after any steady test
  WallRunner run(w);
  std::string what;
  try {
    run.run();
  } catch (const InletJam& e) {
    what = e.what();
  }
  ASSERT_FALSE(what.empty()) << "the held-back flow never jammed the inlet";
  EXPECT_NE(what.find("absorbed"), std::string::npos) << what;
  const WallProgress p = run.checkpoint().progress;
  EXPECT_GE(p.grains_absorbed, 20u);
  EXPECT_GT(static_cast<double>(p.grains_absorbed), w.inlet_absorbed_max_fraction * static_cast<double>(p.grains_in));
  EXPECT_LE(p.grains_absorbed, p.grains_out);
}

// The wall scene's momentum balance, as the chute's ChuteMomentum (issue 21, item 2): over any step in
// which no grain enters or leaves, the free grains' momentum changes by their weight minus the impulse they
// give the fixed grains (the bed and the inflow's ghosts) and the wall. Velocity Verlet kicks each grain
// by the trapezoid of its force at the step's ends, the very rule the engine integrates those impulses
// with, so the balance holds to round-off; a step with an exchange is told by its changed grain counts.
TEST(WallScene, FreeGrainsMomentumIsWeightMinusTheImpulseOnBedGhostsAndWall) {
  const WallConfig w = tiny_wall();
  WallRunner run(w);
  while (run.phase() == WallPhase::control) run.run(1000);
  run.run(5000);  // the channel flow against the wall
  const double theta = w.control.slope_deg * M_PI / 180.0;
  const Eigen::Vector2d g(w.control.gravity * std::sin(theta), -w.control.gravity * std::cos(theta));
  struct Tally {
    std::size_t grains = 0, fixed = 0;
    double mass = 0.0;
    Eigen::Vector2d momentum = Eigen::Vector2d::Zero(), on_fixed, on_wall;
    double time = 0.0;
  };
  const auto tally = [&] {
    const DemState& s = run.channel()->state();
    Tally t;
    t.grains = s.grains.size();
    for (std::size_t i = 0; i < s.grains.size(); ++i) {
      if (s.grains.fixed[i]) { ++t.fixed; continue; }
      t.mass += s.grains.mass[i];
      t.momentum += s.grains.mass[i] * Eigen::Vector2d(s.grains.vx[i], s.grains.vz[i]);
    }
    t.on_fixed = s.fixed_impulse;
    t.on_wall = s.segments.front().impulse;
    t.time = run.channel()->time();
    return t;
  };
  Tally before = tally();
  int balanced = 0, checked = 0, with_wall_contact = 0;
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    run.run(1);
    const Tally after = tally();
    if (after.grains == before.grains && after.fixed == before.fixed) {
      const double dt = after.time - before.time;
      const Eigen::Vector2d expected = before.mass * g * dt - (after.on_fixed - before.on_fixed) - (after.on_wall - before.on_wall);
      const double residual = (after.momentum - before.momentum - expected).norm() / (before.mass * g.norm() * dt);
      worst = std::max(worst, residual);
      balanced += residual < 1e-6;
      ++checked;
      with_wall_contact += (after.on_wall - before.on_wall).norm() > 0.0;
    }
    before = after;
  }
  EXPECT_GT(checked, 2500);
  EXPECT_GT(with_wall_contact, checked / 2) << "the wall must be loaded for the balance to test it";
  // Every step without an exchange balances (an exchange that keeps both counts, one grain in and one out
  // in the same step, is the only exception the count test misses: at most a few).
  EXPECT_GE(balanced, checked - 5) << "worst residual " << worst << " of the weight's impulse";
}

TEST(WallScene, TinyRunForceMassBalanceAndBitwiseRestart) {
  const WallConfig w = tiny_wall();
  WallRunner full(w);
  while (full.phase() == WallPhase::control) full.run(1000);
  // Split the wall phase: checkpoint after some steps, resume in a fresh runner, compare with the full run.
  full.run(20000);
  WallRunner resumed(full.checkpoint());
  full.run(10000);
  resumed.run(10000);
  EXPECT_TRUE(full.checkpoint().channel == resumed.checkpoint().channel);
  EXPECT_TRUE(full.checkpoint().inflow == resumed.checkpoint().inflow);
  EXPECT_TRUE(full.checkpoint().progress == resumed.checkpoint().progress);
  const WallResult r = finish_and_check_fn_against_the_walls_impulse(full, w.blocks);
  EXPECT_GT(r.grains_in, 0u);
  EXPECT_GT(r.grains_out, 0u);
  EXPECT_EQ(r.initial_grains + r.grains_in, r.grains_out + r.grains_held);
  EXPECT_GT(r.normal_force.mean, 0.0);
  // Ft ~ 0 in the paper; in this tiny, short run we ask only that it be small against Fn.
  EXPECT_LT(std::abs(r.tangential_force.mean), 0.3 * r.normal_force.mean);
  EXPECT_GT(r.incoming.h1, 3e-3);
  EXPECT_GT(r.incoming.u1, 0.0);
}

// The neighbour skin is speed only: every touching pair is listed whatever the skin, pairs act in the list's
// order (by first grain, then second), and a wall visits only the grains that can reach it before the next
// build. So a run gives the same grains, walls and result for any skin, here through both phases of the cell
// feed (the segment wall) and the reservoir's control phase (the back wall and the gate).
TEST(WallScene, AnySkinGivesTheSameRunBitwise) {
  auto same_run = [](const WallRunner& a, const WallRunner& b) {
    const WallCheckpoint ca = a.checkpoint(), cb = b.checkpoint();
    const Grains &ga = ca.channel.grains, &gb = cb.channel.grains;
    EXPECT_TRUE(ga.x == gb.x && ga.z == gb.z && ga.vx == gb.vx && ga.vz == gb.vz && ga.omega == gb.omega);
    EXPECT_TRUE(ga.fx == gb.fx && ga.fz == gb.fz && ga.torque == gb.torque);
    ASSERT_EQ(ca.channel.walls.size(), cb.channel.walls.size());
    for (std::size_t k = 0; k < ca.channel.walls.size(); ++k)
      EXPECT_TRUE(ca.channel.walls[k].spring == cb.channel.walls[k].spring && ca.channel.walls[k].impulse == cb.channel.walls[k].impulse);
    ASSERT_EQ(ca.channel.segments.size(), cb.channel.segments.size());
    for (std::size_t k = 0; k < ca.channel.segments.size(); ++k)
      EXPECT_TRUE(ca.channel.segments[k].spring == cb.channel.segments[k].spring &&
                  ca.channel.segments[k].impulse == cb.channel.segments[k].impulse);
    EXPECT_TRUE(ca.progress == cb.progress);
  };
  WallConfig thin = tiny_wall(), thick = tiny_wall();
  thin.control.skin_over_d = 0.1;
  thick.control.skin_over_d = 0.8;
  WallRunner a(thin), b(thick);
  while (a.phase() != WallPhase::finished) a.run(5000);
  while (b.phase() != WallPhase::finished) b.run(5000);
  EXPECT_GT(a.channel()->state().neighbors.builds, b.channel()->state().neighbors.builds);
  same_run(a, b);
  EXPECT_EQ(a.result().normal_force.mean, b.result().normal_force.mean);
  WallConfig fed_thin = test::tiny_reservoir_config(), fed_thick = fed_thin;
  fed_thin.control.skin_over_d = 0.1;
  fed_thick.control.skin_over_d = 0.8;
  WallRunner c(fed_thin), e(fed_thick);
  c.run(30000);
  e.run(30000);
  same_run(c, e);
}

namespace {

WallConfig tiny_reservoir() { return test::tiny_reservoir_config(); }

std::size_t reservoir_count(const WallRunner& run) {
  const Grains& g = run.channel()->state().grains;
  std::size_t n = 0;
  for (std::size_t i = run.geometry().base_grains; i < g.size(); ++i) n += g.x[i] < run.geometry().x_gate ? 1 : 0;
  return n;
}

}  // namespace

TEST(WallScene, ReservoirFeedKeepsItsFillMeasuresS1ThenRunsTheWall) {
  const WallConfig w = tiny_reservoir();
  WallRunner full(w);
  const WallGeometry& g = full.geometry();
  const double d = w.control.material.diameter;
  EXPECT_NEAR(g.x_gate - g.x0, 20.0 * d, 1e-12);
  EXPECT_NEAR(g.x_wall - g.x_gate, 100.0 * d, 1e-12);
  EXPECT_NEAR(g.x_end - g.x_gate, 160.0 * d, 1e-12);
  EXPECT_EQ(g.ghost_grains, 0u);
  const std::size_t target = g.reservoir_target;
  const std::size_t row = reservoir_lattice(w, g).columns;  // sites of a lattice row
  // Once the initial loose lattice has collapsed, the refill keeps the reservoir's count steady within two
  // lattice rows (a kept level, not a count: the settled fill holds fewer grains than the initial lattice).
  std::size_t lowest = target, highest = 0;
  full.run(50000);  // 0.2 s
  while (full.phase() == WallPhase::control) {
    full.run(2500);
    lowest = std::min(lowest, reservoir_count(full));
    highest = std::max(highest, reservoir_count(full));
  }
  std::printf("reservoir: initial %zu, kept in [%zu, %zu]\n", target, lowest, highest);
  EXPECT_LE(highest - lowest, 2 * row);
  EXPECT_GE(lowest, target / 2);
  const WallResult c = full.result();
  std::printf("S1 after %.2f s: h1 = %.2f d, u1 = %.3f m/s, phi1 = %.3f, I = %.2f; in %llu out %llu\n",
              full.channel()->time(), c.incoming.h1 / d, c.incoming.u1, c.incoming.phi1, c.incoming.inertial_number,
              static_cast<unsigned long long>(c.grains_in), static_cast<unsigned long long>(c.grains_out));
  EXPECT_GT(c.incoming.h1, 1.0 * d);
  EXPECT_GT(c.incoming.u1, 0.0);
  EXPECT_NEAR(c.wall_height, c.incoming.h1, 1e-15);  // H = h1 by default
  EXPECT_GT(c.grains_in, 0u);
  // Bitwise restart in the wall phase (the generator of the dropped grains is part of the state).
  full.run(5000);
  WallRunner resumed(full.checkpoint());
  full.run(5000);
  resumed.run(5000);
  EXPECT_TRUE(full.checkpoint().channel == resumed.checkpoint().channel);
  EXPECT_TRUE(full.checkpoint().progress == resumed.checkpoint().progress);
  const WallResult r = finish_and_check_fn_against_the_walls_impulse(full, w.blocks);
  EXPECT_EQ(r.initial_grains + r.grains_in, r.grains_out + r.grains_held);
  EXPECT_GT(r.normal_force.mean, 0.0);
  EXPECT_NEAR(r.channel_upstream, 100.0 * d, 1e-12);
  // The wall-free surface of the control phase, on the wall phase's columns: at the wall's place (the
  // section's 10 d window) it is the control h1 as the section measured it from the same frames (a surface
  // of the averaged fields against the average of each frame's depth: within half a grain).
  ASSERT_EQ(r.wall_free_surface.size(), r.grid_surface.size());
  const std::size_t nx_up = static_cast<std::size_t>(std::llround((g.x_wall - r.grid.x.min) / r.grid.x.width));
  const auto half = static_cast<std::size_t>(std::llround(5.0 * d / r.grid.x.width));
  double at_wall = 0.0;
  for (std::size_t ix = nx_up - half; ix < nx_up + half; ++ix) at_wall += r.wall_free_surface[ix];
  at_wall /= static_cast<double>(2 * half);
  std::printf("wall-free surface at the wall's place %.2f d, control h1 %.2f d\n", at_wall / d, r.incoming.h1 / d);
  EXPECT_NEAR(at_wall, r.incoming.h1, 0.5 * d);
}

// The gate opened almost to the fill's height at a steep slope: the outflow is faster than rows dropped one at a
// time above the highest grain could follow. Measured with that former rule: 493-527 grains in over 0.5 s at
// any aperture of 8-13 d, and here the count fell from 267 to 143 over 0.1-0.5 s; with the kept fill's sites
// refilled, 902 in and the count within [207, 220]. So the check: the count stays within two lattice rows
// over 0.1-0.5 s, and the inflow follows the outflow.
TEST(WallScene, ReservoirStaysFilledWhenItsApertureIsWide) {
  WallConfig w = tiny_reservoir();
  w.control.slope_deg = 32.0;
  w.reservoir.aperture_over_d = 13.0;
  WallRunner run(w);
  const std::size_t row = reservoir_lattice(w, run.geometry()).columns;
  run.run(25000);  // 0.1 s: the loose initial lattice has collapsed
  std::size_t lowest = run.geometry().reservoir_target, highest = 0;
  for (int k = 0; k < 20 && run.phase() == WallPhase::control; ++k) {
    run.run(5000);
    lowest = std::min(lowest, reservoir_count(run));
    highest = std::max(highest, reservoir_count(run));
  }
  const WallResult r = run.result();
  std::printf("reservoir: count in [%zu, %zu] over 0.1-0.5 s, grains in %llu, out %llu\n", lowest, highest,
              static_cast<unsigned long long>(r.grains_in), static_cast<unsigned long long>(r.grains_out));
  EXPECT_EQ(run.phase(), WallPhase::control);
  EXPECT_LE(highest - lowest, 2 * row);
  EXPECT_GE(r.grains_in, r.grains_out);
}

TEST(WallScene, ReservoirFeedResumesBitwiseInItsControlPhase) {
  const WallConfig w = tiny_reservoir();
  WallRunner full(w);
  full.run(30000);
  ASSERT_EQ(full.phase(), WallPhase::control);
  ASSERT_FALSE(full.control_in_cell());
  WallRunner resumed(full.checkpoint());
  full.run(20000);
  resumed.run(20000);
  EXPECT_TRUE(full.checkpoint().channel == resumed.checkpoint().channel);
  EXPECT_TRUE(full.checkpoint().progress == resumed.checkpoint().progress);
}

TEST(WallScene, ReservoirFeedTakesStepsUpToTheNextEventAsOneAtATime) {
  // Without a periodic inflow the channel advances to the next sample, force or exchange step in one call;
  // one step per call (run(1)) must give the same state, bitwise, in the control phase and in the wall phase.
  const WallConfig w = tiny_reservoir();
  WallRunner batched(w), one_by_one(w);
  auto compare = [&](std::uint64_t steps, const char* phase) {
    batched.run(steps);
    for (std::uint64_t k = 0; k < steps; ++k) one_by_one.run(1);
    EXPECT_TRUE(batched.checkpoint().channel == one_by_one.checkpoint().channel) << phase;
    EXPECT_TRUE(batched.checkpoint().progress == one_by_one.checkpoint().progress) << phase;
  };
  batched.run(30000);
  one_by_one.run(30000);
  compare(7000, "control phase");
  while (batched.phase() == WallPhase::control) {
    batched.run(2500);
    one_by_one.run(2500);
  }
  compare(3000, "wall phase");
}

TEST(WallScene, ReservoirFeedOnTwoThreadsGivesTheOneThreadState) {
  // The reservoir's back wall and gate are segment walls: the threaded engine's wall path (its forces after
  // every block's pair sums, in the serial order) must keep the one-thread state bitwise.
  WallConfig w = tiny_reservoir();
  WallRunner one(w);
  w.control.threads = 2;
  w.control.min_grains_per_thread = 1;  // the tiny scene on a team
  WallRunner two(w);
  one.run(20000);
  two.run(20000);
  ASSERT_EQ(one.phase(), WallPhase::control);
  EXPECT_TRUE(one.checkpoint().channel == two.checkpoint().channel);
  EXPECT_TRUE(one.checkpoint().progress == two.checkpoint().progress);
}

TEST(WallScene, PeriodicCellFeedOnTwoThreadsGivesTheOneThreadStateInAnyBatching) {
  // On several threads the cell steps one step ahead of the channel, concurrently with it (a side task of the
  // channel's engine), and the channel's grains change at every exchange (DemEngine::grains_changed()).
  // The states must be the one-thread run's, bitwise, whether the wall phase is taken in odd batches or one
  // step per call (a batch then ends, with cell and channel at the same step, mid-way between exchanges).
  WallConfig w = tiny_wall();
  WallRunner one(w);
  w.control.threads = 2;
  w.control.min_grains_per_thread = 1;  // the tiny scene on a team
  WallRunner two(w), two_by_one(w);
  for (WallRunner* r : {&one, &two, &two_by_one})
    while (r->phase() == WallPhase::control) r->run(1000);
  for (std::uint64_t steps : {1u, 37u, 4000u, 123u}) {
    one.run(steps);
    two.run(steps);
    for (std::uint64_t k = 0; k < steps; ++k) two_by_one.run(1);
    for (const WallRunner* r : {&two, &two_by_one}) {
      EXPECT_TRUE(one.checkpoint().channel == r->checkpoint().channel) << steps;
      EXPECT_TRUE(one.checkpoint().inflow == r->checkpoint().inflow) << steps;
      EXPECT_TRUE(one.checkpoint().progress == r->checkpoint().progress) << steps;
    }
  }
  EXPECT_GT(one.checkpoint().progress.grains_in, 0u);
  EXPECT_EQ(two.channel()->setup().threads, 2);
  EXPECT_EQ(two.channel()->work_shares().size(), 2u);  // the channel stepped on slabs
}

TEST(WallScene, ReservoirFeedRejectsAnApertureAboveItsFill) {
  WallConfig w = tiny_reservoir();
  w.reservoir.aperture_over_d = 20.0;
  try {
    wall_validate(w);
    FAIL() << "accepted an aperture above the fill";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wall_reservoir.fill_over_d"), std::string::npos) << e.what();
  }
}
