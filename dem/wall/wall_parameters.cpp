// The wall scene's keys, each declared once beside WallConfig and ReservoirFeedConfig (wall_config.hpp).
// The wall height has one key for every model, wall.height_m (declared with the control-volume scene);
// WallConfig::wall_height_over_d is derived from it by the application.
#include "dem/wall/wall_config.hpp"

namespace wallforce::dem {

const ParameterTable<ReservoirFeedConfig>& reservoir_feed_parameters() {
  static const ParameterTable<ReservoirFeedConfig> table = [] {
    ParameterTable<ReservoirFeedConfig> t;
    t.real("wall_reservoir.length_over_d", "1", [](auto& r) -> auto& { return r.length_over_d; }, Range::at_least(10.0),
           "reservoir length L_r/d (paper: 150)")
        .real("wall_reservoir.aperture_over_d", "1", [](auto& r) -> auto& { return r.aperture_over_d; },
              Range::at_least(2.0), "gate aperture H_r/d (paper: 35)")
        .real("wall_reservoir.fill_over_d", "1", [](auto& r) -> auto& { return r.fill_over_d; }, Range::positive(),
              "height of the dense fill kept in the reservoir, in d (above the aperture)")
        .real("wall_reservoir.channel_over_d", "1", [](auto& r) -> auto& { return r.channel_over_d; }, Range::positive(),
              "channel length L_c/d from the gate (paper: 1700); grains past its end are removed")
        .real("wall_reservoir.wall_at_over_d", "1", [](auto& r) -> auto& { return r.wall_at_over_d; },
              Range::at_least(50.0),
              "wall position from the gate, in d (paper: 900); S1 is measured there before the wall is put in")
        .real("wall_reservoir.section_width_over_d", "1", [](auto& r) -> auto& { return r.section_width_over_d; },
              Range::at_least(4.0), "width of the S1 measuring window, in d")
        .real("wall_reservoir.control_steady_window_s", "s", [](auto& r) -> auto& { return r.control_steady_window; },
              Range::positive(),
              "window of the control phase's steady test at S1 (six of them must agree): long against the "
              "draining of the release's surge, which a short window takes for steady (issue 15: 0.1 s windows at "
              "28 deg passed 1.3 s after the release, and the flow then thinned from 12.6 d to 9.6 d)")
        .real("wall_reservoir.control_max_transient_s", "s", [](auto& r) -> auto& { return r.control_max_transient; },
              Range::at_least(0.0),
              "control phase (no wall): give up waiting for a steady flow at S1 after this simulated time")
        .real("wall_reservoir.control_averaging_time_s", "s",
              [](auto& r) -> auto& { return r.control_averaging_time; }, Range::positive(),
              "control phase: simulated time over which u1, h1, phi1, I are averaged at S1");
    return t;
  }();
  return table;
}

const ParameterTable<WallConfig>& wall_parameters() {
  static const ParameterTable<WallConfig> table = [] {
    ParameterTable<WallConfig> t;
    t.include(chute_parameters(), [](auto& w) -> auto& { return w.control; })
        .include(reservoir_feed_parameters(), [](auto& w) -> auto& { return w.reservoir; })
        .real("wall_dem.theta_min_deg", "deg", [](auto& w) -> auto& { return w.theta_min_deg; }, Range::open(0.0, 90.0),
              "theta_min of the first estimate L = H / tan(theta - theta_min) (paper: 14 deg); below the slope")
        .real("wall_dem.upstream_factor", "1", [](auto& w) -> auto& { return w.upstream_factor; }, Range::at_least(1.0),
              "channel upstream of the wall = factor H / tan(theta - theta_min) + margin")
        .real("wall_dem.upstream_margin_over_d", "1", [](auto& w) -> auto& { return w.upstream_margin_over_d; },
              Range::at_least(0.0), "margin added to it, in d")
        .real("wall_dem.upstream_min_over_d", "1", [](auto& w) -> auto& { return w.upstream_min_over_d; },
              Range::at_least(5.0), "shortest channel upstream of the wall, in d")
        .real("wall_dem.upstream_max_over_d", "1", [](auto& w) -> auto& { return w.upstream_max_over_d; },
              Range::at_least(5.0),
              "longest channel upstream of the wall, in d (the run warns if the influence zone reaches the inlet)")
        .real("wall_dem.downstream_over_d", "1", [](auto& w) -> auto& { return w.downstream_over_d; },
              Range::at_least(2.0), "bed beyond the wall, in d; grains past its end are removed (outflow)")
        .real("wall_dem.exchange_interval_s", "s", [](auto& w) -> auto& { return w.exchange_interval; },
              Range::positive(), "time between inflow hand-overs (ghost to free grain) and outflow removals")
        .real("wall_dem.inlet_absorbed_max_fraction", "1", [](auto& w) -> auto& { return w.inlet_absorbed_max_fraction; },
              Range::left_open(0.0, 1.0),
              "periodic-cell feed: a channel grain that the feed's ghosts press into beyond half of "
              "dem.max_overlap_ratio is absorbed into the feed; the run stops as an inlet jam once more than this "
              "fraction of the grains that entered were absorbed (at least 20), since the channel then does not "
              "carry the feed's flow (docs/dem_wall.md, \"The inlet: grains absorbed into the feed\")")
        .real("wall_dem.force_interval_s", "s", [](auto& w) -> auto& { return w.force_interval; }, Range::positive(),
              "time between wall-force records")
        .real("wall_dem.sample_interval_s", "s", [](auto& w) -> auto& { return w.sample_interval; }, Range::positive(),
              "time between field samples")
        .real("wall_dem.steady_window_s", "s", [](auto& w) -> auto& { return w.steady_window; }, Range::positive(),
              "window of the steady-state test (Fn and held grains)")
        .real("wall_dem.steady_tolerance", "1", [](auto& w) -> auto& { return w.steady_tolerance; }, Range::positive(),
              "relative drift allowed for a steady state")
        .real("wall_dem.max_transient_s", "s", [](auto& w) -> auto& { return w.max_transient; }, Range::at_least(0.0),
              "give up waiting for a steady state after this")
        .real("wall_dem.averaging_time_s", "s", [](auto& w) -> auto& { return w.averaging_time; }, Range::positive(),
              "simulated time averaged once steady")
        .integer("wall_dem.blocks", [](auto& w) -> auto& { return w.blocks; }, Range::at_least(2),
                 "blocks of the block-averaged confidence intervals")
        .real("wall_dem.dead_velocity_ratio", "1", [](auto& w) -> auto& { return w.dead_velocity_ratio; },
              Range::open(0.0, 1.0),
              "dead zone: cells whose mean speed is below this fraction of u_bar of the control flow (paper: 0.05)")
        .real("wall_dem.cell_over_d", "1", [](auto& w) -> auto& { return w.cell_over_d; }, Range::positive(),
              "cell of the x-z field grid, in d")
        .real("wall_dem.basal_bin_over_d", "1", [](auto& w) -> auto& { return w.basal_bin_over_d; }, Range::positive(),
              "bin of the basal friction profile, in d")
        .integer("wall_dem.friction_fit_degree", [](auto& w) -> auto& { return w.friction_fit_degree; },
                 Range::closed(0, 6), "degree of the polynomial P_mu(x) (Fig. 7a)")
        .choice("wall_dem.feed", [](auto& w) -> auto& { return w.feed; },
                std::vector<std::pair<std::string, WallFeed>>{{"periodic_cell", WallFeed::periodic_cell},
                                                             {"reservoir", WallFeed::reservoir}},
                "how the flow is fed: a minimal domain fed by a periodic control-flow cell, or the paper's geometry "
                "(a reservoir emptying into a long channel, [wall_reservoir]; docs/dem_wall.md)");
    return t;
  }();
  return table;
}

}  // namespace wallforce::dem
