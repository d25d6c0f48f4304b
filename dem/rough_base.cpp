#include "dem/rough_base.hpp"

#include <vector>

namespace wallforce::dem {

const ParameterTable<GrainMaterial>& grain_material_parameters() {
  static const ParameterTable<GrainMaterial> table = [] {
    ParameterTable<GrainMaterial> t;
    t.real("material.d_m", "m", [](auto& m) -> auto& { return m.diameter; }, Range::left_open(0.0, 1.0),
           "mean grain diameter d")
        .real("material.rho_p_kg_m3", "kg/m^3", [](auto& m) -> auto& { return m.density; }, Range::open(0.0, 1e5),
              "grain density rho_p")
        .real("material.polydispersity", "1", [](auto& m) -> auto& { return m.polydispersity; },
              Range{0.0, 0.5, false, true}, "half-width of the uniform grain-size distribution relative to d")
        .choice("dem.shape", [](auto& m) -> auto& { return m.shape; },
                std::vector<std::pair<std::string, GrainShape>>{{"sphere", GrainShape::sphere},
                                                                {"disk", GrainShape::disk}},
                "grains are spheres moving in a plane (the paper) or disks per unit thickness");
    return t;
  }();
  return table;
}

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
