// A scene reads its closure from a closure file (closure.source = "file"): the paper's closure file
// reproduces the built-in closure bit for bit, a calibrated file reaches the analytic model and the
// shallow solver's dead zone, and a slope outside the file's calibrated slopes is refused or flagged.
#include <gtest/gtest.h>

#include "core/hdf5_file.hpp"
#include <unistd.h>

#include <cmath>

#include "calib/closure_file.hpp"
#include "core/error.hpp"
#include "src/report/prediction_fields.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/scene/shallow_scene.hpp"
#include "src/scene/control_volume_scene.hpp"
#include "tests/support/synthetic_wall_sweep.hpp"

namespace wallforce {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::filesystem::path closure_file(const std::string& name, const calib::DeadZoneClosure& c) {
  const auto path = std::filesystem::temp_directory_path() / ("wallforce_" + std::to_string(::getpid()) + "_" + name);
  calib::write_closure_file(path, c, make_provenance("test", ""));
  return path;
}

Scene scene(std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), {"inflow.h1_m=0.02", "inflow.u1_m_s=0.3", "slope.theta_deg=20"});
  return Scene::load(scene_keys(), std::nullopt, overrides);
}

std::vector<std::string> from_file(const std::filesystem::path& path, std::vector<std::string> more = {}) {
  more.insert(more.begin(), {"closure.source=\"file\"", "closure.file=\"" + path.string() + "\""});
  return more;
}

template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(ClosureScene, PaperClosureFileReproducesTheBuiltInClosureBitForBit) {
  const auto path = closure_file("paper.h5", calib::paper_dead_zone_closure());
  for (const char* kind : {"final", "implicit"}) {
    const std::string k = std::string("closure.kind=\"") + kind + "\"";
    const ControlVolumeScene built_in = build_control_volume_scene(scene({k}));
    const ControlVolumeScene file = build_control_volume_scene(scene(from_file(path, {k})));
    EXPECT_EQ(file.closure.theta_min, built_in.closure.theta_min);
    EXPECT_EQ(file.closure.theta_max, built_in.closure.theta_max);
    EXPECT_EQ(file.closure.alpha_sl_c, built_in.closure.alpha_sl_c);
    EXPECT_EQ(file.closure.theta_c, built_in.closure.theta_c);
    EXPECT_EQ(file.closure.kappa, built_in.closure.kappa);
    EXPECT_EQ(file.closure.mu_zm, built_in.closure.mu_zm);
    EXPECT_EQ(dead_zone_angle_to_horizontal(file.closure), dead_zone_angle_to_horizontal(built_in.closure));
    for (double theta_deg = 14.5; theta_deg <= 40.0; theta_deg += 0.5) {
      const ApproachFlow a = approach_flow_at(built_in, theta_deg * kDeg), b = approach_flow_at(file, theta_deg * kDeg);
      const WallForcePrediction pa = predict_wall_force(a, built_in.closure), pb = predict_wall_force(b, file.closure);
      for (const PredictionField& field : prediction_fields())
        EXPECT_EQ(field.value(a, pa), field.value(b, pb)) << kind << " theta = " << theta_deg << " " << field.name;
      EXPECT_FALSE(pb.closure.extrapolated);
    }
  }
  std::filesystem::remove(path);
}

calib::DeadZoneClosure calibrated() {
  calib::DeadZoneClosure c = test::synthetic_truth();
  c.theta_valid_min = 16 * kDeg;
  c.theta_valid_max = 32 * kDeg;
  return c;
}

TEST(ClosureScene, CalibratedClosureReachesTheModel) {
  const calib::DeadZoneClosure truth = calibrated();
  const auto path = closure_file("calibrated.h5", truth);
  const ControlVolumeScene w = build_control_volume_scene(scene(from_file(path)));
  EXPECT_EQ(w.closure_file, path);
  const WallForcePrediction p = predict_wall_force(approach_flow_at(w, w.theta), w.closure);
  EXPECT_EQ(p.closure.alpha_zm, w.theta - truth.dead_zone_angle);
  EXPECT_EQ(p.closure.L, 0.02 / std::tan(w.theta - truth.dead_zone_angle));
  EXPECT_EQ(p.closure.alpha_sl, calib::free_surface_angle_law(w.theta, truth));
  EXPECT_EQ(p.closure.delta_u, 1.0 - truth.kappa * p.closure.alpha);
  EXPECT_EQ(w.closure.mu_zm, truth.mu_zm);
  std::filesystem::remove(path);
}

TEST(ClosureScene, SlopesOutsideTheCalibratedRangeAreRefusedOrFlagged) {
  const auto path = closure_file("range.h5", calibrated());
  const ControlVolumeScene refuse = build_control_volume_scene(scene(from_file(path)));
  const std::string message = error_of([&] { predict_wall_force(approach_flow_at(refuse, 33 * kDeg), refuse.closure); });
  EXPECT_NE(message.find("outside the slopes [16, 32] deg the closure was calibrated on"), std::string::npos) << message;
  EXPECT_THROW(predict_wall_force(approach_flow_at(refuse, 15.9 * kDeg), refuse.closure), ModelDomainError);
  EXPECT_FALSE(predict_wall_force(approach_flow_at(refuse, 32 * kDeg), refuse.closure).closure.extrapolated);
  const ControlVolumeScene extrapolate = build_control_volume_scene(scene(from_file(path, {"closure.outside_range=\"extrapolate\""})));
  const WallForcePrediction p = predict_wall_force(approach_flow_at(extrapolate, 33 * kDeg), extrapolate.closure);
  EXPECT_TRUE(p.closure.extrapolated);
  EXPECT_TRUE(std::isfinite(p.Fn));
  EXPECT_FALSE(predict_wall_force(approach_flow_at(extrapolate, 20 * kDeg), extrapolate.closure).closure.extrapolated);
  std::filesystem::remove(path);
}

TEST(ClosureScene, KeysThatWouldBeIgnoredAreRefused) {
  const auto path = closure_file("keys.h5", calibrated());
  const auto build = [&](std::vector<std::string> o) { return error_of([&] { build_control_volume_scene(scene(o)); }); };
  EXPECT_NE(build(from_file(path, {"closure.kappa=0.3"})).find("key 'closure.kappa': the closure comes from closure.file"),
            std::string::npos);
  EXPECT_NE(build({"closure.source=\"file\""}).find("key 'closure.file': closure.source = 'file' needs this key"),
            std::string::npos);
  EXPECT_NE(build({"closure.file=\"x.h5\""}).find("used only with closure.source = 'file'"), std::string::npos);
  EXPECT_NE(build(from_file("/nonexistent/closure.h5")).find("does not exist"), std::string::npos);
  std::filesystem::remove(path);
}

// The influence-zone closure (issue 16) reads its law from a calibrated file, which carries it bit for bit;
// without one it is refused, naming closure.kind.
TEST(ClosureScene, InfluenceZoneLawReachesTheModelAndIsRefusedWithoutOne) {
  calib::DeadZoneClosure with_law = calibrated();
  with_law.influence_zone_determined = true;
  with_law.influence_factor = 1.65003;
  with_law.influence_factor_se = 0.13;
  with_law.influence_factor_dilute = 0.73261;
  with_law.influence_factor_dilute_se = 1.5;
  with_law.influence_length_factor = 2.0137;
  with_law.influence_length_factor_se = 0.05;
  with_law.beta_0 = 1.4;
  with_law.beta_I = 0.28;
  const auto path = closure_file("influence.h5", with_law);
  const calib::DeadZoneClosure back = calib::read_closure_file(path);
  EXPECT_TRUE(back.influence_zone_determined);
  EXPECT_EQ(back.influence_factor, with_law.influence_factor);
  EXPECT_EQ(back.influence_factor_dilute, with_law.influence_factor_dilute);
  EXPECT_EQ(back.influence_length_factor, with_law.influence_length_factor);
  EXPECT_EQ(back.influence_length_factor_se, with_law.influence_length_factor_se);
  EXPECT_EQ(back.beta_I, with_law.beta_I);
  const ControlVolumeScene w = build_control_volume_scene(scene(from_file(path, {"closure.kind=\"influence_zone\""})));
  EXPECT_EQ(w.closure.kind, ClosureKind::influence_zone);
  EXPECT_EQ(momentum_flux_factor(0.5, w.closure), 1.0 + 0.4 / (1.0 + 0.5 / 0.28));
  EXPECT_EQ(influence_zone_factor(w.closure.theta_max, w.closure), 1.65003);
  EXPECT_EQ(influence_zone_factor(w.closure.theta_max + 1e-9, w.closure), 0.73261);
  EXPECT_EQ(w.closure.influence_length_factor, 2.0137);
  // The incoming flow carries the rheology's mu*(I), which the accelerating regime's S1 needs.
  const ApproachFlow f = approach_flow_at(w, w.theta);
  EXPECT_EQ(f.mu1, w.rheology.mu(inertial_number(f.u1, f.h1, w.d, w.g * std::cos(w.theta), f.inertial_number)));
  const auto no_law = closure_file("no_law.h5", calibrated());
  EXPECT_FALSE(calib::read_closure_file(no_law).influence_zone_determined);
  const auto build = [&](std::vector<std::string> o) { return error_of([&] { build_control_volume_scene(scene(o)); }); };
  EXPECT_NE(build(from_file(no_law, {"closure.kind=\"influence_zone\""})).find("key 'closure.kind': 'influence_zone' needs"),
            std::string::npos);
  EXPECT_NE(build({"closure.kind=\"influence_zone\""}).find("set closure.source = 'file'"), std::string::npos);
  std::filesystem::remove(path);
  std::filesystem::remove(no_law);
  // A file of the former law Pi = Pi_0 + Pi_1 I is refused, naming the attribute, not read as one Pi.
  const std::filesystem::path former = std::filesystem::temp_directory_path() / "wallforce_former_law.h5";
  {
    Hdf5Writer file(former);
    file.set_attribute("/", "schema", "wallforce.closure");
    file.set_attribute("/", "schema_version", 1.0);
    file.set_attribute("/closure", "influence_factor_per_I", -1.49);
    file.commit();
  }
  const std::string why = error_of([&] { calib::read_closure_file(former); });
  EXPECT_NE(why.find("influence_factor_per_I"), std::string::npos) << why;
  EXPECT_NE(why.find("regenerate"), std::string::npos) << why;
  std::filesystem::remove(former);
}

TEST(ClosureScene, ShallowDeadZoneFollowsTheClosureFile) {
  const calib::DeadZoneClosure truth = calibrated();
  const auto path = closure_file("shallow.h5", truth);
  const ShallowCase paper = build_shallow_case(scene({}));
  EXPECT_EQ(paper.obstacle().theta_min, 14 * kDeg);
  const ShallowCase c = build_shallow_case(scene(from_file(path)));
  EXPECT_EQ(c.obstacle().theta_min, truth.dead_zone_angle);
  EXPECT_EQ(c.influence_length, 0.02 / std::tan(20 * kDeg - truth.dead_zone_angle));
  EXPECT_EQ(c.scene.wall.mu_zm, truth.mu_zm);
  const std::string message = error_of([&] { build_shallow_case(scene(from_file(path, {"slope.theta_deg=34"}))); });
  EXPECT_NE(message.find("outside the slopes [16, 32] deg"), std::string::npos) << message;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wallforce
