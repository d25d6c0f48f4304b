#pragma once
// A particle snapshot for ParaView: <stem>.h5 (schema "wallforce.dem_particles", /particles/x, y, z, radius,
// vx, vz, omega, fixed) with <stem>.xdmf pointing into it (Polyvertex grid). Used by every DEM scene.
#include <filesystem>
#include <string>

#include "dem/grains.hpp"
#include "core/provenance.hpp"

namespace wallforce {

struct ParticleFiles {
  std::filesystem::path h5, xdmf;
};

ParticleFiles write_particle_snapshot(const dem::Grains& grains, double time, const std::filesystem::path& folder,
                                      const std::string& x_meaning, const Provenance& provenance);

}  // namespace wallforce
