#include "dem/rough_base.hpp"

#include <algorithm>
#include <cmath>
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

const ParameterTable<BaseRoughness>& base_roughness_parameters() {
  static const ParameterTable<BaseRoughness> table = [] {
    ParameterTable<BaseRoughness> t;
    t.choice("base.arrangement", [](auto& b) -> auto& { return b.arrangement; },
             std::vector<std::pair<std::string, BaseArrangement>>{{"touching", BaseArrangement::touching},
                                                                  {"spaced", BaseArrangement::spaced}},
             "rough base: a row of touching grains, or grains at base.spacing_over_d centre to centre")
        .real("base.spacing_over_d", "1", [](auto& b) -> auto& { return b.spacing_over_d; }, Range::closed(1.0, 1.5),
              "centre-to-centre distance of a spaced base row, in d (base.arrangement = spaced)")
        .real("base.jitter_over_d", "1", [](auto& b) -> auto& { return b.jitter_over_d; }, Range::closed(0.0, 0.5),
              "base grains moved along z by offsets uniform in +- this many d")
        .integer("base.rows", [](auto& b) -> auto& { return b.rows; }, Range::closed(1, 2),
                 "rows of base grains; 2 adds a row below, half a pitch along, as a hexagonal stack");
    return t;
  }();
  return table;
}

namespace {

/// One row of diameters `diameters` centred at x_i with the row's offsets, on z = z_row.
void lay_row(Grains& grains, const std::vector<double>& diameters, const std::vector<double>& x, double z_row,
             const std::vector<double>& dz, const GrainMaterial& mat) {
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    const double d = diameters[i], m = grain_mass(d, mat.density, mat.shape);
    grains.add(x[i], z_row + dz[i], 0.5 * d, m, grain_inertia(m, d, mat.shape), true);
  }
}

}  // namespace

std::size_t rough_base_build(Grains& grains, double length_x, const GrainMaterial& mat, const BaseRoughness& base,
                             SplitMix64& rng) {
  std::vector<double> diameters, x;
  double pitch = mat.diameter;
  if (base.arrangement == BaseArrangement::touching) {
    double used = 0.0;
    for (;;) {
      const double d = draw_diameter(rng, mat.diameter, mat.polydispersity);
      if (used + d > length_x) break;
      diameters.push_back(d);
      used += d;
    }
    const double gap = (length_x - used) / static_cast<double>(diameters.size());
    double left = 0.0;
    for (double d : diameters) {
      x.push_back(left + 0.5 * d);
      left += d + gap;
    }
    pitch = length_x / static_cast<double>(diameters.size());
  } else {
    const auto n = std::max<long long>(1, std::llround(length_x / (base.spacing_over_d * mat.diameter)));
    pitch = length_x / static_cast<double>(n);
    for (long long i = 0; i < n; ++i) {
      diameters.push_back(draw_diameter(rng, mat.diameter, mat.polydispersity));
      x.push_back((static_cast<double>(i) + 0.5) * pitch);
    }
  }
  // offsets drawn after the diameters, so that a base without jitter draws what it always drew
  const auto offsets = [&](std::size_t n) {
    std::vector<double> dz(n, 0.0);
    if (base.jitter_over_d > 0.0)
      for (double& z : dz) z = (2.0 * rng.uniform() - 1.0) * base.jitter_over_d * mat.diameter;
    return dz;
  };
  lay_row(grains, diameters, x, 0.0, offsets(diameters.size()), mat);
  std::size_t count = diameters.size();
  if (base.rows == 2) {
    std::vector<double> lower_d, lower_x;
    for (std::size_t i = 0; i < diameters.size(); ++i) {
      lower_d.push_back(draw_diameter(rng, mat.diameter, mat.polydispersity));
      lower_x.push_back(std::fmod(x[i] + 0.5 * pitch, length_x));
    }
    lay_row(grains, lower_d, lower_x, -0.5 * std::sqrt(3.0) * pitch, offsets(lower_d.size()), mat);
    count += lower_d.size();
  }
  return count;
}

}  // namespace wallforce::dem
