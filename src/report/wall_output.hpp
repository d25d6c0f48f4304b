#pragma once
// Files and summary of a DEM wall run: wall.h5 (schema "wallforce.dem_wall" version 1, docs/hdf5_schema.md)
// with the summary as scalar attributes of /result (the same names as the JSON), the force series and
// their moving averages (0.02 s, 0.1 s: Fig. 4a), f_max/Fn (Fig. 4b), the x-z fields, dead zone, free
// surface and basal friction profile (Fig. 7a); a particle snapshot particles.h5/.xdmf for ParaView; and the
// JSON of `wallforce dem wall --json`.
#include <filesystem>
#include <string>
#include <vector>

#include "dem/wall/wall_runner.hpp"
#include "core/provenance.hpp"

namespace wallforce {

/// The summary of a wall run: exactly the fields of the --json object and of /result's attributes.
/// Forces are per unit width (N/m): the sum of per-contact forces divided by the out-of-plane thickness of
/// the monolayer (d for spheres moving in a plane, 1 m for disks); *_ci are half-widths of the 95 % CI.
struct WallSummary {
  double theta_deg = 0.0, H = 0.0, h1 = 0.0, u1 = 0.0, phi1 = 0.0, rho1 = 0.0, I = 0.0, Fr = 0.0;
  double Fn = 0.0, Fn_ci = 0.0, Ft = 0.0, Ft_ci = 0.0;
  double L = 0.0, alpha_zm_deg = 0.0, alpha_sl_deg = 0.0, alpha_deg = 0.0, h2 = 0.0, mu_zm = 0.0;
  bool steady_reached = false;
  double averaging_time_s = 0.0;
  double grains = 0.0;
  std::string domain = "minimal";  // or "paper_reservoir" (wall_dem.feed = "reservoir")
  double wall_seconds = 0.0;
  // The measured momentum budget (issue 15; 0 in files written before it): Fn as the control volume from S1 in
  // undisturbed flow to the wall gives it, its 95 % CI, the relative residual (Fn - Fn_budget) / Fn; the same
  // with S1 = -L (the paper's control volume, Eqs. 9-16); the geometry the models need.
  double Fn_budget = 0.0, Fn_budget_ci = 0.0, budget_residual = 0.0;
  double Fn_budget_paper = 0.0, Fn_budget_paper_ci = 0.0, budget_residual_paper = 0.0;
  double S1_x = 0.0, L_influence = 0.0, L_dead_zone = 0.0, dead_zone_area = 0.0;
  double beta_in = 0.0, k_in = 0.0, beta_out = 0.0, k_out = 0.0;
  double mu_dead_zone = 0.0, mu_influence_zone = 0.0, h2_normal = 0.0;
  double h1_channel = 0.0, u1_channel = 0.0, q_channel = 0.0, q_control = 0.0;
  // m, the depth L_influence is measured against: h1, or the channel's own uniform flow (0: the reservoir's
  // wall-free surface is the reference, or a file written before 24 Dec 2026)
  double h_undisturbed = 0.0;
  double inlet_reached = 0.0, seeds = 1.0;
  double L_channel = 0.0;  // m, the channel upstream of the wall
  double grains_absorbed = 0.0;  // channel grains the feed's ghosts pressed into, absorbed at the inlet
  double Fn_seed_spread = 0.0;  // N/m, half the range of Fn over the seeds merged (0 for one run)
  // The measured budget's terms (dem/wall/momentum_budget.hpp; N/m, mass kg/m), so that a sweep file and the
  // comparator carry them: Fn_budget = flux_in + stress_in - flux_out - stress_out + weight + basal_shear
  // - momentum_change.
  double budget_flux_in = 0.0, budget_stress_in = 0.0, budget_flux_out = 0.0, budget_stress_out = 0.0;
  double budget_weight = 0.0, budget_basal_shear = 0.0, budget_momentum_change = 0.0;
  double budget_bed_normal_load = 0.0, budget_weight_normal = 0.0, budget_mass = 0.0;
};

/// The numeric fields of WallSummary in JSON order with their units (steady_reached as 0/1; domain apart).
struct WallSummaryField {
  const char* name;
  const char* unit;
  double WallSummary::*member;
  bool required = true;  // false: absent from files written before it (read as 0)
  // Where a file written before the field was in /result holds it: this attribute of /budget (empty: none).
  const char* budget_attribute = "";
};
const std::vector<WallSummaryField>& wall_summary_fields();

WallSummary wall_summary(const dem::WallConfig& config, const dem::WallResult& result, double wall_seconds);

struct WallFiles {
  std::filesystem::path results, particles, xdmf;
};

/// Writes wall.h5 and, when `particles`, the snapshot of the channel's grains.
WallFiles write_wall_outputs(const dem::WallConfig& config, const dem::WallResult& result, const dem::Grains& grains,
                             double time, double wall_seconds, const std::filesystem::path& folder, bool particles,
                             const Provenance& provenance);

/// Figs. 4a and 4b of one run beside its wall.h5: force_series.png (interval means of Fn and Ft over the last
/// 0.4 s of averaging with their 0.02 s and 0.1 s moving averages) and max_ratio.png (f_max / Fn(t)). Returns
/// the PNGs drawn (none, with `warning` set, without gnuplot or before averaging).
std::vector<std::filesystem::path> write_wall_run_plots(const dem::WallResult& result,
                                                        const std::filesystem::path& folder, std::string& warning);

/// The summary read back from a wall.h5 (InputError if the file is not one).
WallSummary read_wall_summary(const std::filesystem::path& results_file);

std::string wall_summary_json(const WallSummary& summary);
/// `wallforce dem wall --json`: the summary and the two budgets term by term (objects "budget", "budget_paper").
std::string wall_run_json(const WallSummary& summary, const dem::WallResult& result);

/// Trailing moving average over `window` seconds of a series sampled at times t.
std::vector<double> moving_average(const std::vector<double>& t, const std::vector<double>& y, double window);

}  // namespace wallforce
