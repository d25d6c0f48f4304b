#pragma once
// Rough base: fixed grains of the flowing grains' size distribution under the flow. The arrangement is the
// user's choice (the paper only says the roughness was made of grains of mean diameter d, and the calibrated
// rheology depends on the base: issue 19):
//  * touching (default): one row on z = 0. Diameters are drawn until the next grain would overrun the
//    periodic length L; the grains are laid side by side from x = 0 and the leftover length (less than one
//    diameter) is shared as equal gaps, so the row tiles the period exactly with gaps below d_max / n;
//  * spaced: n = round(L / (s d)) grains with centres exactly L / n apart (s = base.spacing_over_d), so the
//    gaps between them are s d minus their diameters.
// Either row can be jittered: each centre moved along z by an offset uniform in +-j d (base.jitter_over_d),
// drawn after the diameters. base.rows = 2 lays a second row below the first, offset by half a pitch at
// z = -(sqrt(3)/2) pitch (a hexagonal stack), which keeps grains from falling through a spaced row.
// Flowing grains rest in the hollows: the bed surface (tops of the base grains) is at z ~ d/2. LAMMPS and
// MercuryDPM build rough bases by freezing grains the same way; the LAMMPS export writes these grains.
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

enum class BaseArrangement { touching, spaced };

struct BaseRoughness {
  BaseArrangement arrangement = BaseArrangement::touching;
  double spacing_over_d = 1.0;  // s, centre-to-centre distance of a spaced row in d, [1, 1.5]
  double jitter_over_d = 0.0;   // j, vertical offsets uniform in +-j d, [0, 0.5]
  int rows = 1;                 // 1, or 2 (a second row below, half a pitch along)
};

/// The scene keys of BaseRoughness (base.arrangement, base.spacing_over_d, base.jitter_over_d, base.rows).
const ParameterTable<BaseRoughness>& base_roughness_parameters();

/// Appends the base grains to `grains`; returns their number. The default base draws the same numbers from
/// `rng` as the base of every committed data set.
std::size_t rough_base_build(Grains& grains, double length_x, const GrainMaterial& material, const BaseRoughness& base,
                             SplitMix64& rng);

}  // namespace wallforce::dem
