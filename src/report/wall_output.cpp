#include "src/report/wall_output.hpp"

#include <cmath>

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
  h5.commit();
  if (particles) {
    const ParticleFiles p = write_particle_snapshot(grains, time, folder, "along the flow (channel engine coordinate)",
                                                    provenance);
    files.particles = p.h5;
    files.xdmf = p.xdmf;
  }
  return files;
}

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
  if (!render_figures({force, share}, warning)) return {};
  return {force.png, share.png};
}

WallSummary read_wall_summary(const std::filesystem::path& path) {
  const Hdf5Reader h5(path);
  if (h5.read_string_attribute("/", "schema").value_or("") != "wallforce.dem_wall")
    throw InputError("file '" + path.string() + "' is not a wallforce DEM wall result");
  WallSummary s;
  for (const WallSummaryField& f : wall_summary_fields()) {
    const std::optional<double> v = h5.read_double_attribute("/result", f.name);
    if (!v) throw InputError("wall result '" + path.string() + "' lacks /result attribute " + f.name);
    s.*f.member = *v;
  }
  s.steady_reached = h5.read_double_attribute("/result", "steady_reached").value_or(0.0) != 0.0;
  s.domain = h5.read_string_attribute("/result", "domain").value_or("minimal");
  return s;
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
