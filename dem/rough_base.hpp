#pragma once
// Rough base: one row of fixed grains of the flowing grains' size distribution, centres on z = 0.
// Packing: diameters are drawn until the next grain would overrun the periodic length L; the grains are laid
// side by side from x = 0 and the leftover length (less than one diameter) is shared as equal gaps, so the
// row tiles the period exactly with gaps below d_max / n. Flowing grains rest in the hollows between them:
// the bed surface (tops of base grains) is at z ~ d/2. The same idea as the paper's "roughness made with
// grains of mean diameter d"; LAMMPS and MercuryDPM build rough bases by freezing grains the same way.
#include <cstddef>

#include "core/parameter_table.hpp"
#include "dem/grain_shape.hpp"
#include "dem/grain_sizes.hpp"
#include "dem/grains.hpp"

namespace wallforce::dem {

struct GrainMaterial {
  double diameter = 1e-3;        // d [m], mean diameter, > 0
  double polydispersity = 0.1;   // p [-], diameters uniform in d (1 +- p), in [0, 0.5)
  double density = 2450.0;       // rho_p [kg/m^3], > 0
  GrainShape shape = GrainShape::sphere;
};

/// The scene keys of GrainMaterial (material.d_m, material.rho_p_kg_m3, material.polydispersity, dem.shape).
const ParameterTable<GrainMaterial>& grain_material_parameters();

/// Appends the base row to `grains`; returns the number of base grains.
std::size_t rough_base_build(Grains& grains, double length_x, const GrainMaterial& material, SplitMix64& rng);

}  // namespace wallforce::dem
