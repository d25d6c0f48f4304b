// The comparator (issue 7): DEM records read from disk, the DEM's control-volume contributions,
// prediction bands from the rheology covariance, model selection from the validation set.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "calib/rheology_uncertainty.hpp"
#include "core/error.hpp"
#include "core/hdf5_file.hpp"
#include "src/compare/comparison_sweep.hpp"
#include "src/compare/dem_wall_data.hpp"
#include "src/compare/model_comparison.hpp"
#include "src/compare/prediction_band.hpp"
#include "src/compare/validation_set.hpp"
#include "src/report/comparison_output.hpp"
#include "src/report/cross_validation_report.hpp"
#include "src/report/wall_sweep_output.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("wallforce_test_" + std::to_string(getpid()) + "_" + name);
}

/// A DEM record whose geometry is exactly the closure's prediction for its incoming flow.
DemWallRecord record_from_closure(double theta_deg, double h1, double u1, double phi1, double Fn_offset) {
  const ControlVolumeScene w = build_control_volume_scene(Scene::load(scene_keys(), std::nullopt, {"slope.theta_deg=20", "inflow.h1_m=0.01", "inflow.u1_m_s=0.2"}));
  ApproachFlow f;
  f.theta = theta_deg * kDeg;
  f.h1 = h1;
  f.u1 = u1;
  f.rho1 = phi1 * 2450.0;
  f.wall_height = h1;
  const WallForcePrediction p = predict_wall_force(f, w.closure);
  DemWallRecord r;
  r.theta_deg = theta_deg;
  r.H = h1;
  r.h1 = h1;
  r.u1 = u1;
  r.phi1 = phi1;
  r.rho1 = f.rho1;
  r.I = p.I;
  r.Fr = p.Fr;
  r.Fn = p.Fn + Fn_offset;
  r.Fn_ci = 0.05 * p.Fn;
  r.Ft = 0.01;
  r.Ft_ci = 0.02;
  r.L = p.closure.L;
  r.alpha_zm_deg = p.closure.alpha_zm / kDeg;
  r.alpha_sl_deg = p.closure.alpha_sl / kDeg;
  r.alpha_deg = p.closure.alpha / kDeg;
  // The DEM measures h2 along the wall (normal to the bed); the model's S2 width delta_h h1 is normal to u2,
  // at alpha to the bed (issue 15): h2 = delta_h h1 / cos(alpha).
  r.h2 = p.closure.delta_h * h1 / std::cos(p.closure.alpha);
  r.mu_zm = w.closure.mu_zm;
  r.steady_reached = true;
  r.averaging_time_s = 2.0;
  r.wall_seconds = 300.0;
  return r;
}

/// The data set through the sweep's own writer (report/wall_sweep_output.hpp), into `path`'s folder.
void write_dem_data(const std::filesystem::path& path, const std::vector<DemWallRecord>& records) {
  std::filesystem::create_directories(path);
  write_wall_sweep(records, 9.81, 14.0, path, Provenance{});
}

TEST(DemAnswer, ContributionsOfClosureGeometryEqualTheControlVolumeModel) {
  // With the closure's own L, alpha, h2 and mu_zm, the DEM's balance is the model's, term by term.
  const DemWallRecord r = record_from_closure(24.0, 0.012, 0.35, 0.52, 0.0);
  const ControlVolumeScene w = build_control_volume_scene(Scene::load(scene_keys(), std::nullopt, {"slope.theta_deg=24", "inflow.h1_m=0.01", "inflow.u1_m_s=0.2"}));
  ApproachFlow f;
  f.theta = 24 * kDeg;
  f.h1 = f.wall_height = 0.012;
  f.u1 = 0.35;
  f.rho1 = 0.52 * 2450.0;
  const WallForcePrediction p = predict_wall_force(f, w.closure);
  const ModelAnswer a = answer_from(r, w.closure, 9.81, "synthetic");
  EXPECT_NEAR(a.F_dyn, p.F_dyn, 1e-12 * p.Fn);
  EXPECT_NEAR(a.F_pressure, p.F_pressure, 1e-12 * p.Fn);
  EXPECT_NEAR(a.F_weight_friction, p.F_weight_friction, 1e-12 * p.Fn);
  // Both evaluate Eqs. 12-16, so the numbers themselves are checked against the paper's equations
  // evaluated by hand (Python; issue 21, item 5): theta = 24 deg = theta_max, so alpha_sl = 14 deg
  // (Eq. 23), alpha_zm = 10 deg, alpha = 12 deg (Eq. 19), delta_u = 1 - kappa alpha = 0.93333,
  // delta_h = 1.0714286 (Eqs. 21, 22), L = H / tan 10 deg = 0.068055382 m, V0 = 1.2463690e-3 m^2 (Eq. 10),
  // with h1 = H = 12 mm, u1 = 0.35 m/s, rho1 = 1274 kg/m^3, beta = 5/4, k = 1, mu_zm = tan 14 deg:
  EXPECT_NEAR(a.F_dyn / 0.203810525681, 1.0, 1e-7);             // Eq. 14
  EXPECT_NEAR(a.F_pressure / 0.822055414816, 1.0, 1e-7);        // Eq. 15
  EXPECT_NEAR(a.F_weight_friction / 2.78773306019, 1.0, 1e-7);  // Eq. 16
  EXPECT_EQ(a.Fn, r.Fn);  // the measured force, not the balance
  EXPECT_EQ(*a.Fn_band, r.Fn_ci);
  EXPECT_TRUE(a.recorded_cost);
}

TEST(DemAnswer, ContributionsOfAMeasuredBudgetAreItsTerms) {
  // A record with a measured budget (issue 15): the DEM's contributions are its terms, read back through the
  // sweep file, and its control volume is the budget's, from S1 to the wall.
  DemWallRecord r = record_from_closure(24.0, 0.012, 0.35, 0.52, 0.0);
  r.budget_flux_in = 1.5, r.budget_flux_out = 0.4, r.budget_momentum_change = 0.1;
  r.budget_stress_in = 2.0, r.budget_stress_out = 0.25;
  r.budget_weight = 6.0, r.budget_basal_shear = -3.5;
  r.budget_mass = 0.9, r.S1_x = -0.15;
  r.Fn_budget = 1.5 - 0.4 - 0.1 + 2.0 - 0.25 + 6.0 - 3.5;
  const std::filesystem::path file = temp_path("dem_budget");
  write_dem_data(file, {r});
  const DemWallRecord back = *read_dem_wall_data(file).at(24.0);
  const ControlVolumeScene w = build_control_volume_scene(
      Scene::load(scene_keys(), std::nullopt, {"slope.theta_deg=24", "inflow.h1_m=0.01", "inflow.u1_m_s=0.2"}));
  const ModelAnswer a = answer_from(back, w.closure, 9.81, "synthetic");
  EXPECT_DOUBLE_EQ(a.F_dyn, 1.0);
  EXPECT_DOUBLE_EQ(a.F_pressure, 1.75);
  EXPECT_DOUBLE_EQ(a.F_weight_friction, 2.5);
  EXPECT_DOUBLE_EQ(a.F_dyn + a.F_pressure + a.F_weight_friction, r.Fn_budget);
  EXPECT_EQ(a.cv_length, 0.15);
  EXPECT_EQ(a.cv_mass, 0.9);
  EXPECT_EQ(a.Fn, r.Fn);
  EXPECT_NE(a.note.find("measured momentum budget"), std::string::npos) << a.note;
  // Without one (budget_mass = 0, a record made before the budget): the balance with its geometry.
  const ModelAnswer old = answer_from(record_from_closure(24.0, 0.012, 0.35, 0.52, 0.0), w.closure, 9.81, "synthetic");
  EXPECT_NE(old.F_dyn, 1.0);
  EXPECT_FALSE(old.cv_length.has_value());
  std::filesystem::remove_all(file);
}

TEST(DemData, ReadsRecordsAndRefusesOtherFiles) {
  const std::filesystem::path file = temp_path("dem_set");
  write_dem_data(file, {record_from_closure(24, 0.01, 0.3, 0.5, 0), record_from_closure(20, 0.01, 0.2, 0.52, 0)});
  const DemWallData data = read_dem_wall_data(file);
  ASSERT_EQ(data.records.size(), 2u);
  EXPECT_EQ(data.records[0].theta_deg, 20.0);  // sorted by slope
  EXPECT_TRUE(data.at(24.0).has_value());
  EXPECT_FALSE(data.at(22.0).has_value());
  EXPECT_TRUE(data.records[1].steady_reached);
  try {
    read_dem_wall_data(temp_path("absent.h5"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wallforce dem wall-sweep"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(file);
}

Scene comparison_scene(const std::filesystem::path& dem, double theta_deg, const std::vector<std::string>& more = {}) {
  std::vector<std::string> o = {"slope.theta_deg=" + std::to_string(theta_deg), "inflow.h1_m=0.01",
                                "inflow.u1_m_s=0.25", "compare.dem_data=\"" + dem.string() + "\""};
  o.insert(o.end(), more.begin(), more.end());
  return Scene::load(scene_keys(), std::nullopt, o);
}

TEST(Comparator, DemIsTheReferenceAndFeedsTheIncomingFlow) {
  const std::filesystem::path file = temp_path("dem_ref");
  const DemWallRecord r = record_from_closure(24, 0.012, 0.35, 0.52, 0.5);
  write_dem_data(file, {r});
  CompareRequest request;
  request.models = {ModelKind::analytic, ModelKind::dem};
  const ModelComparison c = compare_models(comparison_scene(file, 24), request);
  ASSERT_EQ(c.answers.size(), 2u);
  ASSERT_TRUE(c.reference.has_value());
  EXPECT_EQ(c.answers[*c.reference].model, "dem");
  // The analytic model saw the DEM's h1, u1, phi1 and H, not the scene's u1 = 0.25 m/s.
  const double model_Fn = r.Fn - 0.5;  // record_from_closure put the closure's Fn + 0.5
  EXPECT_NEAR(c.answers[0].Fn, model_Fn, 1e-12 * model_Fn);
  EXPECT_NEAR(relative_difference(c.answers[0], c.answers[1]), -0.5 / r.Fn, 1e-12);
  EXPECT_NE(c.inflow.find("DEM control flow"), std::string::npos);
  // A slope the data set lacks: the DEM has no answer and says what to run; the scene's inflow is used.
  const ModelComparison other = compare_models(comparison_scene(file, 22), request);
  EXPECT_TRUE(other.answers[1].no_answer.has_value());
  EXPECT_NE(other.answers[1].no_answer->find("no DEM result at 22 deg"), std::string::npos) << *other.answers[1].no_answer;
  EXPECT_FALSE(other.reference.has_value());
  EXPECT_NE(other.inflow.find("scene's inflow rule"), std::string::npos);
  std::filesystem::remove_all(file);
}

TEST(Comparator, NoModelAnswersBelowThetaMin) {
  const Scene scene = Scene::load(scene_keys(), std::nullopt, {"slope.theta_deg=12", "inflow.h1_m=0.01", "inflow.u1_m_s=0.2"});
  CompareRequest request;
  request.models = {ModelKind::analytic, ModelKind::shallow};
  try {
    compare_models(scene, request);
    FAIL();
  } catch (const ModelDomainError& e) {
    EXPECT_NE(std::string(e.what()).find("no model has an answer"), std::string::npos) << e.what();
  }
  // A rheology file that is not there is bad input, named.
  const Scene missing = Scene::load(scene_keys(), std::nullopt,
                                    {"slope.theta_deg=22", "inflow.h1_m=0.01", "inflow.u1_m_s=0.2",
                                     "rheology.source=\"file\"", "rheology.file=\"/nonexistent/rheology.h5\""});
  EXPECT_THROW(compare_models(missing, request), InputError);
}

TEST(PredictionBand, EqualsTheDeltaMethodForALinearResponse) {
  // Fn linear in the parameters: the principal-axis differences give J C J^T exactly.
  calib::RheologyUncertainty u;
  u.names = {"mu_min", "mu_max", "I0", "phi_max", "phi_min"};
  u.values.resize(5);
  u.values << 0.25, 0.45, 0.3, 0.55, 0.4;
  Eigen::MatrixXd A(5, 5);
  A << 1, 0.2, 0.1, 0, 0, 0, 1, 0.3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, -0.5, 0, 0, 0, 0, 1;
  u.covariance = 1e-4 * A * A.transpose();
  const calib::RheologyLaw nominal = calib::law_with_parameters({}, u.names, u.values);
  Eigen::VectorXd J(5);
  J << 3.0, -2.0, 0.7, 5.0, 1.5;
  const auto fn = [&](const calib::Rheology& r) {
    const calib::RheologyLaw& l = r.law();
    return 3.0 * std::tan(l.theta_min) - 2.0 * std::tan(l.theta_max) + 0.7 * l.I0 + 5.0 * l.phi_max + 1.5 * l.phi_min;
  };
  const PredictionBand band = prediction_band(u, calib::Rheology::from_law(nominal), fn);
  ASSERT_TRUE(band.half_width.has_value()) << band.note;
  EXPECT_NEAR(*band.half_width, 1.96 * std::sqrt(J.dot(u.covariance * J)), 1e-10);
  EXPECT_EQ(band.evaluations, 10);
}

TEST(PredictionBand, PerturbedTableMovesWithTheLaw) {
  calib::RheologyLaw law;
  std::vector<double> I = {0.0, 0.1, 0.2, 0.4}, mu, phi;
  for (double i : I) {
    mu.push_back(calib::friction_mu(i, law) + 0.01 * i);  // a table that is not exactly the law
    phi.push_back(calib::volume_fraction_phi(i, law));
  }
  const calib::Rheology table = calib::Rheology::from_table(law, I, mu, phi);
  calib::RheologyLaw moved = law;
  moved.theta_min += 0.5 * kDeg;
  const calib::Rheology p = calib::perturbed_rheology(table, moved);
  for (double i : {0.05, 0.3})
    EXPECT_NEAR(p.mu(i) - table.mu(i), calib::friction_mu(i, moved) - calib::friction_mu(i, law), 2e-4);
  EXPECT_DOUBLE_EQ(calib::perturbed_rheology(table, law).mu(0.2), table.mu(0.2));
}

ValidationSet synthetic_validation() {
  ValidationSet set;
  set.dem_data = "synthetic";
  // analytic: cheap, 20 % off; steady: 1 ms, 4 % off from 18 to 26 deg; shallow: 1 s, 2 % off from 16 to 30 deg.
  ModelValidation analytic{"analytic", {}}, steady{"steady", {}}, shallow{"shallow", {}};
  for (double t = 16; t <= 30; t += 2) {
    analytic.points.push_back({t, 0.1, 0.2, 1e-5});
    if (t >= 18 && t <= 26) steady.points.push_back({t, 0.1, t == 24 ? -0.06 : 0.04, 1e-3});
    shallow.points.push_back({t, 0.1, 0.02, 1.0});
  }
  set.models = {shallow, analytic, steady};
  return set;
}

TEST(ModelSelection, CheapestWithinToleranceInsideTheValidatedRange) {
  const ValidationSet set = synthetic_validation();
  ModelChoice c = choose_model(set, 20.0, 0.05, false);
  ASSERT_TRUE(c.model.has_value());
  EXPECT_EQ(*c.model, "steady");
  EXPECT_NE(c.reason.find("analytic: known error 20.0 %"), std::string::npos) << c.reason;
  // Between 22 and 24 deg the steady path's known error is the larger bracketing one, 6 %.
  c = choose_model(set, 23.0, 0.05, false);
  EXPECT_EQ(*c.model, "shallow");
  EXPECT_EQ(*choose_model(set, 23.0, 0.5, false).model, "analytic");
  // Outside the steady path's validated slopes, only the others are candidates.
  EXPECT_EQ(*choose_model(set, 29.0, 0.05, false).model, "shallow");
  // Tighter than every model: the DEM when it is on disk, else nothing.
  EXPECT_EQ(*choose_model(set, 20.0, 0.01, true).model, "dem");
  c = choose_model(set, 20.0, 0.01, false);
  EXPECT_FALSE(c.model.has_value());
  EXPECT_NE(c.reason.find("run `wallforce dem wall`"), std::string::npos) << c.reason;
  // Outside every validated range: said so, no guess.
  c = choose_model(set, 34.0, 0.5, true);
  EXPECT_FALSE(c.model.has_value());
  EXPECT_NE(c.reason.find("outside every model's validated range"), std::string::npos) << c.reason;
}

// Issue 21, item 8: at 26 deg the recorded steady-path error was 0.2 %, inside the DEM's +-2.7 % interval
// and the model's +-7 % band, so `--tolerance 0.05` chose it on a number its uncertainty does not
// support. The choice is now on |error| + uncertainty (7.7 % here: refused), and a model whose error and
// uncertainty are both small is still chosen.
TEST(ModelSelection, AnErrorInsideItsOwnUncertaintyIsNoEvidence) {
  ValidationSet set;
  set.dem_data = "synthetic";
  ModelValidation steady{"steady", {}}, shallow{"shallow", {}};
  steady.points = {{24, 0.5, 0.43, 1e-3, 0.06}, {26, 0.6, 0.002, 1e-3, std::hypot(0.027, 0.07)}, {28, 0.7, -0.24, 1e-3, 0.06}};
  shallow.points = {{24, 0.5, 0.01, 1.0, 0.02}, {26, 0.6, 0.015, 1.0, 0.03}, {28, 0.7, 0.01, 1.0, 0.02}};
  set.models = {steady, shallow};
  ModelChoice c = choose_model(set, 26.0, 0.05, false);
  ASSERT_TRUE(c.model.has_value()) << c.reason;
  EXPECT_EQ(*c.model, "shallow") << c.reason;
  EXPECT_NE(c.reason.find("steady: known error 0.2 % +- 7.5 % at 26 deg exceeds the tolerance"), std::string::npos) << c.reason;
  // Between slopes the larger bound of the two brackets counts: shallow at 25 deg is 1.5 % + 3 %.
  c = choose_model(set, 25.0, 0.05, false);
  EXPECT_NE(c.reason.find("known error 1.5 % +- 3.0 % against the DEM at 24 and 26 deg"), std::string::npos) << c.reason;
  EXPECT_FALSE(choose_model(set, 25.0, 0.04, false).model.has_value());
}

TEST(ModelSelection, ValidationSetRoundTripsAndDrivesTheComparator) {
  const std::filesystem::path set_file = temp_path("validation.h5"), dem_file = temp_path("dem_sel");
  write_validation_set(set_file, synthetic_validation(), Provenance{});
  const ValidationSet back = read_validation_set(set_file);
  ASSERT_EQ(back.models.size(), 3u);
  EXPECT_EQ(back.models[2].model, "steady");
  EXPECT_EQ(back.models[2].points.size(), 5u);
  write_dem_data(dem_file, {record_from_closure(20, 0.012, 0.3, 0.53, 0)});
  const Scene scene = comparison_scene(dem_file, 20, {"compare.validation_set=\"" + set_file.string() + "\""});
  const ModelComparison c = compare_within_tolerance(scene, 0.3, BandPolicy::none);
  ASSERT_EQ(c.answers.size(), 1u);
  EXPECT_EQ(c.answers[0].model, "analytic");
  ASSERT_TRUE(c.selection.has_value());
  const ModelComparison d = compare_within_tolerance(scene, 0.01, BandPolicy::none);
  EXPECT_EQ(d.answers[0].model, "dem");
  EXPECT_THROW(compare_within_tolerance(comparison_scene(dem_file, 40, {"compare.validation_set=\"" + set_file.string() + "\""}),
                                        0.3, BandPolicy::none),
               ModelDomainError);
  std::filesystem::remove(set_file);
  std::filesystem::remove_all(dem_file);
}

TEST(CrossValidation, NamesTheContributionResponsibleForADeparture) {
  const DemWallRecord r = record_from_closure(24, 0.012, 0.35, 0.52, 0.0);
  const ControlVolumeScene w = build_control_volume_scene(Scene::load(scene_keys(), std::nullopt, {"slope.theta_deg=24", "inflow.h1_m=0.01", "inflow.u1_m_s=0.2"}));
  const ModelAnswer dem = answer_from(r, w.closure, 9.81, "synthetic");
  ModelAnswer model = dem;
  model.model = "analytic";
  model.Fn_band = 0.0;
  model.F_weight_friction += 3.0 * *dem.Fn_band;
  model.F_dyn += 0.5 * *dem.Fn_band;
  model.Fn = model.F_dyn + model.F_pressure + model.F_weight_friction;
  const ContributionVerdict v = contribution_verdict(model, dem);
  EXPECT_TRUE(v.departs);
  EXPECT_EQ(v.responsible, "F_weight-friction (Eq. 16)");
  model = dem;
  model.F_dyn += 0.5 * *dem.Fn_band;
  model.Fn = dem.Fn + 0.5 * *dem.Fn_band;
  EXPECT_FALSE(contribution_verdict(model, dem).departs);  // within the DEM's interval
  // A DEM force the balance cannot explain (measured Fn far above its own balance) is named as such.
  ModelAnswer measured_high = dem;
  measured_high.Fn += 5.0 * *dem.Fn_band;
  model = dem;
  model.Fn_band = 0.0;
  const ContributionVerdict high = contribution_verdict(model, measured_high);
  EXPECT_TRUE(high.departs);
  EXPECT_EQ(high.responsible, "the balance itself (DEM residual)");
}

}  // namespace
}  // namespace wallforce

namespace wallforce {
namespace {

TEST(ComparisonSweep, ReportAndValidationSetFromASyntheticDemDataSet) {
  const std::filesystem::path dem_file = temp_path("dem_sweep"), out = temp_path("sweep_out");
  std::vector<DemWallRecord> records;
  for (double t : {20.0, 24.0, 28.0}) records.push_back(record_from_closure(t, 0.012, 0.1 * (t - 16), 0.52, 0.3));
  write_dem_data(dem_file, records);
  CompareRequest request;
  request.models = {ModelKind::analytic, ModelKind::dem};
  const auto scene_at = [&](double theta) { return comparison_scene(dem_file, theta); };
  const ComparisonSweep sweep =
      compare_sweep(scene_at, parse_sweep_spec("theta=12:28:4"), [&](const Scene& s) { return compare_models(s, request); });
  // 12 deg: below theta_min (no model); 16 deg: no DEM record, the analytic model alone.
  ASSERT_EQ(sweep.skipped.size(), 1u);
  EXPECT_EQ(sweep.skipped[0].first, 12.0);
  ASSERT_EQ(sweep.slopes.size(), 4u);
  const ValidationSet set = validation_set_from(sweep, "law", dem_file.string());
  ASSERT_EQ(set.models.size(), 1u);
  ASSERT_EQ(set.models[0].points.size(), 3u);  // where both answered
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(set.models[0].points[i].relative_error, -0.3 / records[i].Fn, 1e-12);
  // A held-out set at 22 deg is summarised apart.
  const std::filesystem::path held_file = temp_path("dem_heldout");
  const DemWallRecord held = record_from_closure(22, 0.012, 0.6, 0.52, 0.3);
  write_dem_data(held_file, {held});
  const ComparisonSweep heldout = compare_sweep([&](double theta) { return comparison_scene(held_file, theta); }, {22.0},
                                                [&](const Scene& s) { return compare_models(s, request); });
  const nlohmann::json j = nlohmann::json::parse(cross_validation_json(sweep, heldout, {}));
  EXPECT_NEAR(j["models"]["analytic"]["heldout_mean_abs_error"].get<double>(), 0.3 / held.Fn, 1e-12);
  EXPECT_NEAR(j["models"]["analytic"]["mean_abs_error"].get<double>(),
              (0.3 / records[0].Fn + 0.3 / records[1].Fn + 0.3 / records[2].Fn) / 3.0, 1e-12);
  EXPECT_EQ(j["models"]["analytic"]["heldout_slopes_compared"].get<int>(), 1);
  EXPECT_TRUE(j["models"]["analytic"]["slopes"].back()["heldout"].get<bool>());
  EXPECT_TRUE(nlohmann::json::parse(cross_validation_json(sweep, ComparisonSweep{}, {}))["models"]["analytic"]
                  ["heldout_mean_abs_error"].is_null());
  const std::string md = cross_validation_markdown(sweep, heldout, "synthetic", "wallforce cross-validate ...", {});
  EXPECT_NE(md.find("## Held-out slopes"), std::string::npos);
  // The band coverage names the count the JSON gives, and each slope the band misses with its term.
  const int covered = j["models"]["analytic"]["band_covers_dem"].get<int>();
  EXPECT_NE(md.find("- analytic: covers " + std::to_string(covered) + " of 3 slopes, "), std::string::npos) << md;
  EXPECT_EQ(md.find("; misses ") != std::string::npos, covered < 3 || j["models"]["analytic"]["heldout_band_covers_dem"] == 0);
  EXPECT_EQ(cross_validation_markdown(sweep, ComparisonSweep{}, "s", "c", {}).find("## Held-out"), std::string::npos);
  std::filesystem::remove_all(held_file);
  EXPECT_NE(md.find("| 24 |"), std::string::npos);
  EXPECT_NE(md.find("| 16 | - | no DEM |"), std::string::npos);
  EXPECT_NE(md.find("- 12 deg:"), std::string::npos);  // the slope without any answer, with its reason
  const ComparisonFiles files = write_comparison_outputs(sweep, out, "synthetic", Provenance{});
  const Hdf5Reader h5(files.h5);
  EXPECT_EQ(h5.read_dataset("/models/analytic/Fn").size(), 4u);
  EXPECT_EQ(h5.read_dataset("/models/dem/Fn").size(), 3u);
  std::filesystem::remove_all(dem_file);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace wallforce
