#include "src/report/wall_output.hpp"

#include <cmath>
#include <tuple>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/hdf5_file.hpp"
#include "src/report/gnuplot_figure.hpp"
#include "src/report/particle_snapshot.hpp"

namespace wallforce {

const std::vector<WallSummaryField>& wall_summary_fields() {
  static const std::vector<WallSummaryField> fields = {
      {"theta_deg", "deg", &WallSummary::theta_deg},
      {"H", "m", &WallSummary::H},
      {"h1", "m", &WallSummary::h1},
      {"u1", "m/s", &WallSummary::u1},
      {"phi1", "1", &WallSummary::phi1},
      {"rho1", "kg/m^3", &WallSummary::rho1},
      {"I", "1", &WallSummary::I},
      {"Fr", "1", &WallSummary::Fr},
      {"Fn", "N/m", &WallSummary::Fn},
      {"Fn_ci", "N/m", &WallSummary::Fn_ci},
      {"Ft", "N/m", &WallSummary::Ft},
      {"Ft_ci", "N/m", &WallSummary::Ft_ci},
      {"L", "m", &WallSummary::L},
      {"alpha_zm_deg", "deg", &WallSummary::alpha_zm_deg},
      {"alpha_sl_deg", "deg", &WallSummary::alpha_sl_deg},
      {"alpha_deg", "deg", &WallSummary::alpha_deg},
      {"h2", "m", &WallSummary::h2},
      {"mu_zm", "1", &WallSummary::mu_zm},
      {"averaging_time_s", "s", &WallSummary::averaging_time_s},
      {"grains", "1", &WallSummary::grains},
      {"wall_seconds", "s", &WallSummary::wall_seconds},
      {"Fn_budget", "N/m", &WallSummary::Fn_budget, false},
      {"Fn_budget_ci", "N/m", &WallSummary::Fn_budget_ci, false},
      {"budget_residual", "1", &WallSummary::budget_residual, false},
      {"Fn_budget_paper", "N/m", &WallSummary::Fn_budget_paper, false},
      {"Fn_budget_paper_ci", "N/m", &WallSummary::Fn_budget_paper_ci, false},
      {"budget_residual_paper", "1", &WallSummary::budget_residual_paper, false},
      {"S1_x", "m", &WallSummary::S1_x, false},
      {"L_influence", "m", &WallSummary::L_influence, false},
      {"L_dead_zone", "m", &WallSummary::L_dead_zone, false},
      {"dead_zone_area", "m^2", &WallSummary::dead_zone_area, false},
      {"beta_in", "1", &WallSummary::beta_in, false},
      {"k_in", "1", &WallSummary::k_in, false},
      {"beta_out", "1", &WallSummary::beta_out, false},
      {"k_out", "1", &WallSummary::k_out, false},
      {"mu_dead_zone", "1", &WallSummary::mu_dead_zone, false},
      {"mu_influence_zone", "1", &WallSummary::mu_influence_zone, false},
      {"h2_normal", "m", &WallSummary::h2_normal, false},
      {"h1_channel", "m", &WallSummary::h1_channel, false},
      {"u1_channel", "m/s", &WallSummary::u1_channel, false},
      {"q_channel", "kg/(m s)", &WallSummary::q_channel, false},
      {"q_control", "kg/(m s)", &WallSummary::q_control, false},
      {"h_undisturbed", "m", &WallSummary::h_undisturbed, false},
      {"inlet_reached", "1", &WallSummary::inlet_reached, false},
      {"seeds", "1", &WallSummary::seeds, false},
      {"L_channel", "m", &WallSummary::L_channel, false},
      {"grains_absorbed", "1", &WallSummary::grains_absorbed, false},
      {"Fn_seed_spread", "N/m", &WallSummary::Fn_seed_spread, false},
      {"budget_flux_in", "N/m", &WallSummary::budget_flux_in, false, "flux_in"},
      {"budget_stress_in", "N/m", &WallSummary::budget_stress_in, false, "stress_in"},
      {"budget_flux_out", "N/m", &WallSummary::budget_flux_out, false, "flux_out"},
      {"budget_stress_out", "N/m", &WallSummary::budget_stress_out, false, "stress_out"},
      {"budget_weight", "N/m", &WallSummary::budget_weight, false, "weight"},
      {"budget_basal_shear", "N/m", &WallSummary::budget_basal_shear, false, "basal_shear"},
      {"budget_momentum_change", "N/m", &WallSummary::budget_momentum_change, false, "momentum_change"},
      {"budget_bed_normal_load", "N/m", &WallSummary::budget_bed_normal_load, false, "bed_normal_load"},
      {"budget_weight_normal", "N/m", &WallSummary::budget_weight_normal, false, "weight_normal"},
      {"budget_mass", "kg/m", &WallSummary::budget_mass, false, "mass_kg_m"},
  };
  return fields;
}

WallSummary wall_summary(const dem::WallConfig& config, const dem::WallResult& r, double wall_seconds) {
  WallSummary s;
  const double theta = config.control.slope_deg * M_PI / 180.0;
  s.theta_deg = config.control.slope_deg;
  s.H = r.wall_height;
  s.h1 = r.incoming.h1;
  s.u1 = r.incoming.u1;
  s.phi1 = r.incoming.phi1;
  s.rho1 = config.control.material.density * r.incoming.phi1;
  s.I = r.incoming.inertial_number;
  s.Fr = s.h1 > 0.0 ? s.u1 / std::sqrt(config.control.gravity * std::cos(theta) * s.h1) : 0.0;
  s.Fn = r.normal_force.mean;
  s.Fn_ci = r.normal_force_ci;
  s.Ft = r.tangential_force.mean;
  s.Ft_ci = r.tangential_force_ci;
  s.L = r.dead_zone_length;
  s.alpha_zm_deg = r.alpha_zm_deg;
  s.alpha_sl_deg = r.alpha_sl_deg;
  s.alpha_deg = r.alpha_deg;
  s.h2 = r.h2;
  s.mu_zm = r.mu_zm;
  s.steady_reached = r.steady_reached;
  s.averaging_time_s = r.averaging_time;
  s.grains = static_cast<double>(r.grains_held + r.inflow_grains);
  s.domain = config.feed == dem::WallFeed::reservoir ? "paper_reservoir" : "minimal";
  s.wall_seconds = wall_seconds;
  const dem::MomentumBudget& b = r.budget;
  s.Fn_budget = b.wall_force;
  s.Fn_budget_ci = r.budget_term_ci.wall_force;
  s.budget_residual = s.Fn != 0.0 ? (s.Fn - s.Fn_budget) / s.Fn : 0.0;
  s.Fn_budget_paper = r.budget_paper.wall_force;
  s.Fn_budget_paper_ci = r.budget_paper_ci;
  s.budget_residual_paper = s.Fn != 0.0 ? (s.Fn - s.Fn_budget_paper) / s.Fn : 0.0;
  s.S1_x = r.s1_x;
  s.L_influence = r.influence.length;
  s.L_dead_zone = r.dead_zone_length;
  s.dead_zone_area = r.dead_zone_area;
  s.beta_in = b.beta_in, s.k_in = b.k_in, s.beta_out = b.beta_out, s.k_out = b.k_out;
  s.mu_dead_zone = r.mu_dead_zone;
  s.mu_influence_zone = r.mu_influence_zone;
  s.h2_normal = r.h2_normal;
  s.h1_channel = r.channel_flow.h;
  s.u1_channel = r.channel_flow.u;
  s.q_channel = r.channel_flow.mass_flux;
  s.q_control = s.rho1 * s.u1 * s.h1;
  s.h_undisturbed = r.h_undisturbed;
  s.inlet_reached = r.influence_reached_inlet || r.influence.inlet_reached ? 1.0 : 0.0;
  s.seeds = 1.0;
  s.L_channel = r.channel_upstream;
  s.grains_absorbed = static_cast<double>(r.grains_absorbed);
  s.budget_flux_in = b.flux_in, s.budget_stress_in = b.stress_in;
  s.budget_flux_out = b.flux_out, s.budget_stress_out = b.stress_out;
  s.budget_weight = b.weight, s.budget_basal_shear = b.basal_shear, s.budget_momentum_change = b.momentum_change;
  s.budget_bed_normal_load = b.bed_normal_load, s.budget_weight_normal = b.weight_normal, s.budget_mass = b.mass;
  return s;
}

std::vector<double> moving_average(const std::vector<double>& t, const std::vector<double>& y, double window) {
  std::vector<double> out(y.size(), 0.0);
  double sum = 0.0;
  std::size_t first = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    sum += y[k];
    while (t[k] - t[first] >= window - 1e-12) sum -= y[first++];
    out[k] = sum / static_cast<double>(k - first + 1);
  }
  return out;
}

namespace {

// The measured momentum budget term by term (/budget, /budget_paper) and the stress fields (/stress).
void write_budget(Hdf5Writer& h5, const dem::WallResult& r) {
  if (r.grid.x.count == 0) return;
  for (int paper = 0; paper < 2; ++paper) {
    const dem::MomentumBudget& b = paper ? r.budget_paper : r.budget;
    const std::string g = paper ? "/budget_paper" : "/budget";
    const std::pair<const char*, double> terms[] = {
        {"flux_in", b.flux_in},       {"stress_in", b.stress_in},         {"flux_out", b.flux_out},
        {"stress_out", b.stress_out}, {"weight", b.weight},               {"basal_shear", b.basal_shear},
        {"momentum_change", b.momentum_change}, {"bed_normal_load", b.bed_normal_load},
        {"weight_normal", b.weight_normal},     {"wall_force", b.wall_force},
        {"wall_force_sampled", b.wall_force_sampled}};
    for (const auto& [name, v] : terms) {
      h5.set_attribute(g, name, v);
      h5.set_attribute(g, std::string(name) + "_unit", "N/m");
    }
    if (!paper) {
      const dem::MomentumBudget& c = r.budget_term_ci;
      const std::pair<const char*, double> cis[] = {
          {"flux_in_ci", c.flux_in},       {"stress_in_ci", c.stress_in}, {"flux_out_ci", c.flux_out},
          {"stress_out_ci", c.stress_out}, {"weight_ci", c.weight},       {"basal_shear_ci", c.basal_shear},
          {"momentum_change_ci", c.momentum_change}, {"bed_normal_load_ci", c.bed_normal_load}};
      for (const auto& [name, v] : cis) h5.set_attribute(g, name, v);
    }
    h5.set_attribute(g, "wall_force_ci", paper ? r.budget_paper_ci : r.budget_term_ci.wall_force);
    h5.set_attribute(g, "wall_force_sampled_ci", r.budget_term_ci.wall_force_sampled);
    h5.set_attribute(g, "mass_kg_m", b.mass);
    h5.set_attribute(g, "k_in", b.k_in);
    h5.set_attribute(g, "beta_in", b.beta_in);
    h5.set_attribute(g, "k_out", b.k_out);
    h5.set_attribute(g, "beta_out", b.beta_out);
    h5.set_attribute(g, "S1_x_m", paper ? r.s1_paper_x : r.s1_x);
    if (!paper) h5.set_attribute(g, "S1_first_x_m", r.s1_first_x);
    h5.set_attribute(g, "blocks", static_cast<long long>(r.budget_blocks));
  }
  const std::size_t nx = r.grid.x.count, nz = r.grid.z.count;
  std::vector<double> x, z;
  for (std::size_t ix = 0; ix < nx; ++ix) x.push_back(r.fields.x.size() == nx ? r.fields.x[ix] : 0.0);
  for (std::size_t iz = 0; iz < nz; ++iz) z.push_back(r.fields.z.size() == nz ? r.fields.z[iz] : 0.0);
  h5.write_dataset("/stress/x", x, "m", "cell centres, relative to the wall (the /fields grid)");
  h5.write_dataset("/stress/z", z, "m", "cell centres above the bed");
  const dem::GridFields& f = r.grid_fields;
  const dem::GridFields& ci = r.grid_fields_ci;
  h5.write_matrix("/stress/phi_2d", nz, nx, f.phi_2d, "1", "[iz][ix] area-weighted 2D volume fraction");
  h5.write_matrix("/stress/density", nz, nx, f.density, "kg/m^3", "[iz][ix]");
  const std::tuple<const char*, const std::vector<double>*, const std::vector<double>*, const char*> stresses[] = {
      {"sigma_xx", &f.sigma_xx, &ci.sigma_xx, "[iz][ix] contact + kinetic, compressive positive"},
      {"sigma_zz", &f.sigma_zz, &ci.sigma_zz, "[iz][ix] contact + kinetic, compressive positive"},
      {"tau_xz", &f.tau_xz, &ci.tau_xz, "[iz][ix] downslope shear, contact + kinetic"},
      {"rho_ux_ux", &f.momentum_flux_xx, &ci.momentum_flux_xx, "[iz][ix] <rho v_x v_x>"},
      {"rho_ux_uz", &f.momentum_flux_xz, &ci.momentum_flux_xz, "[iz][ix] <rho v_x v_z>"}};
  for (const auto& [name, mean, half_width, what] : stresses) {
    h5.write_matrix(std::string("/stress/") + name, nz, nx, *mean, "Pa", what);
    h5.write_matrix(std::string("/stress/") + name + "_ci", nz, nx, *half_width, "Pa", "95 % half-width over the blocks");
  }
  h5.write_dataset("/stress/surface_height", r.grid_surface, "m", "free surface above the bed, per column");
  if (!r.wall_free_surface.empty())
    h5.write_dataset("/stress/surface_height_wall_free", r.wall_free_surface, "m",
                     "free surface above the bed without the wall (the reservoir feed's control phase), per column");
}

}  // namespace

WallFiles write_wall_outputs(const dem::WallConfig& config, const dem::WallResult& r, const dem::Grains& grains,
                             double time, double wall_seconds, const std::filesystem::path& folder, bool particles,
                             const Provenance& provenance) {
  WallFiles files{folder / "wall.h5", {}, {}};
  const WallSummary s = wall_summary(config, r, wall_seconds);
  Hdf5Writer h5(files.results);
  write_provenance(h5, provenance);
  h5.set_attribute("/", "schema", "wallforce.dem_wall");
  h5.set_attribute("/", "schema_version", 1.0);
  for (const WallSummaryField& f : wall_summary_fields()) {
    h5.set_attribute("/result", f.name, s.*f.member);
    h5.set_attribute("/result", std::string(f.name) + "_unit", f.unit);
  }
  h5.set_attribute("/result", "steady_reached", static_cast<long long>(s.steady_reached));
  h5.set_attribute("/result", "domain", s.domain);
  h5.set_attribute("/result", "finished", static_cast<long long>(r.finished));
  h5.set_attribute("/result", "control_steady_reached", static_cast<long long>(r.incoming.steady_reached));
  h5.set_attribute("/result", "influence_reached_inlet", static_cast<long long>(r.influence_reached_inlet));
  h5.set_attribute("/result", "channel_upstream_m", r.channel_upstream);
  h5.set_attribute("/result", "upstream_estimate_m", r.upstream_estimate);
  h5.set_attribute("/result", "steady_time_s", r.steady_time);
  h5.set_attribute("/result", "Fn_se", r.normal_force.standard_error);
  h5.set_attribute("/result", "Ft_se", r.tangential_force.standard_error);
  h5.set_attribute("/result", "F0_hydro", 0.5 * s.rho1 * config.control.gravity *
                                              std::cos(config.control.slope_deg * M_PI / 180.0) * s.h1 * s.h1);
  h5.set_attribute("/result", "F0_dyn", 0.5 * s.rho1 * s.u1 * s.u1 * s.h1);
  h5.set_attribute("/result", "u1_se", r.incoming.u1_se);
  h5.set_attribute("/result", "h1_se", r.incoming.h1_se);
  h5.set_attribute("/result", "I_se", r.incoming.inertial_number_se);
  h5.set_attribute("/result", "dead_zone_area_m2", r.dead_zone_area);
  h5.set_attribute("/result", "dead_zone_height_m", r.dead_zone_height);
  h5.set_attribute("/result", "alpha_zm_area_deg", r.alpha_zm_area_deg);
  h5.set_attribute("/result", "max_ratio_mean", r.max_ratio_mean);
  h5.set_attribute("/result", "max_ratio_std", r.max_ratio_std);
  h5.set_attribute("/result", "max_ratio_median", r.max_ratio_median);
  h5.set_attribute("/result", "max_ratio_p95", r.max_ratio_p95);
  h5.set_attribute("/result", "initial_grains", static_cast<long long>(r.initial_grains));
  h5.set_attribute("/result", "grains_in", static_cast<long long>(r.grains_in));
  h5.set_attribute("/result", "grains_out", static_cast<long long>(r.grains_out));
  h5.set_attribute("/result", "grains_absorbed", static_cast<long long>(r.grains_absorbed));
  h5.set_attribute("/result", "grains_held", static_cast<long long>(r.grains_held));
  h5.set_attribute("/result", "inflow_grains", static_cast<long long>(r.inflow_grains));
  h5.set_attribute("/result", "base_grains", static_cast<long long>(r.base_grains));
  h5.set_attribute("/result", "collision_time_over_dt", r.collision_time_over_dt);
  // Only a call that stepped measures a speed (a finished run resumed only rewrites its files).
  if (r.particle_steps_per_second > 0.0)
    h5.set_attribute("/result", "particle_steps_per_second", r.particle_steps_per_second);

  const dem::WallSeries& ser = r.series;
  h5.write_dataset("/series/time", ser.time, "s", "end of each force interval (wall phase)");
  h5.write_dataset("/series/Fn", ser.normal, "N/m", "normal force per unit width, mean over the interval (Eq. 7)");
  h5.write_dataset("/series/Ft", ser.tangential, "N/m", "tangential force per unit width, + away from the bed");
  h5.write_dataset("/series/Fn_moving_0p02s", moving_average(ser.time, ser.normal, 0.02), "N/m", "trailing 0.02 s");
  h5.write_dataset("/series/Fn_moving_0p1s", moving_average(ser.time, ser.normal, 0.1), "N/m", "trailing 0.1 s");
  h5.write_dataset("/series/Ft_moving_0p02s", moving_average(ser.time, ser.tangential, 0.02), "N/m", "trailing 0.02 s");
  h5.write_dataset("/series/Ft_moving_0p1s", moving_average(ser.time, ser.tangential, 0.1), "N/m", "trailing 0.1 s");
  h5.write_dataset("/series/max_ratio", ser.max_ratio, "1", "f_max / Fn(t) at the record instant (Fig. 4b)");
  h5.write_dataset("/series/contacts", ser.contacts, "1", "wall contacts at the record instant");
  h5.write_dataset("/samples/time", r.samples.time, "s");
  h5.write_dataset("/samples/held", r.samples.held, "1", "free grains in the channel");
  h5.write_dataset("/samples/kinetic_energy", r.samples.kinetic_energy, "J", "per held grain");

  const dem::WallFields& f = r.fields;
  h5.write_dataset("/fields/x", f.x, "m", "cell centres, relative to the wall (negative upstream)");
  h5.write_dataset("/fields/z", f.z, "m", "cell centres above the bed");
  h5.write_matrix("/fields/phi_2d", f.nz, f.nx, f.phi_2d, "1", "[iz][ix] time-averaged 2D volume fraction");
  h5.write_matrix("/fields/velocity_x", f.nz, f.nx, f.velocity_x, "m/s", "[iz][ix] mass-weighted mean");
  h5.write_matrix("/fields/velocity_z", f.nz, f.nx, f.velocity_z, "m/s", "[iz][ix] mass-weighted mean");
  h5.write_matrix("/fields/dead", f.nz, f.nx, f.dead, "1", "[iz][ix] 1 in the dead zone (|<v>| < v_t)");
  h5.write_dataset("/fields/surface_height", f.surface_height, "m", "free surface above the bed, per column");
  h5.write_dataset("/fields/dead_height", f.dead_height, "m", "dead-zone top above the bed, per column");
  h5.write_dataset("/basal/x", f.basal_x, "m", "bin centres, relative to the wall");
  h5.write_dataset("/basal/friction", f.basal_friction, "1", "tau_xy / sigma_yy on the base (Fig. 7a)");
  h5.write_dataset("/basal/shear_stress", f.basal_shear_stress, "Pa");
  h5.write_dataset("/basal/normal_stress", f.basal_normal_stress, "Pa");
  h5.write_dataset("/basal/friction_fit", f.friction_fit, "1",
                   "P_mu coefficients, lowest power first, in xi = x / L over [-L, 0); mu_zm = P_mu(-1/3)");
  write_budget(h5, r);
  h5.commit();
  if (particles) {
    const ParticleFiles p = write_particle_snapshot(grains, time, folder, "along the flow (channel engine coordinate)",
                                                    provenance);
    files.particles = p.h5;
    files.xdmf = p.xdmf;
  }
  return files;
}

namespace {

// Cf. Figs. 3 and 5: the time-averaged free surface over the whole channel, the dead zone's outline as
// measured, the wall, and the two control volumes' upstream sections (S1 in undisturbed flow, S1 = -L).
Figure wall_geometry_figure(const dem::WallResult& r, const std::filesystem::path& folder) {
  const double H = r.wall_height;
  const std::string theta = fmt::format("{:g}", r.theta_deg);
  const double unit = r.grid.x.width;  // the grid's cell: one grain diameter by default
  Figure f{folder / "flow_geometry.png",
           "Free surface, dead zone and control volumes, theta = " + theta + " deg (cf. Figs. 3, 5)",
           "x / cell (wall at 0)", "height above the bed / cell", false, false, {r.s1_x / unit, r.s1_paper_x / unit},
           {}, "below"};
  std::vector<double> x, surface, dead, wall_free;
  for (std::size_t ix = 0; ix < r.grid_surface.size() && ix < r.fields.x.size(); ++ix) {
    x.push_back(r.fields.x[ix] / unit);
    surface.push_back(r.grid_surface[ix] / unit);
    dead.push_back(ix < r.fields.dead_height.size() ? r.fields.dead_height[ix] / unit : 0.0);
    if (ix < r.wall_free_surface.size()) wall_free.push_back(r.wall_free_surface[ix] / unit);
  }
  f.series.emplace_back("free surface (phi_2D at half its bulk value)", x, surface, "lines lw 2");
  f.series.emplace_back("dead zone top (|<v>| < 0.05 u_1)", x, dead, "steps lw 2");
  if (wall_free.size() == x.size() && !x.empty())
    f.series.emplace_back("free surface without the wall (control phase)", x, wall_free, "lines dashtype 4");
  else if (!x.empty()) {
    f.series.emplace_back("h_1 of the control flow", std::vector<double>{x.front(), x.back()},
                          std::vector<double>(2, r.incoming.h1 / unit), "lines dashtype 2");
    if (r.h_undisturbed != r.incoming.h1)
      f.series.emplace_back("the channel's own uniform depth (the influence zone's reference)",
                            std::vector<double>{x.front(), x.back()}, std::vector<double>(2, r.h_undisturbed / unit),
                            "lines dashtype 5");
  }
  f.series.emplace_back("wall", std::vector<double>{0.0, 0.0}, std::vector<double>{0.0, H / unit}, "lines lw 4 lc rgb 'black'");
  f.series.emplace_back("S2 (above the wall)", std::vector<double>{0.0, 0.0},
                        std::vector<double>{H / unit, (H + r.h2) / unit}, "lines lw 2 dashtype 3");
  // The dashed verticals: S1 in undisturbed flow (the budget's) and S1 = -L (the paper's control volume).
  return f;
}

// The measured budget of the control volume from S1 in undisturbed flow to the wall, term by term (N/m):
// Fn = flux_in + stress_in - flux_out - stress_out + weight + basal_shear - momentum_change.
Figure wall_budget_figure(const dem::WallResult& r, const std::filesystem::path& folder) {
  const dem::MomentumBudget& b = r.budget;
  const std::string theta = fmt::format("{:g}", r.theta_deg);
  Figure f{folder / "budget.png", "Momentum budget, S1 in undisturbed flow to the wall, theta = " + theta + " deg",
           "term", "contribution to F_n (N/m)", false, false, {}, {}, "outside right top"};
  const std::pair<const char*, double> terms[] = {{"momentum flux in at S1", b.flux_in},
                                                  {"normal stress at S1", b.stress_in},
                                                  {"momentum flux out at S2 (minus)", -b.flux_out},
                                                  {"normal stress at S2 (minus)", -b.stress_out},
                                                  {"weight along the slope", b.weight},
                                                  {"basal shear", b.basal_shear},
                                                  {"momentum change (minus)", -b.momentum_change}};
  double k = 1.0;
  for (const auto& [name, v] : terms) {
    f.series.emplace_back(name, std::vector<double>{k}, std::vector<double>{v}, "impulses lw 14");
    k += 1.0;
  }
  FigureSeries sum("sum: F_n of the budget (95 % CI)", std::vector<double>{k + 0.5}, std::vector<double>{b.wall_force},
                   "yerrorbars pt 7 ps 2");
  sum.y_error = {r.budget_term_ci.wall_force};
  f.series.push_back(sum);
  FigureSeries fn("F_n measured on the wall (95 % CI)", std::vector<double>{k + 1.5},
                  std::vector<double>{r.normal_force.mean}, "yerrorbars pt 5 ps 2");
  fn.y_error = {r.normal_force_ci};
  f.series.push_back(fn);
  f.series.emplace_back("", std::vector<double>{0.0, k + 2.5}, std::vector<double>{0.0, 0.0}, "lines lc rgb 'black'");
  return f;
}

}  // namespace

std::vector<std::filesystem::path> write_wall_run_plots(const dem::WallResult& r, const std::filesystem::path& folder,
                                                        std::string& warning) {
  const dem::WallSeries& s = r.series;
  if (!r.finished || s.time.empty()) {
    warning = "the run has not averaged yet";
    return {};
  }
  const double t_end = s.time.back(), t_start = std::max(r.steady_time, t_end - 0.4);
  const std::vector<double> fn_02 = moving_average(s.time, s.normal, 0.02), fn_10 = moving_average(s.time, s.normal, 0.1);
  const std::vector<double> ft_02 = moving_average(s.time, s.tangential, 0.02);
  std::vector<double> t, fn, ft, a, b, c, ratio;
  for (std::size_t k = 0; k < s.time.size(); ++k) {
    if (s.time[k] < t_start) continue;
    t.push_back(s.time[k]);
    fn.push_back(s.normal[k]);
    ft.push_back(s.tangential[k]);
    a.push_back(fn_02[k]);
    b.push_back(fn_10[k]);
    c.push_back(ft_02[k]);
    ratio.push_back(s.max_ratio[k]);
  }
  const std::string theta = fmt::format("{:g}", r.theta_deg);
  Figure force{folder / "force_series.png", "Force on the wall, theta = " + theta + " deg (cf. Fig. 4a)", "time (s)",
               "force per unit width (N/m)", false, false, {}, {}, "outside right top"};
  force.series.emplace_back("F_n, 2e-4 s means", t, fn, "lines lc rgb '#999999'");
  force.series.emplace_back("F_t, 2e-4 s means", t, ft, "lines lc rgb '#cccccc'");
  force.series.emplace_back("F_n, 0.02 s moving average", t, a, "lines lw 2");
  force.series.emplace_back("F_n, 0.1 s moving average", t, b, "lines lw 3");
  force.series.emplace_back("F_t, 0.02 s moving average", t, c, "lines lw 2 dashtype 2");
  Figure share{folder / "max_ratio.png", "Largest contact's share of F_n, theta = " + theta + " deg (cf. Fig. 4b)",
               "time (s)", "f_n^{max} / F_n(t)", false, false, {}, {}, "inside right top"};
  share.series.emplace_back("at each record", t, ratio, "lines");
  std::vector<Figure> figures{force, share};
  if (r.grid.x.count > 0) {
    figures.push_back(wall_geometry_figure(r, folder));
    figures.push_back(wall_budget_figure(r, folder));
  }
  if (!render_figures(figures, warning)) return {};
  std::vector<std::filesystem::path> pngs;
  for (const Figure& f : figures) pngs.push_back(f.png);
  return pngs;
}

WallSummary read_wall_summary(const std::filesystem::path& path) {
  const Hdf5Reader h5(path);
  if (h5.read_string_attribute("/", "schema").value_or("") != "wallforce.dem_wall")
    throw InputError("file '" + path.string() + "' is not a wallforce DEM wall result");
  WallSummary s;
  for (const WallSummaryField& f : wall_summary_fields()) {
    std::optional<double> v = h5.read_double_attribute("/result", f.name);
    if (!v && *f.budget_attribute && h5.exists("/budget")) v = h5.read_double_attribute("/budget", f.budget_attribute);
    if (!v && !f.required) continue;
    if (!v) throw InputError("wall result '" + path.string() + "' lacks /result attribute " + f.name);
    s.*f.member = *v;
  }
  s.steady_reached = h5.read_double_attribute("/result", "steady_reached").value_or(0.0) != 0.0;
  s.domain = h5.read_string_attribute("/result", "domain").value_or("minimal");
  return s;
}

std::string wall_run_json(const WallSummary& s, const dem::WallResult& r) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(wall_summary_json(s));
  if (r.grid.x.count == 0) return j.dump(2);
  for (int paper = 0; paper < 2; ++paper) {
    const dem::MomentumBudget& b = paper ? r.budget_paper : r.budget;
    nlohmann::ordered_json t;
    t["S1_x"] = paper ? r.s1_paper_x : r.s1_x;
    if (!paper) t["S1_first_x"] = r.s1_first_x;
    t["flux_in"] = b.flux_in, t["stress_in"] = b.stress_in;
    t["flux_out"] = b.flux_out, t["stress_out"] = b.stress_out;
    t["weight"] = b.weight, t["basal_shear"] = b.basal_shear, t["momentum_change"] = b.momentum_change;
    t["wall_force"] = b.wall_force, t["wall_force_ci"] = paper ? r.budget_paper_ci : r.budget_term_ci.wall_force;
    t["wall_force_sampled"] = b.wall_force_sampled, t["wall_force_sampled_ci"] = r.budget_term_ci.wall_force_sampled;
    t["bed_normal_load"] = b.bed_normal_load, t["weight_normal"] = b.weight_normal, t["mass"] = b.mass;
    t["k_in"] = b.k_in, t["beta_in"] = b.beta_in, t["k_out"] = b.k_out, t["beta_out"] = b.beta_out;
    if (!paper) {
      const dem::MomentumBudget& c = r.budget_term_ci;
      t["ci"] = {{"flux_in", c.flux_in}, {"stress_in", c.stress_in}, {"flux_out", c.flux_out},
                 {"stress_out", c.stress_out}, {"weight", c.weight}, {"basal_shear", c.basal_shear},
                 {"momentum_change", c.momentum_change}, {"bed_normal_load", c.bed_normal_load}};
    }
    j[paper ? "budget_paper" : "budget"] = t;
  }
  return j.dump(2);
}

std::string wall_summary_json(const WallSummary& s) {
  nlohmann::ordered_json j;
  for (const WallSummaryField& f : wall_summary_fields()) {
    if (std::string(f.name) == "averaging_time_s") j["steady_reached"] = s.steady_reached;
    if (std::string(f.name) == "wall_seconds") j["domain"] = s.domain;
    if (std::string(f.name) == "grains")
      j["grains"] = static_cast<long long>(s.grains);
    else
      j[f.name] = s.*f.member;
  }
  return j.dump(2);
}

}  // namespace wallforce
