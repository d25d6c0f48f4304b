#include "src/scene/dem_scene.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace wallforce {

void declare_dem_scene_keys(SceneSchema& s) {
  s.real("dem.time_step_s", "s", 4e-6, Range::positive(),
         "DEM time step (paper: 4e-6 s); must resolve the binary collision time, the run states t_c/dt")
      .text("dem.shape", "sphere", {"sphere", "disk"},
            "grains are spheres moving in a plane (the paper) or disks per unit thickness")
      .text("dem.damping", "exact_no_tension", {"exact_no_tension", "tensile_formula"},
            "how the dashpot is set from e: exact for the no-tension law, or the classic tensile formula")
      .text("dem.coulomb_normal", "elastic", {"elastic", "total"},
            "normal force of the Coulomb cap mu N: its elastic part kn delta (the paper), or the total one with "
            "the dashpot (as LAMMPS)")
      .integer("dem.threads", 1, Range::closed(1, 256), "OpenMP threads (results identical for any count)")
      .integer("dem.seed", 1, Range::at_least(0), "random seed of grain sizes, positions and initial velocities")
      .real("dem.skin_over_d", "1", 0.3, Range::positive(), "Verlet skin of the neighbour list, in d")
      .real("dem.max_overlap_ratio", "1", 0.1, Range::open(0.0, 1.0),
            "an overlap above this fraction of the radii sum stops the run (dt or kn do not resolve contacts)")
      .real("dem.checkpoint_interval_s", "s", 60.0, Range::positive(), "wall-clock seconds between checkpoints");
  s.real("chute.length_over_d", "1", 40.0, Range::at_least(10.0), "periodic length of the chute, in d")
      .real("chute.depth_over_d", "1", 20.0, Range::positive(), "target flow depth h/d (when grain_count = 0)")
      .integer("chute.grain_count", 0, Range::at_least(0), "flowing grains; 0: from depth_over_d")
      .real("chute.sample_interval_s", "s", 0.01, Range::positive(), "time between samples of the flow")
      .real("chute.steady_window_s", "s", 0.5, Range::positive(), "window of the steady-state test")
      .real("chute.steady_tolerance", "1", 0.02, Range::positive(),
            "relative drift of the kinetic energy allowed for a steady state")
      .real("chute.max_transient_s", "s", 30.0, Range::at_least(0.0),
            "give up waiting for a steady state after this simulated time")
      .real("chute.averaging_time_s", "s", 5.0, Range::positive(), "simulated time averaged once steady")
      .integer("chute.blocks", 10, Range::at_least(2), "blocks of the block-averaged standard errors")
      .real("chute.bin_width_over_d", "1", 0.5, Range::positive(), "width of the depth-profile bins, in d");
  s.real("wall_dem.height_over_d", "1", 0.0, Range::at_least(0.0),
         "wall height H/d normal to the bed; 0: H = h1 of the control flow (paper)")
      .real("wall_dem.theta_min_deg", "deg", 14.0, Range::open(0.0, 90.0),
            "theta_min of the first estimate L = H / tan(theta - theta_min) (paper: 14 deg); below the slope")
      .real("wall_dem.upstream_factor", "1", 1.5, Range::at_least(1.0),
            "channel upstream of the wall = factor H / tan(theta - theta_min) + margin")
      .real("wall_dem.upstream_margin_over_d", "1", 20.0, Range::at_least(0.0), "margin added to it, in d")
      .real("wall_dem.upstream_min_over_d", "1", 30.0, Range::at_least(5.0), "shortest channel upstream of the wall, in d")
      .real("wall_dem.upstream_max_over_d", "1", 300.0, Range::at_least(5.0),
            "longest channel upstream of the wall, in d (the run warns if the influence zone reaches the inlet)")
      .real("wall_dem.downstream_over_d", "1", 10.0, Range::at_least(2.0),
            "bed beyond the wall, in d; grains past its end are removed (outflow)")
      .real("wall_dem.exchange_interval_s", "s", 2e-4, Range::positive(),
            "time between inflow hand-overs (ghost to free grain) and outflow removals")
      .real("wall_dem.force_interval_s", "s", 2e-4, Range::positive(), "time between wall-force records")
      .real("wall_dem.sample_interval_s", "s", 0.005, Range::positive(), "time between field samples")
      .real("wall_dem.steady_window_s", "s", 0.1, Range::positive(), "window of the steady-state test (Fn and held grains)")
      .real("wall_dem.steady_tolerance", "1", 0.05, Range::positive(), "relative drift allowed for a steady state")
      .real("wall_dem.max_transient_s", "s", 3.0, Range::at_least(0.0), "give up waiting for a steady state after this")
      .real("wall_dem.averaging_time_s", "s", 1.0, Range::positive(), "simulated time averaged once steady")
      .integer("wall_dem.blocks", 10, Range::at_least(2), "blocks of the block-averaged confidence intervals")
      .real("wall_dem.dead_velocity_ratio", "1", 0.05, Range::open(0.0, 1.0),
            "dead zone: cells whose mean speed is below this fraction of u_bar of the control flow (paper: 0.05)")
      .real("wall_dem.cell_over_d", "1", 1.0, Range::positive(), "cell of the x-z field grid, in d")
      .real("wall_dem.basal_bin_over_d", "1", 2.0, Range::positive(), "bin of the basal friction profile, in d")
      .integer("wall_dem.friction_fit_degree", 3, Range::closed(0, 6), "degree of the polynomial P_mu(x) (Fig. 7a)")
      .integer("wall_dem.workers", 0, Range::closed(0, 256), "slopes run at once by wall-sweep; 0: one per core")
      .boolean("wall_dem.particles", true, "write the final particle snapshot (particles.h5 + .xdmf)")
      .text("wall_dem.feed", "periodic_cell", {"periodic_cell", "reservoir"},
            "how the flow is fed: a minimal domain fed by a periodic control-flow cell, or the paper's geometry "
            "(a reservoir emptying into a long channel, [wall_reservoir]; docs/dem_wall.md)");
  s.real("wall_reservoir.length_over_d", "1", 150.0, Range::at_least(10.0), "reservoir length L_r/d (paper: 150)")
      .real("wall_reservoir.aperture_over_d", "1", 35.0, Range::at_least(2.0), "gate aperture H_r/d (paper: 35)")
      .real("wall_reservoir.fill_over_d", "1", 70.0, Range::positive(),
            "height of the dense fill kept in the reservoir, in d (above the aperture)")
      .real("wall_reservoir.channel_over_d", "1", 1700.0, Range::positive(),
            "channel length L_c/d from the gate (paper: 1700); grains past its end are removed")
      .real("wall_reservoir.wall_at_over_d", "1", 900.0, Range::at_least(50.0),
            "wall position from the gate, in d (paper: 900); S1 is measured there before the wall is put in")
      .real("wall_reservoir.section_width_over_d", "1", 20.0, Range::at_least(4.0), "width of the S1 measuring window, in d")
      .real("wall_reservoir.control_max_transient_s", "s", 10.0, Range::at_least(0.0),
            "control phase (no wall): give up waiting for a steady flow at S1 after this simulated time")
      .real("wall_reservoir.control_averaging_time_s", "s", 0.5, Range::positive(),
            "control phase: simulated time over which u1, h1, phi1, I are averaged at S1");
  s.optional_real_list("calibrate.slopes_deg", "deg", Range::open(0.0, 90.0),
                       "slopes of the calibration's chute flows (wallforce calibrate)")
      .optional_real_list("calibrate.depths_over_d", "1", Range::positive(),
                          "target depths h/d of the calibration's chute flows; default [chute.depth_over_d]")
      .text("calibrate.engine", "ours", {"ours", "lammps"},
            "DEM of the chute runs: ours, or LAMMPS (decks exported per run folder, their dump.txt imported; "
            "docs/calibration.md)")
      .integer("calibrate.workers", 0, Range::closed(0, 256), "chute runs at once; 0: one per core")
      .boolean("calibrate.hstop", false,
               "also measure h_stop at hstop.slopes_deg and fit h_stop/d = B (theta_max - theta)/(theta - theta_min)");
  s.optional_real_list("hstop.slopes_deg", "deg", Range::open(0.0, 90.0),
                       "slopes of the h_stop measurement (wallforce dem hstop); default [slope.theta_deg]")
      .real("hstop.depth_min_over_d", "1", 1.0, Range::positive(), "bracket bottom: a layer this thin must stop")
      .real("hstop.depth_max_over_d", "1", 20.0, Range::positive(), "bracket top: a layer this deep must flow")
      .integer("hstop.bisections", 5, Range::closed(1, 30), "bisections of the depth bracket per slope")
      .optional_real("hstop.length_over_d", "1", Range::at_least(10.0),
                     "periodic length of each trial, in d; default chute.length_over_d")
      .optional_real("hstop.max_trial_s", "s", Range::positive(),
                     "simulated time after which a trial that has not stopped counts as flowing; default "
                     "chute.max_transient_s");
}

dem::HstopConfig build_hstop_config(const Scene& scene, double theta_deg) {
  dem::HstopConfig h;
  h.chute = build_chute_config(scene);
  h.chute.slope_deg = theta_deg;
  h.depth_min_over_d = scene.real("hstop.depth_min_over_d");
  h.depth_max_over_d = scene.real("hstop.depth_max_over_d");
  if (!(h.depth_max_over_d > h.depth_min_over_d))
    scene.fail("hstop.depth_max_over_d", "must exceed hstop.depth_min_over_d");
  h.bisections = static_cast<int>(scene.integer("hstop.bisections"));
  if (scene.has("hstop.length_over_d")) h.chute.length_over_d = scene.real("hstop.length_over_d");
  if (scene.has("hstop.max_trial_s")) h.chute.max_transient = scene.real("hstop.max_trial_s");
  return h;
}

std::vector<double> hstop_slopes(const Scene& scene) {
  return scene.has("hstop.slopes_deg") ? scene.real_list("hstop.slopes_deg")
                                       : std::vector<double>{scene.real("slope.theta_deg")};
}

dem::ChuteConfig build_chute_config(const Scene& scene) {
  dem::ChuteConfig c;
  c.material.diameter = scene.real("material.d_m");
  c.material.polydispersity = scene.real("material.polydispersity");
  c.material.density = scene.real("material.rho_p_kg_m3");
  c.material.shape = scene.text("dem.shape") == "sphere" ? dem::GrainShape::sphere : dem::GrainShape::disk;
  c.contact.normal_stiffness = scene.real("material.kn_N_m");
  c.contact.tangential_ratio = scene.real("material.kt_over_kn");
  c.contact.restitution = scene.real("material.restitution");
  c.contact.friction = scene.real("material.friction_coefficient");
  c.contact.damping = scene.text("dem.damping") == "exact_no_tension" ? dem::DampingCalibration::exact_no_tension
                                                                     : dem::DampingCalibration::tensile_formula;
  c.contact.coulomb_normal =
      scene.text("dem.coulomb_normal") == "total" ? dem::CoulombNormal::total : dem::CoulombNormal::elastic;
  c.time_step = scene.real("dem.time_step_s");
  c.slope_deg = scene.real("slope.theta_deg");
  c.gravity = scene.real("slope.gravity_m_s2");
  c.length_over_d = scene.real("chute.length_over_d");
  c.depth_over_d = scene.real("chute.depth_over_d");
  c.grain_count = static_cast<std::uint64_t>(scene.integer("chute.grain_count"));
  c.seed = static_cast<std::uint64_t>(scene.integer("dem.seed"));
  c.skin_over_d = scene.real("dem.skin_over_d");
  c.max_overlap_ratio = scene.real("dem.max_overlap_ratio");
  c.threads = static_cast<int>(scene.integer("dem.threads"));
  c.sample_interval = scene.real("chute.sample_interval_s");
  c.steady_window = scene.real("chute.steady_window_s");
  c.steady_tolerance = scene.real("chute.steady_tolerance");
  c.max_transient = scene.real("chute.max_transient_s");
  c.averaging_time = scene.real("chute.averaging_time_s");
  c.blocks = static_cast<std::uint64_t>(scene.integer("chute.blocks"));
  c.bin_width_over_d = scene.real("chute.bin_width_over_d");
  // Block averaging needs at least one sample per block, or the means and errors are empty.
  const double samples = c.averaging_time / c.sample_interval;
  if (samples < static_cast<double>(c.blocks))
    scene.fail("chute.averaging_time_s", fmt::format("holds {:.0f} samples of chute.sample_interval_s = {:g} s, fewer "
                                                     "than chute.blocks = {}; allowed: averaging_time_s >= {:g} s",
                                                     std::floor(samples), c.sample_interval, c.blocks,
                                                     static_cast<double>(c.blocks) * c.sample_interval));
  try {
    dem::chute_validate(c);  // cross-key checks: the time-step stability limit, e with the damping law
  } catch (const std::invalid_argument& e) {
    // The library names its own option; the scene user sets it as dem.damping.
    std::string message = e.what();
    const std::string option = "DampingCalibration::tensile_formula";
    if (const auto at = message.find(option); at != std::string::npos)
      message.replace(at, option.size(), "dem.damping = \"tensile_formula\"");
    throw InputError(scene.source() + ": DEM parameters (material, dem, chute tables): " + message);
  }
  return c;
}

dem::WallConfig build_wall_dem_config(const Scene& scene) {
  dem::WallConfig w;
  w.control = build_chute_config(scene);
  w.wall_height_over_d = scene.real("wall_dem.height_over_d");
  w.theta_min_deg = scene.real("wall_dem.theta_min_deg");
  w.upstream_factor = scene.real("wall_dem.upstream_factor");
  w.upstream_margin_over_d = scene.real("wall_dem.upstream_margin_over_d");
  w.upstream_min_over_d = scene.real("wall_dem.upstream_min_over_d");
  w.upstream_max_over_d = scene.real("wall_dem.upstream_max_over_d");
  w.downstream_over_d = scene.real("wall_dem.downstream_over_d");
  w.exchange_interval = scene.real("wall_dem.exchange_interval_s");
  w.force_interval = scene.real("wall_dem.force_interval_s");
  w.sample_interval = scene.real("wall_dem.sample_interval_s");
  w.steady_window = scene.real("wall_dem.steady_window_s");
  w.steady_tolerance = scene.real("wall_dem.steady_tolerance");
  w.max_transient = scene.real("wall_dem.max_transient_s");
  w.averaging_time = scene.real("wall_dem.averaging_time_s");
  w.blocks = static_cast<std::uint64_t>(scene.integer("wall_dem.blocks"));
  w.dead_velocity_ratio = scene.real("wall_dem.dead_velocity_ratio");
  w.cell_over_d = scene.real("wall_dem.cell_over_d");
  w.basal_bin_over_d = scene.real("wall_dem.basal_bin_over_d");
  w.friction_fit_degree = static_cast<int>(scene.integer("wall_dem.friction_fit_degree"));
  w.feed = scene.text("wall_dem.feed") == "reservoir" ? dem::WallFeed::reservoir : dem::WallFeed::periodic_cell;
  dem::ReservoirFeedConfig& r = w.reservoir;
  r.length_over_d = scene.real("wall_reservoir.length_over_d");
  r.aperture_over_d = scene.real("wall_reservoir.aperture_over_d");
  r.fill_over_d = scene.real("wall_reservoir.fill_over_d");
  r.channel_over_d = scene.real("wall_reservoir.channel_over_d");
  r.wall_at_over_d = scene.real("wall_reservoir.wall_at_over_d");
  r.section_width_over_d = scene.real("wall_reservoir.section_width_over_d");
  r.control_max_transient = scene.real("wall_reservoir.control_max_transient_s");
  r.control_averaging_time = scene.real("wall_reservoir.control_averaging_time_s");
  if (!(w.theta_min_deg < w.control.slope_deg))
    scene.fail("wall_dem.theta_min_deg", fmt::format("= {:g} deg must be below slope.theta_deg = {:g} deg: the "
                                                     "estimate L = H / tan(theta - theta_min) needs theta > theta_min",
                                                     w.theta_min_deg, w.control.slope_deg));
  try {
    dem::wall_validate(w);
  } catch (const std::invalid_argument& e) {
    throw InputError(scene.source() + ": DEM wall parameters ([wall_dem], [wall_reservoir] tables, s = seconds): " +
                     e.what());
  }
  return w;
}

double dem_checkpoint_interval(const Scene& scene) { return scene.real("dem.checkpoint_interval_s"); }

}  // namespace wallforce
