// The profiles along the bed that cross-validate draws per slope (issue 16, item 1): each model's is tied to
// the numbers its force came from, the DEM's is read from a run's file (and a bad file refused with its
// reason), and the figures are drawn only where the DEM's fields are there to compare with.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "calib/rheology_law.hpp"
#include "core/hdf5_file.hpp"
#include "core/inertial_number.hpp"
#include "src/compare/bed_profile.hpp"
#include "src/compare/model_comparison.hpp"
#include "src/report/bed_profile_figures.hpp"
#include "src/report/wall_sweep_output.hpp"
#include "src/runners/shallow_runner.hpp"
#include "src/scene/control_volume_scene.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/scene/shallow_scene.hpp"

namespace wallforce {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("wallforce_test_" + std::to_string(getpid()) + "_" + name);
}

Scene scene_at(double theta_deg, std::vector<std::string> more = {}) {
  std::vector<std::string> o = {"slope.theta_deg=" + std::to_string(theta_deg), "inflow.h1_m=0.01", "inflow.u1_m_s=0.2"};
  o.insert(o.end(), more.begin(), more.end());  // a later --set of the same key wins
  return Scene::load(scene_keys(), std::nullopt, o);
}

/// A wall run's fields as `wallforce dem wall` writes them (docs/hdf5_schema.md, /fields and /basal).
void write_dem_fields(const std::filesystem::path& file, const std::vector<double>& x, const std::vector<double>& surface,
                      const std::vector<double>& dead, const std::vector<double>& bx, const std::vector<double>& friction) {
  std::filesystem::create_directories(file.parent_path());
  Hdf5Writer w(file);
  w.write_dataset("/fields/x", x, "m");
  w.write_dataset("/fields/surface_height", surface, "m");
  w.write_dataset("/fields/dead_height", dead, "m");
  w.write_dataset("/basal/x", bx, "m");
  w.write_dataset("/basal/friction", friction, "1");
  w.commit();
}

TEST(BedProfile, AnalyticControlVolumeHoldsThePredictionsVolume) {
  const ControlVolumeScene w = build_control_volume_scene(scene_at(24));
  const ApproachFlow flow = approach_flow_at(w, w.theta);
  const WallForcePrediction p = predict_wall_force(flow, w.closure);
  const BedProfile b = analytic_bed_profile(flow, p, w.closure.mu_zm);
  ASSERT_EQ(b.x.size(), 2u);
  EXPECT_DOUBLE_EQ(b.x[0], -p.closure.L);
  EXPECT_DOUBLE_EQ(b.surface[0], flow.h1);
  EXPECT_DOUBLE_EQ(b.dead_zone[1], flow.wall_height);
  // Eq. 10: the trapezoid under the drawn surface, less the triangle between S2 and the wall, is V0.
  const double h2 = p.closure.delta_h * flow.h1;
  const double area = 0.5 * p.closure.L * (b.surface[0] + b.surface[1]) - 0.5 * h2 * h2 * std::tan(p.closure.alpha);
  EXPECT_NEAR(area, p.V0, 1e-12 * p.V0);
  EXPECT_EQ(b.friction, (std::vector<double>{w.closure.mu_zm, w.closure.mu_zm}));
}

TEST(BedProfile, SteadyPathIsItsDepthOverItsDeadZoneWithItsFriction) {
  // a slow deep inflow choked by the wall: a standing jump, the backwater and the dead zone all in the profile
  const ShallowCase c = build_shallow_case(scene_at(24, {"inflow.h1_m=0.013", "inflow.u1_m_s=0.6"}));
  const SteadyWallRun run = run_steady_case(c);
  const BedProfile b = steady_bed_profile(c, run);
  ASSERT_EQ(b.x.size(), run.prediction.h.size());
  const double L = c.influence_length, H = c.obstacle().height, dx = c.scene.grid.dx();
  const double g_cos = c.scene.model.g_cos();
  std::size_t on_dead_zone = 0, upstream = 0;
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    EXPECT_NEAR(b.surface[i] - b.dead_zone[i], run.prediction.h[i], 1e-15);
    if (b.x[i] < -L - dx) {
      EXPECT_EQ(b.dead_zone[i], 0.0) << "x = " << b.x[i];
      const double u = run.prediction.q / run.prediction.h[i];
      const double I = inertial_number(u, run.prediction.h[i], c.scene.friction.grain_diameter, g_cos, c.scene.friction.inertial);
      EXPECT_NEAR(b.friction[i], calib::friction_mu(I, c.scene.friction.law), 1e-14);
      ++upstream;
    } else if (b.x[i] > -L + dx) {
      EXPECT_NEAR(b.dead_zone[i], H * (1.0 + b.x[i] / L), H * dx / L);  // the triangle's cell averages
      EXPECT_EQ(b.friction[i], c.scene.wall.mu_zm);
      ++on_dead_zone;
    }
  }
  EXPECT_GT(upstream, 10u);
  EXPECT_GT(on_dead_zone, 10u);
}

TEST(BedProfile, RunningMeanTakesFewerNeighboursAtTheEnds) {
  EXPECT_EQ(running_mean({0, 0, 3, 0, 0}, 1), (std::vector<double>{0, 1, 1, 1, 0}));
  EXPECT_EQ(running_mean({2, 4}, 5), (std::vector<double>{3, 3}));
  EXPECT_EQ(running_mean({1, 2, 3}, 0), (std::vector<double>{1, 2, 3}));
}

TEST(BedProfile, SurfaceDistanceIsTakenOverTheDemsControlVolumeWithTheModelHeldUpstream) {
  BedProfile dem, model;
  dem.x = {-0.4, -0.3, -0.2, -0.1, 0.0};
  dem.surface = {0.010, 0.012, 0.014, 0.016, 0.030};
  model.x = {-0.2, 0.0};         // its own profile starts at -0.2 m, at its inflow depth 0.010 m
  model.surface = {0.010, 0.020};
  // columns -0.3, -0.2, -0.1 (x >= -0.3 and x < 0): differences -0.002, -0.004, -0.001 (0.015 at -0.1)
  const double expected = std::sqrt((0.002 * 0.002 + 0.004 * 0.004 + 0.001 * 0.001) / 3.0);
  EXPECT_NEAR(surface_rms_difference(model, dem, -0.3), expected, 1e-15);
  EXPECT_EQ(surface_rms_difference(dem, dem, -0.4), 0.0);
  EXPECT_TRUE(std::isnan(surface_rms_difference(model, dem, 0.5)));  // no DEM column in the range
  EXPECT_TRUE(std::isnan(surface_rms_difference(BedProfile{}, dem, -0.4)));
}

TEST(BedProfile, DemFieldsAreReadAndABadFileIsRefusedWithItsReason) {
  const std::filesystem::path folder = temp_path("dem_fields");
  const std::filesystem::path good = folder / "good.h5", bad = folder / "bad.h5";
  write_dem_fields(good, {-0.02, -0.01, 0.0}, {0.012, 0.015, 0.02}, {0.0, 0.004, 0.01}, {-0.02, -0.01, 0.0},
                   {0.4, NAN, 0.1});
  std::string why;
  const std::optional<BedProfile> p = read_dem_bed_profile(good, why);
  ASSERT_TRUE(p.has_value()) << why;
  EXPECT_EQ(p->surface, (std::vector<double>{0.012, 0.015, 0.02}));
  EXPECT_EQ(p->friction_x, (std::vector<double>{-0.02, 0.0}));  // the unloaded bin has no friction
  EXPECT_EQ(p->friction, (std::vector<double>{0.4, 0.1}));

  write_dem_fields(bad, {-0.02, -0.01, 0.0}, {0.012, 0.015}, {0.0, 0.004, 0.01}, {-0.02}, {0.4});
  EXPECT_FALSE(read_dem_bed_profile(bad, why).has_value());
  EXPECT_NE(why.find("unequal lengths"), std::string::npos) << why;
  write_dem_fields(bad, {-0.02, NAN}, {0.012, 0.015}, {0.0, 0.004}, {-0.02}, {0.4});
  EXPECT_FALSE(read_dem_bed_profile(bad, why).has_value());
  EXPECT_NE(why.find("not finite"), std::string::npos) << why;
  EXPECT_FALSE(read_dem_bed_profile(folder / "none.h5", why).has_value());
  EXPECT_NE(why.find("no run file"), std::string::npos) << why;
  std::filesystem::remove_all(folder);
}

TEST(BedProfile, ComparatorReadsTheSlopesRunFileAndFiguresComeInPairs) {
  const std::filesystem::path folder = temp_path("dem_profile_set");
  const std::vector<std::string> flow = {"inflow.h1_m=0.013", "inflow.u1_m_s=0.6"};  // the steady path answers
  const ControlVolumeScene w = build_control_volume_scene(scene_at(24, flow));
  const WallForcePrediction p = predict_wall_force(approach_flow_at(w, w.theta), w.closure);
  DemWallRecord r;
  r.theta_deg = 24;
  r.H = r.h1 = 0.013;
  r.u1 = 0.6;
  r.phi1 = 0.55;
  r.rho1 = 0.55 * 2450;
  r.I = p.I;
  r.Fn = p.Fn;
  r.Fn_ci = 0.1;
  r.L = p.closure.L;
  r.alpha_zm_deg = p.closure.alpha_zm * 180 / M_PI;
  r.alpha_deg = p.closure.alpha * 180 / M_PI;
  r.h2 = 0.01;
  r.mu_zm = 0.25;
  r.steady_reached = true;
  r.averaging_time_s = 1;
  std::filesystem::create_directories(folder);
  write_wall_sweep({r}, 9.81, 14.0, folder, Provenance{});
  write_dem_fields(folder / "theta_24" / "wall.h5", {-0.06, -0.04, -0.02, 0.0}, {0.01, 0.011, 0.013, 0.02},
                   {0, 0, 0.002, 0.009}, {-0.04, -0.01}, {0.45, 0.3});
  CompareRequest request;
  request.models = {ModelKind::analytic, ModelKind::steady, ModelKind::dem};
  ComparisonSweep sweep;
  sweep.slopes.push_back(compare_models(scene_at(24, {"compare.dem_data=\"" + folder.string() + "\""}), request));
  const ModelAnswer& dem = sweep.slopes[0].answers[2];
  ASSERT_EQ(dem.model, "dem");
  ASSERT_TRUE(dem.profile.has_value());
  EXPECT_EQ(dem.profile->surface.size(), 4u);
  // a slope whose channel grew is drawn from the attempt its growth stopped at (theta_24/channel_1/: these
  // files hold no inlet flag, so each counts as reached and the chain's last is taken)
  write_dem_fields(folder / "theta_24" / "channel_1" / "wall.h5", {-0.08, -0.06, -0.04, -0.02, 0.0},
                   {0.01, 0.01, 0.011, 0.013, 0.02}, {0, 0, 0, 0.002, 0.009}, {-0.04, -0.01}, {0.45, 0.3});
  const ModelComparison grown =
      compare_models(scene_at(24, {"compare.dem_data=\"" + folder.string() + "\""}), request);
  ASSERT_TRUE(grown.answers[2].profile.has_value());
  EXPECT_EQ(grown.answers[2].profile->surface.size(), 5u);
  for (const ModelAnswer& a : sweep.slopes[0].answers) EXPECT_TRUE(a.profile.has_value()) << a.model;

  // A slope whose DEM has no fields gets no figures; the other gets its surface and friction figures,
  // each series cut to 1.5 times the widest control volume upstream of the wall.
  ModelComparison bare = sweep.slopes[0];
  bare.theta_deg = 26;
  for (ModelAnswer& a : bare.answers) a.profile.reset();
  sweep.slopes.push_back(bare);
  const std::vector<Figure> figures = bed_profile_figures(sweep, folder);
  ASSERT_EQ(figures.size(), 2u);
  EXPECT_EQ(figures[0].png.filename(), "surface_theta_24.png");
  EXPECT_EQ(figures[1].png.filename(), "basal_friction_theta_24.png");
  double span = 0;
  for (const ModelAnswer& a : sweep.slopes[0].answers) span = std::max({span, a.L, a.cv_length.value_or(0.0)});
  for (const Figure& f : figures)
    for (const FigureSeries& s : f.series) {
      EXPECT_FALSE(s.x.empty()) << s.label;
      for (double x : s.x) EXPECT_GE(x, -1.5 * span) << s.label;
    }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace wallforce
