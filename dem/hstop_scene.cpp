#include "dem/hstop_scene.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace wallforce::dem {

HstopResult hstop_bisect(double low, double high, int bisections, const std::function<HstopTrial(double)>& trial) {
  if (!(low > 0.0 && high > low))
    throw std::invalid_argument(fmt::format("hstop: depth bracket ({}, {}) must satisfy 0 < min < max", low, high));
  if (bisections < 1) throw std::invalid_argument(fmt::format("hstop: bisections = {} must be in [1, inf)", bisections));
  HstopResult r;
  r.trials.push_back(trial(low));
  r.trials.push_back(trial(high));
  r.bracketed = r.trials[0].arrested && !r.trials[1].arrested;
  r.bracket_low_over_d = low;
  r.bracket_high_over_d = high;
  if (r.bracketed) {
    for (int k = 0; k < bisections; ++k) {
      const double mid = 0.5 * (r.bracket_low_over_d + r.bracket_high_over_d);
      r.trials.push_back(trial(mid));
      (r.trials.back().arrested ? r.bracket_low_over_d : r.bracket_high_over_d) = mid;
    }
  }
  r.hstop_over_d = 0.5 * (r.bracket_low_over_d + r.bracket_high_over_d);
  return r;
}

HstopTrial hstop_trial(const ChuteConfig& chute, double depth_over_d) {
  ChuteConfig c = chute;
  c.grain_count = 0;
  c.depth_over_d = depth_over_d;
  c.averaging_time = c.sample_interval;  // only the verdict is needed
  ChuteRunner runner(chute_build(c));
  while (runner.progress().phase == ChutePhase::transient) runner.run(1000000);
  HstopTrial t;
  t.depth_over_d = depth_over_d;
  t.arrested = runner.progress().arrested;
  t.end_time = runner.progress().steady_time;
  return t;
}

const ParameterTable<HstopConfig>& hstop_parameters() {
  static const ParameterTable<HstopConfig> table = [] {
    ParameterTable<HstopConfig> t;
    t.include(chute_parameters(), [](auto& h) -> auto& { return h.chute; })
        .real("hstop.depth_min_over_d", "1", [](auto& h) -> auto& { return h.depth_min_over_d; }, Range::positive(),
              "bracket bottom: a layer this thin must stop")
        .real("hstop.depth_max_over_d", "1", [](auto& h) -> auto& { return h.depth_max_over_d; }, Range::positive(),
              "bracket top: a layer this deep must flow")
        .integer("hstop.bisections", [](auto& h) -> auto& { return h.bisections; }, Range::closed(1, 30),
                 "bisections of the depth bracket per slope");
    return t;
  }();
  return table;
}

void hstop_validate(const HstopConfig& config) {
  hstop_parameters().check(config);
  if (!(config.depth_max_over_d > config.depth_min_over_d))
    throw std::invalid_argument("key 'hstop.depth_max_over_d' must exceed hstop.depth_min_over_d");
}

HstopResult hstop_measure(const HstopConfig& config) {
  hstop_validate(config);
  return hstop_bisect(config.depth_min_over_d, config.depth_max_over_d, config.bisections,
                      [&](double h) { return hstop_trial(config.chute, h); });
}

}  // namespace wallforce::dem
