#include "src/checkpoint/chute_checkpoint_file.hpp"

#include "src/base/error.hpp"
#include "src/base/hdf5_file.hpp"

namespace wallforce {
namespace {

// One list of fields serves writing and reading, so the two can never disagree. Integers are stored
// as doubles, exact below 2^53 (indices, counts and step numbers are far below).
struct CheckpointWriter {
  Hdf5Writer& file;
  void field(const std::string& path, std::vector<double>& v) { file.write_dataset(path, v, "SI"); }
  template <typename Int>
  void field(const std::string& path, std::vector<Int>& v) {
    file.write_dataset(path, std::vector<double>(v.begin(), v.end()), "1");
  }
  void field(const std::string& path, double& x) { file.write_dataset(path, std::vector<double>{x}, "SI"); }
  void field(const std::string& path, std::uint64_t& x) { scalar(path, static_cast<double>(x)); }
  void field(const std::string& path, int& x) { scalar(path, static_cast<double>(x)); }
  void field(const std::string& path, bool& x) { scalar(path, x ? 1.0 : 0.0); }
  void field(const std::string& path, Eigen::Vector2d& v) {
    file.write_dataset(path, std::vector<double>{v.x(), v.y()}, "SI");
  }
  template <typename Enum>
  void choice(const std::string& path, Enum& e) {
    scalar(path, static_cast<double>(static_cast<int>(e)));
  }
  void scalar(const std::string& path, double x) { file.write_dataset(path, std::vector<double>{x}, "1"); }
};

struct CheckpointReader {
  const Hdf5Reader& file;
  std::vector<double> read(const std::string& path) {
    if (!file.exists(path))
      throw InputError("checkpoint '" + file.path().string() + "' lacks '" + path +
                       "': made by another version of wallforce, or damaged");
    return file.read_dataset(path);
  }
  double scalar(const std::string& path) {
    const std::vector<double> v = read(path);
    if (v.size() != 1) throw InputError("checkpoint '" + file.path().string() + "': '" + path + "' is not a scalar");
    return v[0];
  }
  void field(const std::string& path, std::vector<double>& v) { v = read(path); }
  template <typename Int>
  void field(const std::string& path, std::vector<Int>& v) {
    const std::vector<double> d = read(path);
    v.assign(d.begin(), d.end());
  }
  void field(const std::string& path, double& x) { x = scalar(path); }
  void field(const std::string& path, std::uint64_t& x) { x = static_cast<std::uint64_t>(scalar(path)); }
  void field(const std::string& path, int& x) { x = static_cast<int>(scalar(path)); }
  void field(const std::string& path, bool& x) { x = scalar(path) != 0.0; }
  void field(const std::string& path, Eigen::Vector2d& v) {
    const std::vector<double> d = read(path);
    if (d.size() != 2) throw InputError("checkpoint '" + file.path().string() + "': '" + path + "' is not a 2-vector");
    v = Eigen::Vector2d(d[0], d[1]);
  }
  template <typename Enum>
  void choice(const std::string& path, Enum& e) {
    e = static_cast<Enum>(static_cast<int>(scalar(path)));
  }
};

template <typename Archive>
void visit(Archive& a, dem::Grains& g) {
  a.field("/state/grains/x", g.x);
  a.field("/state/grains/z", g.z);
  a.field("/state/grains/vx", g.vx);
  a.field("/state/grains/vz", g.vz);
  a.field("/state/grains/omega", g.omega);
  a.field("/state/grains/fx", g.fx);
  a.field("/state/grains/fz", g.fz);
  a.field("/state/grains/torque", g.torque);
  a.field("/state/grains/radius", g.radius);
  a.field("/state/grains/mass", g.mass);
  a.field("/state/grains/inv_mass", g.inv_mass);
  a.field("/state/grains/inv_inertia", g.inv_inertia);
  a.field("/state/grains/fixed", g.fixed);
}

template <typename Archive>
void visit(Archive& a, dem::NeighborList& n) {
  a.field("/state/neighbors/row_start", n.row_start);
  a.field("/state/neighbors/first", n.first);
  a.field("/state/neighbors/second", n.second);
  a.field("/state/neighbors/spring", n.spring);
  a.field("/state/neighbors/column_start", n.column_start);
  a.field("/state/neighbors/column_pair", n.column_pair);
  a.field("/state/neighbors/x_at_build", n.x_at_build);
  a.field("/state/neighbors/z_at_build", n.z_at_build);
  a.field("/state/neighbors/skin", n.skin);
  a.field("/state/neighbors/builds", n.builds);
}

template <typename Archive>
void visit(Archive& a, dem::PlaneWall& w, const std::string& at) {
  a.field(at + "/point", w.point);
  a.field(at + "/normal", w.normal);
  a.field(at + "/velocity", w.velocity);
  a.field(at + "/spring", w.spring);
  a.field(at + "/force", w.force);
  a.field(at + "/impulse", w.impulse);
}

template <typename Archive>
void visit(Archive& a, dem::ChuteTimeSeries& s) {
  a.field("/progress/series/time", s.time);
  a.field("/progress/series/kinetic_energy", s.kinetic_energy);
  a.field("/progress/series/mean_velocity", s.mean_velocity);
  a.field("/progress/series/flow_depth", s.flow_depth);
  a.field("/progress/series/phi_3d_bulk", s.phi_3d_bulk);
  a.field("/progress/series/basal_shear", s.basal_shear);
  a.field("/progress/series/basal_normal", s.basal_normal);
  a.field("/progress/series/contact_count", s.contact_count);
  a.field("/progress/series/bulk_shear", s.bulk_shear);
  a.field("/progress/series/bulk_normal", s.bulk_normal);
}

template <typename Archive>
void visit(Archive& a, dem::ProfileSums& p) {
  a.field("/progress/profile_sums/samples", p.samples);
  a.field("/progress/profile_sums/area", p.area);
  a.field("/progress/profile_sums/mass", p.mass);
  a.field("/progress/profile_sums/mom_x", p.mom_x);
  a.field("/progress/profile_sums/mom_z", p.mom_z);
  a.field("/progress/profile_sums/mvv_xx", p.mvv_xx);
  a.field("/progress/profile_sums/mvv_zz", p.mvv_zz);
  a.field("/progress/profile_sums/mvv_xz", p.mvv_xz);
  a.field("/progress/profile_sums/fr_xx", p.fr_xx);
  a.field("/progress/profile_sums/fr_zz", p.fr_zz);
  a.field("/progress/profile_sums/fr_xz", p.fr_xz);
}

template <typename Archive>
void visit(Archive& a, dem::ChuteProgress& p) {
  a.choice("/progress/phase", p.phase);
  a.field("/progress/window_means", p.window_means);
  a.field("/progress/window_sum", p.window_sum);
  a.field("/progress/window_samples", p.window_samples);
  a.field("/progress/steady_reached", p.steady_reached);
  a.field("/progress/arrested", p.arrested);
  a.field("/progress/steady_time", p.steady_time);
  a.field("/progress/bulk_band_depth", p.bulk_band_depth);
  a.field("/progress/averaging_first_sample", p.averaging_first_sample);
  a.field("/progress/impulse_at_last_sample", p.impulse_at_last_sample);
  visit(a, p.series);
  visit(a, p.profile_sums);
}

template <typename Archive>
void visit(Archive& a, dem::ChuteCheckpoint& c, std::uint64_t& wall_count) {
  visit(a, c.dem.grains);
  visit(a, c.dem.neighbors);
  a.field("/state/step", c.dem.step);
  a.field("/state/forces_current", c.dem.forces_current);
  a.field("/state/fixed_impulse", c.dem.fixed_impulse);
  a.field("/state/wall_count", wall_count);
  c.dem.walls.resize(wall_count);
  for (std::size_t k = 0; k < c.dem.walls.size(); ++k) visit(a, c.dem.walls[k], "/state/walls/" + std::to_string(k));
  visit(a, c.progress);
  a.field("/grid/z_min", c.grid.z_min);
  a.field("/grid/bin_width", c.grid.bin_width);
  a.field("/grid/bins", c.grid.bins);
  a.field("/grid/length_x", c.grid.length_x);
  a.field("/grid/thickness", c.grid.thickness);
  a.field("/counts/flowing_grains", c.flowing_grains);
  a.field("/counts/base_grains", c.base_grains);
}

}  // namespace

void write_chute_checkpoint(const std::filesystem::path& path, const dem::ChuteCheckpoint& checkpoint,
                            const Provenance& provenance) {
  Hdf5Writer file(path);
  write_provenance(file, provenance);
  file.set_attribute("/", "schema", "wallforce.dem_checkpoint");
  file.set_attribute("/", "schema_version", 1.0);
  CheckpointWriter writer{file};
  dem::ChuteCheckpoint copy = checkpoint;  // the visitor takes references for both directions
  std::uint64_t walls = copy.dem.walls.size();
  visit(writer, copy, walls);
  file.commit();
}

dem::ChuteCheckpoint read_chute_checkpoint(const std::filesystem::path& path, std::string& scene_toml) {
  const Hdf5Reader file(path);
  if (file.read_string_attribute("/", "schema").value_or("") != "wallforce.dem_checkpoint")
    throw InputError("file '" + path.string() + "' is not a wallforce DEM checkpoint");
  scene_toml = file.read_string_attribute("/", "scene_toml").value_or("");
  CheckpointReader reader{file};
  dem::ChuteCheckpoint c;
  std::uint64_t walls = 0;
  visit(reader, c, walls);
  return c;
}

}  // namespace wallforce
