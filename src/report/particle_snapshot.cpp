#include "src/report/particle_snapshot.hpp"

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce {
namespace {

std::string particles_xdmf(std::size_t n, double time, const std::string& h5) {
  std::string s = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n<Grid Name=\"grains\" GridType=\"Uniform\">\n";
  s += fmt::format("<Time Value=\"{:.10g}\"/>\n<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\"/>\n", time, n);
  s += fmt::format("<Geometry GeometryType=\"X_Y_Z\">\n"
                   "<DataItem Dimensions=\"{0}\" Format=\"HDF\">{1}:/particles/x</DataItem>\n"
                   "<DataItem Dimensions=\"{0}\" Format=\"HDF\">{1}:/particles/y</DataItem>\n"
                   "<DataItem Dimensions=\"{0}\" Format=\"HDF\">{1}:/particles/z</DataItem>\n</Geometry>\n",
                   n, h5);
  for (const char* field : {"radius", "vx", "vz", "omega", "fixed"})
    s += fmt::format("<Attribute Name=\"{0}\" Center=\"Node\">\n<DataItem Dimensions=\"{1}\" Format=\"HDF\">"
                     "{2}:/particles/{0}</DataItem>\n</Attribute>\n",
                     field, n, h5);
  return s + "</Grid>\n</Domain>\n</Xdmf>\n";
}

}  // namespace

ParticleFiles write_particle_snapshot(const dem::Grains& grains, double time, const std::filesystem::path& folder,
                                      const std::string& x_meaning, const Provenance& provenance) {
  ParticleFiles files{folder / "particles.h5", folder / "particles.xdmf"};
  OutputSet set;  // the particles and their XDMF index appear together
  {
    Hdf5Writer h5(files.h5, &set);
    write_provenance(h5, provenance);
    h5.set_attribute("/", "schema", "wallforce.dem_particles");
    h5.set_attribute("/", "schema_version", 1.0);
    h5.set_attribute("/particles", "time_s", time);
    h5.write_dataset("/particles/x", grains.x, "m", x_meaning);
    h5.write_dataset("/particles/y", std::vector<double>(grains.size(), 0.0), "m", "out of plane (0)");
    h5.write_dataset("/particles/z", grains.z, "m", "normal to the bed");
    h5.write_dataset("/particles/radius", grains.radius, "m");
    h5.write_dataset("/particles/vx", grains.vx, "m/s");
    h5.write_dataset("/particles/vz", grains.vz, "m/s");
    h5.write_dataset("/particles/omega", grains.omega, "rad/s");
    h5.write_dataset("/particles/fixed", std::vector<double>(grains.fixed.begin(), grains.fixed.end()), "1",
                     "1 for the rough base");
    h5.commit();
  }

  write_text_file_atomically(files.xdmf, particles_xdmf(grains.size(), time, files.h5.filename().string()), &set);
  set.publish();
  return files;
}

}  // namespace wallforce
