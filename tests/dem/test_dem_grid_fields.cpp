// The coarse-grained x-z fields (dem/grid_fields.hpp) and the measured momentum budget of the wall scene
// (dem/wall/momentum_budget.hpp, issue 15): line splitting with a hand-worked answer; the budget of one sampled
// instant against the engine's own force on the control volume's grains (Newton's third law makes every
// internal force cancel, so the terms must add up to round-off); a plug flow's flux, k and beta; the influence
// zone of an exponentially relaxing surface; the flow and the load-weighted friction of known sums; and a tiny
// wall run whose budget closes within its confidence interval.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "dem/grid_fields.hpp"
#include "dem/wall/momentum_budget.hpp"
#include "dem/wall/wall_measures.hpp"
#include "dem/wall/wall_runner.hpp"
#include "tests/dem/tiny_wall_config.hpp"

using namespace wallforce::dem;

namespace {

// The shared tiny scene with a longer channel (30 d: S1 lines from 12 d to the wall) and 0.2 s averaged.
WallConfig tiny_wall() {
  WallConfig w = test::tiny_wall_config();
  w.upstream_min_over_d = w.upstream_max_over_d = 30.0;
  w.averaging_time = 0.2;
  return w;
}

}  // namespace

TEST(GridFields, LineSplittingGivesEachCellItsShareOfTheBranch) {
  // Unit cells from -0.5; the branch (0.2, 0.2) -> (1.8, 0.5) crosses x = 0.5 at t = 0.3/1.6 and x = 1.5 at
  // t = 1.3/1.6, and ends on the line z = 0.5 (no cut there): shares 0.1875, 0.625, 0.1875 in row 0.
  const Bins b{-0.5, 1.0, 4};
  std::vector<double> share(16, 0.0);
  coarse_graining::for_cells_of_segment(b, b, 0.2, 0.2, 1.6, 0.3,
                                        [&](std::size_t ix, std::size_t iz, double w) { share[iz * 4 + ix] += w; });
  EXPECT_NEAR(share[0], 0.1875, 1e-15);
  EXPECT_NEAR(share[1], 0.625, 1e-15);
  EXPECT_NEAR(share[2], 0.1875, 1e-15);
  // Across a corner: (0.2, 0.2) -> (0.8, 0.8) cuts x = 0.5 and z = 0.5 at the same t = 0.5.
  std::vector<double> diag(16, 0.0);
  coarse_graining::for_cells_of_segment(b, b, 0.2, 0.2, 0.6, 0.6,
                                        [&](std::size_t ix, std::size_t iz, double w) { diag[iz * 4 + ix] += w; });
  EXPECT_NEAR(diag[0], 0.5, 1e-15);
  EXPECT_NEAR(diag[1 * 4 + 1], 0.5, 1e-15);
  // Leftward and off the grid: (-0.3, 0.1) -> (-0.7, 0.1) keeps only the half inside.
  double inside = 0.0;
  coarse_graining::for_cells_of_segment(b, b, -0.3, 0.1, -0.4, 0.0, [&](std::size_t, std::size_t, double w) { inside += w; });
  EXPECT_NEAR(inside, 0.5, 1e-15);
}

TEST(MomentumBudget, OneSampleIsTheEnginesForceOnTheControlVolume) {
  const WallConfig w = tiny_wall();
  WallRunner run(w);
  while (run.phase() == WallPhase::control) run.run(1000);
  run.run(20000);  // the flow against the wall
  ASSERT_NE(run.phase(), WallPhase::control);
  // A copy of the channel's engine evaluates every force of the current state afresh: the grains' and the
  // wall's forces of the last step were taken at the mid-step velocities, unless an exchange re-evaluated them,
  // and the pairs' would be taken at the step's end (the dashpots differ), so the copy takes all of them.
  DemState current = run.channel()->state();
  current.forces_current = false;
  const DemEngine engine(run.channel()->setup(), current);
  const DemState& s = engine.state();
  const Grains& g = s.grains;
  const WallGeometry& geo = run.geometry();
  const double d = w.control.material.diameter, cell = d;
  const auto nx_up = static_cast<std::size_t>(std::floor((geo.x_wall - geo.x_inlet) / cell));
  FieldGrid grid;
  grid.x = {geo.x_wall - static_cast<double>(nx_up) * cell, cell, nx_up + 5};
  grid.z = {0.0, cell, 40};
  grid.thickness = geo.thickness;
  GridFieldSums sums;
  const std::size_t first_free = geo.base_grains + geo.ghost_grains;
  grid_accumulate(sums, grid, g, geo.base_grains, first_free, s.neighbors, engine.pair_forces(), engine.time());
  double wall_on_grains = 0.0;
  for (const SegmentContactRecord& c : s.segments.front().contacts)
    if (g.x[c.grain] < geo.x_wall) wall_on_grains += c.force_x;
  sums.wall_fx = wall_on_grains;
  const double theta = w.control.slope_deg * M_PI / 180.0;
  // Every S1 from 12 d downstream of the inlet (no ghost reaches it) to the wall.
  std::size_t stressed = 0;
  for (std::size_t line_in = 12; line_in < nx_up; ++line_in) {
    const double x_in = grid.x.lower(line_in);
    double force_x = 0.0, mass = 0.0;
    for (std::size_t i = first_free; i < g.size(); ++i) {
      if (g.x[i] < x_in || g.x[i] >= geo.x_wall) continue;
      ASSERT_LT(g.z[i] + g.radius[i], 40 * cell) << "a grain above the grid";
      force_x += g.fx[i];
      mass += g.mass[i];
    }
    const MomentumBudget b = momentum_budget(sums, grid, line_in, nx_up, geo.z_base + geo.wall_height,
                                             w.control.gravity, theta);
    ASSERT_GT(b.wall_force_sampled, 0.0) << "the wall must be loaded for the balance to test it";
    stressed += b.stress_in != 0.0;
    // Everything the control volume's grains feel, from the budget's terms: across S1 and S2, the base's,
    // gravity's and the wall's; the pairs inside cancel. The engine's sum of the same forces (per unit width).
    const double terms = b.stress_in - b.stress_out + b.weight + b.basal_shear_sampled - b.wall_force_sampled;
    EXPECT_NEAR(terms, force_x / grid.thickness, 1e-9 * b.weight) << "S1 on line " << line_in;
    // The weight is the members' own, whatever the rows' area split.
    EXPECT_NEAR(b.mass, mass / grid.thickness, 1e-12 * b.mass);
  }
  EXPECT_GT(stressed, (nx_up - 12) / 2) << "most lines must carry contacts for the balance to test them";
}

TEST(MomentumBudget, PlugFlowFluxKAndBeta) {
  // Four unit columns of three rows, thickness 2, one sample: every cell holds mass m moving at u, contact
  // sums fr_xx = 2 fr_zz (k = 2), a line force F across every line, base force -B per column, no wall.
  FieldGrid grid{{0.0, 1.0, 4}, {0.0, 1.0, 3}, 2.0};
  GridFieldSums s;
  s.resize(grid);
  s.samples = 1;
  const double m = 3.0, u = 0.5, F = 7.0, B = 0.25, gravity = 9.81, theta = 0.3;
  for (std::size_t k = 0; k < grid.cells(); ++k) {
    s.mass[k] = m, s.mom_x[k] = m * u, s.mvv_xx[k] = m * u * u;
    s.fr_xx[k] = 2.0, s.fr_zz[k] = 1.0;
  }
  for (std::size_t j = 0; j <= 4; ++j) s.line_fx[j] = F;  // row 0 of each line
  for (double& f : s.base_fx) f = -B;
  const MomentumBudget b = momentum_budget(s, grid, 1, 3, 1.0, gravity, theta);
  // Flux through a line: 3 rows of m u^2 per unit length (1) and width (2).
  EXPECT_NEAR(b.flux_in, 3.0 * m * u * u / 2.0, 1e-14);
  EXPECT_NEAR(b.stress_in, F / 2.0, 1e-14);
  // Above z_top = 1: rows 1 and 2.
  EXPECT_NEAR(b.flux_out, 2.0 * m * u * u / 2.0, 1e-14);
  EXPECT_NEAR(b.mass, 6.0 * m / 2.0, 1e-14);
  EXPECT_NEAR(b.basal_shear, -2.0 * B / 2.0, 1e-14);
  EXPECT_NEAR(b.k_in, 2.0, 1e-14);
  EXPECT_NEAR(b.beta_in, 1.0, 1e-14);
  EXPECT_NEAR(b.wall_force, b.flux_in - b.flux_out + b.weight + b.basal_shear, 1e-12);
  EXPECT_NEAR(b.weight, b.mass * gravity * std::sin(theta), 1e-12);
  // A shear flow: half the rows at 2u, half at 0 in a column pair: beta = <u^2> / u_bar^2 = 2 for equal masses.
  GridFieldSums shear = s;
  for (std::size_t ix = 0; ix < 4; ++ix) {
    shear.mom_x[ix] = 0.0, shear.mvv_xx[ix] = 0.0;                      // row 0 at rest
    shear.mom_x[4 + ix] = 2 * m * u, shear.mvv_xx[4 + ix] = 4 * m * u * u;  // row 1 at 2u
    shear.mom_x[8 + ix] = m * u, shear.mvv_xx[8 + ix] = m * u * u;          // row 2 at u
  }
  const MomentumBudget c = momentum_budget(shear, grid, 1, 3, 1.0, gravity, theta);
  EXPECT_NEAR(c.beta_in, (0.0 + 4.0 + 1.0) * 3.0 / 9.0, 1e-14);  // sum m v^2 * sum m / (sum m v)^2
}

TEST(MomentumBudget, AveragedOverLinesIsTheMeanOfTheirBudgetsAndTheBedRecordsGiveTheBasalTerm) {
  FieldGrid grid{{0.0, 1.0, 4}, {0.0, 1.0, 3}, 2.0};
  GridFieldSums s;
  s.resize(grid);
  s.samples = 2;
  for (std::size_t k = 0; k < grid.cells(); ++k) s.mass[k] = 1.0 + 0.1 * k, s.mom_x[k] = 0.5, s.mvv_xx[k] = 0.3 + 0.01 * k;
  for (std::size_t j = 0; j <= 4; ++j) s.line_fx[j] = 1.0 + j;
  // Base grains (fixed, first) with known forces on them: the base's force on the flow is minus those.
  Grains g;
  g.add(0.5, 0.0, 0.5, 1.0, 1.0, true);
  g.add(1.5, 0.0, 0.5, 1.0, 1.0, true);
  g.add(1.7, 0.0, 0.5, 1.0, 1.0, true);
  g.fx = {0.2, 0.3, 0.4};
  g.fz = {-1.0, -2.0, -3.0};
  grid_add_bed_forces(s, grid, g, 3);
  grid_add_bed_forces(s, grid, g, 3);
  EXPECT_EQ(s.bed_records, 2u);
  EXPECT_DOUBLE_EQ(s.bed_fx[1], -2 * 0.7);
  EXPECT_DOUBLE_EQ(s.bed_fz[0], 2 * 1.0);
  const MomentumBudget one = momentum_budget(s, grid, 1, 3, 1.0, 9.81, 0.3);
  EXPECT_DOUBLE_EQ(one.basal_shear, -0.7 / 2.0);  // per record, per unit width (2)
  EXPECT_DOUBLE_EQ(one.bed_normal_load, 5.0 / 2.0);
  const MomentumBudget a = momentum_budget(s, grid, 0, 3, 1.0, 9.81, 0.3), b = momentum_budget(s, grid, 1, 3, 1.0, 9.81, 0.3),
                       c = momentum_budget(s, grid, 2, 3, 1.0, 9.81, 0.3);
  const MomentumBudget m = momentum_budget_over_lines(s, grid, 0, 2, 3, 1.0, 9.81, 0.3);
  EXPECT_NEAR(m.wall_force, (a.wall_force + b.wall_force + c.wall_force) / 3.0, 1e-14);
  EXPECT_NEAR(m.stress_in, (a.stress_in + b.stress_in + c.stress_in) / 3.0, 1e-14);
  EXPECT_NEAR(m.mass, (a.mass + b.mass + c.mass) / 3.0, 1e-14);
  EXPECT_NEAR(m.k_in, (a.k_in + b.k_in + c.k_in) / 3.0, 1e-14);
}

TEST(WallMeasures, InfluenceZoneOfAnExponentiallyRelaxingSurface) {
  // h(x) = h1 (1 + a exp(x / lambda)) upstream of the wall (x < 0): back within 2 % at x* = lambda ln(0.02 / a).
  const double cell = 1e-3, h1 = 0.012, a = 0.6, lambda = 30.0 * cell;
  const std::size_t nx_up = 300;
  std::vector<double> surface(nx_up + 5, 0.0);
  for (std::size_t ix = 0; ix < nx_up; ++ix) {
    const double x = (static_cast<double>(ix) - static_cast<double>(nx_up) + 0.5) * cell;
    surface[ix] = h1 * (1.0 + a * std::exp(x / lambda));
  }
  const InfluenceZone z = measure_influence_zone(surface, nx_up, cell, h1, 5, 10);
  const double expected = -lambda * std::log(0.02 / a);
  // The 9-column mean of an exponential is 1.003 times its centre value (lambda = 30 cells): well within a cell.
  EXPECT_NEAR(z.length, expected, 1.0 * cell);
  EXPECT_FALSE(z.inlet_reached);
  EXPECT_EQ(z.line_in, nx_up - static_cast<std::size_t>(std::llround(z.length / cell)) - 5);
  // A channel too short for it: the influence reaches the inlet and S1 stays 10 columns in.
  const std::vector<double> short_surface(surface.begin() + 240, surface.end());
  const InfluenceZone s = measure_influence_zone(short_surface, 60, cell, h1, 5, 10);
  EXPECT_TRUE(s.inlet_reached);
  EXPECT_EQ(s.line_in, 10u);
}

TEST(WallMeasures, InfluenceZoneOverAThinningWallFreeFlow) {
  // Above theta_max the flow from the reservoir still thins towards the wall: wall-free surface
  // h0(x) = h1 (1 - s x / h1) with x < 0 upstream, and the wall raises it by the same relaxing bump as above,
  // h = h0 (1 + a exp(x / lambda)): back within 2 % of h0 at the same x* = lambda ln(0.02 / a). Against the
  // control h1 (a constant) every column upstream stands above 1.02 h1 once s |x| > 0.02 h1, so that test
  // finds no undisturbed flow and says the inlet was reached.
  const double cell = 1e-3, h1 = 0.013, a = 0.6, lambda = 30.0 * cell, s = 0.004;
  const std::size_t nx_up = 400;
  std::vector<double> surface(nx_up + 5, 0.0), wall_free(nx_up + 5, 0.0);
  for (std::size_t ix = 0; ix < nx_up; ++ix) {
    const double x = (static_cast<double>(ix) - static_cast<double>(nx_up) + 0.5) * cell;
    wall_free[ix] = h1 - s * x;
    surface[ix] = wall_free[ix] * (1.0 + a * std::exp(x / lambda));
  }
  const InfluenceZone against_h1 = measure_influence_zone(surface, nx_up, cell, h1, 5, 10);
  EXPECT_TRUE(against_h1.inlet_reached);
  const InfluenceZone z = measure_influence_zone(surface, nx_up, cell, h1, 5, 10, wall_free);
  EXPECT_NEAR(z.length, -lambda * std::log(0.02 / a), 1.0 * cell);
  EXPECT_FALSE(z.inlet_reached);
  // A uniform wall-free flow at h1 is the constant test's case: the same zone.
  const std::vector<double> uniform(nx_up + 5, h1);
  std::vector<double> raised(nx_up + 5, 0.0);
  for (std::size_t ix = 0; ix < nx_up; ++ix)
    raised[ix] = h1 * (1.0 + a * std::exp((static_cast<double>(ix) - static_cast<double>(nx_up) + 0.5) * cell / lambda));
  EXPECT_EQ(measure_influence_zone(raised, nx_up, cell, h1, 5, 10, uniform).length,
            measure_influence_zone(raised, nx_up, cell, h1, 5, 10).length);
}

TEST(WallMeasures, InfluenceZoneOverTheChannelsOwnUniformFlow) {
  // Near theta_min the open channel can settle at its own normal depth h_c = 1.08 h1 for the flux the cell
  // feeds it: h = h_c + (h1 - h_c) exp(-s / 20 cells) from the inlet (s = distance from it), and the wall's
  // bump h_c a exp(x / lambda) on top. Against the control h1 no column is within 2 %: inlet reached. The
  // uniform stretch gives h_c, and against it the zone ends at x* = lambda ln(0.02 h_c / (h_c a)), as above.
  const double cell = 1e-3, h1 = 0.012, hc = 1.08 * h1, a = 0.6, lambda = 30.0 * cell;
  const std::size_t nx_up = 600;
  std::vector<double> surface(nx_up + 5, 0.0);
  for (std::size_t ix = 0; ix < nx_up; ++ix) {
    const double x = (static_cast<double>(ix) - static_cast<double>(nx_up) + 0.5) * cell;
    const double from_inlet = (static_cast<double>(ix) + 0.5) * cell;
    surface[ix] = hc + (h1 - hc) * std::exp(-from_inlet / (20.0 * cell)) + hc * a * std::exp(x / lambda);
  }
  EXPECT_TRUE(measure_influence_zone(surface, nx_up, cell, h1, 5, 10).inlet_reached);
  const double uniform = channel_uniform_depth(surface, 100, 200, 0.02);
  EXPECT_NEAR(uniform, hc, 1e-4 * hc);  // the inlet's adjustment has decayed by exp(-5) there
  const InfluenceZone z = measure_influence_zone(surface, nx_up, cell, uniform, 5, 10);
  EXPECT_FALSE(z.inlet_reached);
  EXPECT_NEAR(z.length, -lambda * std::log(0.02 / a), 1.0 * cell);
  // Where the raised surface reaches into the window it is not uniform: 0, and the control h1 stays the test.
  EXPECT_EQ(channel_uniform_depth(surface, 350, 200, 0.02), 0.0);
  // Nor where the channel is shorter than the window, or a line fitted changes by 2 % of the mean or more.
  EXPECT_EQ(channel_uniform_depth(surface, 500, 200, 0.02), 0.0);
  std::vector<double> ramp(300);
  for (std::size_t k = 0; k < ramp.size(); ++k) ramp[k] = h1 * (1.0 + 0.021 * static_cast<double>(k) / 299.0);
  EXPECT_EQ(channel_uniform_depth(ramp, 0, 300, 0.02), 0.0);
  EXPECT_NEAR(channel_uniform_depth(ramp, 0, 300, 0.022), h1 * 1.0105, 1e-12);
}

TEST(WallMeasures, ChannelFlowAndLoadWeightedFrictionOfKnownSums) {
  FieldGrid grid{{0.0, 1e-3, 4}, {0.0, 1e-3, 2}, 1e-3};
  GridFieldSums s;
  s.resize(grid);
  s.samples = 2;
  for (std::size_t k = 0; k < grid.cells(); ++k) s.mass[k] = 2e-6, s.mom_x[k] = 1e-6;  // u = 0.5 m/s
  const std::vector<double> surface{0.01, 0.012, 0.014, 0.0};
  const ChannelFlow f = measure_channel_flow(s, grid, surface, 0, 3);
  EXPECT_NEAR(f.h, 0.012, 1e-15);
  EXPECT_NEAR(f.u, 0.5, 1e-15);
  // Per column: 2 rows of 1e-6 kg m/s over 2 samples, per 1e-3 m of length and 1e-3 m of width.
  EXPECT_NEAR(f.mass_flux, 2 * 1e-6 / 2.0 / (1e-3 * 1e-3), 1e-9);
  s.base_fx = {-1.0, -2.0, -3.0, -4.0};
  s.base_fz = {2.0, 4.0, 10.0, 0.0};
  EXPECT_NEAR(load_weighted_friction(s, 0, 3), 6.0 / 16.0, 1e-15);  // not the mean of 0.5, 0.5, 0.3
  EXPECT_EQ(load_weighted_friction(s, 3, 4), 0.0);
}

TEST(MomentumBudget, ATinyWallRunClosesItsBudgetWithinItsInterval) {
  WallRunner run(tiny_wall());
  run.run();
  const WallResult r = run.result();
  ASSERT_TRUE(r.finished);
  ASSERT_GE(r.budget_blocks, 5u);
  const double fn = r.normal_force.mean, ci = std::hypot(r.normal_force_ci, r.budget_term_ci.wall_force);
  EXPECT_GT(r.budget.flux_out, 0.0);
  EXPECT_GT(r.budget.stress_in, 0.0);
  EXPECT_LT(r.budget.basal_shear, 0.0);
  EXPECT_LT(std::abs(fn - r.budget.wall_force), ci) << "Fn " << fn << " budget " << r.budget.wall_force;
  // The sampled wall force on the same grains estimates the same mean as the impulse's Fn.
  EXPECT_LT(std::abs(fn - r.budget.wall_force_sampled), std::hypot(r.normal_force_ci, r.budget_term_ci.wall_force_sampled));
  // The bed carries the weight normal to it, within the dynamic load of the flow's curvature.
  EXPECT_NEAR(r.budget.bed_normal_load / r.budget.weight_normal, 1.0, 0.15);
}
