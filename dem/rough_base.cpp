#include "dem/rough_base.hpp"

#include <vector>

namespace wallforce::dem {

std::size_t rough_base_build(Grains& grains, double length_x, const GrainMaterial& mat, SplitMix64& rng) {
  std::vector<double> diameters;
  double used = 0.0;
  for (;;) {
    const double d = draw_diameter(rng, mat.diameter, mat.polydispersity);
    if (used + d > length_x) break;
    diameters.push_back(d);
    used += d;
  }
  const double gap = (length_x - used) / static_cast<double>(diameters.size());
  double x = 0.0;
  for (double d : diameters) {
    const double m = grain_mass(d, mat.density, mat.shape);
    grains.add(x + 0.5 * d, 0.0, 0.5 * d, m, grain_inertia(m, d, mat.shape), true);
    x += d + gap;
  }
  return diameters.size();
}

}  // namespace wallforce::dem
