#pragma once
// The wall scene's keys, their ranges, and the channel engine's setup. The scene itself (layout, feeds,
// phases), its records and its measures are in dem/wall/; wall_runner.hpp describes it.
#include <cstdint>

#include "dem/chute_scene.hpp"
#include "dem/dem_engine.hpp"
#include "dem/wall/wall_geometry.hpp"

namespace wallforce::dem {

enum class WallFeed { periodic_cell, reservoir };

/// The paper's geometry (a): defaults are the paper's (Sec. II B).
struct ReservoirFeedConfig {
  double length_over_d = 150.0;            // L_r / d, >= 10
  double aperture_over_d = 35.0;           // H_r / d, >= 2
  double fill_over_d = 70.0;               // reservoir fill height / d, > aperture_over_d
  double channel_over_d = 1700.0;          // L_c / d from the gate, > wall_at_over_d + downstream_over_d
  double wall_at_over_d = 900.0;           // wall position from the gate / d, >= 50
  double section_width_over_d = 20.0;      // S1 measuring window / d, >= 4
  double control_steady_window = 0.5;      // s, > 0: window of the control phase's steady test at S1
  double control_max_transient = 10.0;     // s, >= 0: control phase gives up waiting for steady state
  double control_averaging_time = 0.5;     // s, >= sample_interval: S1 averages
};

/// Every key of the wall scene beyond the control flow's (ChuteConfig), with unit, default and range.
/// With the reservoir feed, `control` gives the material, contact law, dt, slope, seed, skin, threads and
/// blocks; its cell length, depth and windows are not used.
struct WallConfig {
  WallFeed feed = WallFeed::periodic_cell;
  ReservoirFeedConfig reservoir;
  ChuteConfig control;                  // the periodic inflow cell: material, contact, dt, slope, L_p, depth
  double wall_height_over_d = 0.0;      // H/d, >= 0; 0: H = h1 of the control flow (paper)
  double theta_min_deg = 14.0;          // deg, (0, slope): angle of the dead zone with the horizontal
  double upstream_factor = 1.5;         // L_u = factor H / tan(theta - theta_min) + margin, >= 1
  double upstream_margin_over_d = 20.0; // >= 0
  double upstream_min_over_d = 30.0;    // >= 5
  double upstream_max_over_d = 300.0;   // >= upstream_min_over_d
  double downstream_over_d = 10.0;      // bed beyond the wall, >= 2
  double exchange_interval = 2e-4;      // s, inflow hand-over and outflow removal, >= time_step
  double inlet_absorbed_max_fraction = 0.01;  // periodic-cell feed: grains absorbed / grains in, (0, 1]
  double force_interval = 2e-4;         // s, wall force record, >= time_step
  double sample_interval = 0.005;       // s, field sample, >= force_interval
  double steady_window = 0.1;           // s, >= sample_interval
  double steady_tolerance = 0.05;       // > 0, relative drift allowed (steady_state.hpp)
  double max_transient = 3.0;           // s, >= 0
  double averaging_time = 1.0;          // s, >= sample_interval
  std::uint64_t blocks = 10;            // >= 2
  double dead_velocity_ratio = 0.05;    // v_t / u_bar, (0, 1)
  double cell_over_d = 1.0;             // field grid cell / d, > 0
  double basal_bin_over_d = 2.0;        // basal friction bin / d, > 0
  int friction_fit_degree = 3;          // polynomial P_mu, [0, 6]
};

/// The scene keys of ReservoirFeedConfig (wall_reservoir.*) and of WallConfig (wall_dem.*, the reservoir's and
/// the control cell's, chute_parameters()); defined in wall_parameters.cpp.
const ParameterTable<ReservoirFeedConfig>& reservoir_feed_parameters();
const ParameterTable<WallConfig>& wall_parameters();

/// Throws std::invalid_argument naming the first key out of range (control keys: chute_validate).
void wall_validate(const WallConfig& config);

/// The channel engine's setup (non-periodic: a periodic length beyond twice the domain).
DemSetup wall_channel_setup(const WallConfig& config, const WallGeometry& geometry);

}  // namespace wallforce::dem
