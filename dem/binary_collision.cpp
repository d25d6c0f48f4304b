#include "dem/binary_collision.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/dem_engine.hpp"

namespace wallforce::dem {

BinaryCollisionResult binary_collision(const ContactLaw& law, const BinaryCollisionSetup& s) {
  const bool b_fixed = !(s.mass_b > 0.0);
  const double reach = s.radius_a + s.radius_b;
  DemSetup setup;
  setup.law = law;
  setup.time_step = s.time_step;
  setup.gravity = Eigen::Vector2d::Zero();
  setup.length_x = 20.0 * reach;
  setup.skin = 0.1 * reach;
  setup.max_overlap_ratio = 0.5;
  DemState state;
  // The surfaces meet contact_phase steps after the 10th step: at coarse dt the outcome depends on it.
  const double gap = (10.0 + s.contact_phase) * s.approach_speed * s.time_step;
  const double x_a = 5.0 * reach;
  state.grains.add(x_a, 0.0, s.radius_a, s.mass_a, 0.4 * s.mass_a * s.radius_a * s.radius_a, false);
  const double m_b = b_fixed ? s.mass_a : s.mass_b;
  state.grains.add(x_a + reach + gap, 0.0, s.radius_b, m_b, 0.4 * m_b * s.radius_b * s.radius_b, b_fixed);
  // Centre-of-mass frame for two mobile grains; a moves onto b at rest when b is fixed.
  const double share_a = b_fixed ? 1.0 : s.mass_b / (s.mass_a + s.mass_b);
  state.grains.vx[0] = share_a * s.approach_speed;
  if (!b_fixed) state.grains.vx[1] = -(1.0 - share_a) * s.approach_speed;
  DemEngine engine(setup, std::move(state));

  BinaryCollisionResult result;
  bool started = false;
  std::uint64_t force_steps = 0, after = 0;
  const std::uint64_t limit = 100000000ULL;
  for (std::uint64_t k = 0; k < limit; ++k) {
    engine.advance(1);
    const Grains& g = engine.state().grains;
    const double overlap = reach - std::abs(g.x[1] - g.x[0]);
    result.max_overlap = std::max(result.max_overlap, overlap);
    const bool pushing = std::abs(g.fx[0]) > 0.0;
    if (pushing) {
      started = true;
      ++force_steps;
      after = 0;
    } else if (started && ++after > 10) {
      break;
    }
  }
  if (!started) throw std::runtime_error("binary_collision: the grains never touched");
  const Grains& g = engine.state().grains;
  result.restitution = (g.vx[1] - g.vx[0]) / s.approach_speed;
  result.contact_time = static_cast<double>(force_steps) * s.time_step;
  return result;
}

}  // namespace wallforce::dem

namespace wallforce::dem {

RestitutionSpread binary_collision_restitution_spread(const ContactLaw& law, BinaryCollisionSetup setup,
                                                      int phases) {
  RestitutionSpread s{0.0, 1e300, -1e300};
  for (int k = 0; k < phases; ++k) {
    setup.contact_phase = (k + 0.5) / phases;
    const double e = binary_collision(law, setup).restitution;
    s.mean += e / phases;
    s.min = std::min(s.min, e);
    s.max = std::max(s.max, e);
  }
  return s;
}

}  // namespace wallforce::dem
