#pragma once
// h_stop(theta): the depth below which a layer on the rough incline stops (Faug et al. 2009, Fig. 1a;
// Pouliquen, Phys. Fluids 11, 542 (1999)).
//
// Method: at a fixed slope, a trial depth h is a fresh chute (chute_scene.hpp) built from the loose lattice,
// so the layer starts in motion (its collapse under tilted gravity); it runs until the steady-state
// criterion says either "arrested" (kinetic energy per grain below that of 1e-3 sqrt(g d)) or "steady"
// (still flowing), or until max_transient (counted as flowing). Arrest is monotone in h (thicker layers
// flow), so h_stop is bracketed by bisection between depth_min and depth_max: after k bisections the
// bracket is (depth_max - depth_min) / 2^k wide and h_stop is reported as its midpoint with the bracket.
// Because each trial starts from a flowing collapse, this is the depth at which a *flowing* layer stops, not
// the (larger) depth at which a static one starts.
#include <functional>
#include <vector>

#include "dem/chute_scene.hpp"

namespace wallforce::dem {

struct HstopConfig {
  ChuteConfig chute;               // slope, material, numerics; depth_over_d and grain_count are set per trial
  double depth_min_over_d = 1.0;   // lower end of the bracket, must arrest
  double depth_max_over_d = 20.0;  // upper end, must flow
  int bisections = 5;              // >= 1
};

/// The scene keys of HstopConfig: hstop.* and the chute's (chute_parameters()).
const ParameterTable<HstopConfig>& hstop_parameters();

struct HstopTrial {
  double depth_over_d = 0.0;  // target depth of the build
  bool arrested = false;
  double end_time = 0.0;      // s, when the verdict came
};

struct HstopResult {
  double hstop_over_d = 0.0;           // bracket midpoint
  double bracket_low_over_d = 0.0;     // deepest trial that arrested
  double bracket_high_over_d = 0.0;    // shallowest trial that flowed
  bool bracketed = false;              // false if depth_min flowed or depth_max arrested
  std::vector<HstopTrial> trials;
};

/// The bisection alone, on any monotone predicate arrests(h/d) (tested on its own).
HstopResult hstop_bisect(double low, double high, int bisections, const std::function<HstopTrial(double)>& trial);

/// One chute trial at depth h/d: builds, runs to a verdict, reports it.
HstopTrial hstop_trial(const ChuteConfig& chute, double depth_over_d);

/// Throws std::invalid_argument naming the scene key at fault (the table's ranges, depth_max > depth_min).
void hstop_validate(const HstopConfig& config);

HstopResult hstop_measure(const HstopConfig& config);

}  // namespace wallforce::dem
