#pragma once
// The field archive shared by the DEM checkpoint files: one list of fields per struct serves writing and
// reading, so the two can never disagree. Integers are stored as doubles, exact below 2^53 (indices, counts
// and step numbers are far below). Each DemState is stored under a prefix (the chute: "/state").
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "dem/chute_scene.hpp"
#include "dem/dem_engine.hpp"
#include "core/error.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce::checkpoint_archive {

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
void visit(Archive& a, dem::Grains& g, const std::string& at) {
  a.field(at + "/grains/x", g.x);
  a.field(at + "/grains/z", g.z);
  a.field(at + "/grains/vx", g.vx);
  a.field(at + "/grains/vz", g.vz);
  a.field(at + "/grains/omega", g.omega);
  a.field(at + "/grains/fx", g.fx);
  a.field(at + "/grains/fz", g.fz);
  a.field(at + "/grains/torque", g.torque);
  a.field(at + "/grains/radius", g.radius);
  a.field(at + "/grains/mass", g.mass);
  a.field(at + "/grains/inv_mass", g.inv_mass);
  a.field(at + "/grains/inv_inertia", g.inv_inertia);
  a.field(at + "/grains/fixed", g.fixed);
}

template <typename Archive>
void visit(Archive& a, dem::NeighborList& n, const std::string& at) {
  a.field(at + "/neighbors/row_start", n.row_start);
  a.field(at + "/neighbors/first", n.first);
  a.field(at + "/neighbors/second", n.second);
  a.field(at + "/neighbors/spring", n.spring);
  a.field(at + "/neighbors/x_at_build", n.x_at_build);
  a.field(at + "/neighbors/z_at_build", n.z_at_build);
  a.field(at + "/neighbors/skin", n.skin);
  a.field(at + "/neighbors/builds", n.builds);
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
void visit(Archive& a, dem::SegmentWall& w, const std::string& at) {
  a.field(at + "/bottom", w.bottom);
  a.field(at + "/top", w.top);
  a.field(at + "/spring", w.spring);
  a.field(at + "/force", w.force);
  a.field(at + "/impulse", w.impulse);
}

/// A chute's per-sample series under `at` (the chute's own, and the S1 section of the wall scene's reservoir feed).
template <typename Archive>
void visit(Archive& a, dem::ChuteTimeSeries& s, const std::string& at) {
  a.field(at + "/time", s.time);
  a.field(at + "/kinetic_energy", s.kinetic_energy);
  a.field(at + "/mean_velocity", s.mean_velocity);
  a.field(at + "/flow_depth", s.flow_depth);
  a.field(at + "/phi_3d_bulk", s.phi_3d_bulk);
  a.field(at + "/basal_shear", s.basal_shear);
  a.field(at + "/basal_normal", s.basal_normal);
  a.field(at + "/contact_count", s.contact_count);
  a.field(at + "/bulk_shear", s.bulk_shear);
  a.field(at + "/bulk_normal", s.bulk_normal);
}

/// A whole DemState under `at`; plane and segment walls are counted so that reading sizes them.
template <typename Archive>
void visit(Archive& a, dem::DemState& s, const std::string& at) {
  visit(a, s.grains, at);
  visit(a, s.neighbors, at);
  a.field(at + "/step", s.step);
  a.field(at + "/forces_current", s.forces_current);
  a.field(at + "/fixed_impulse", s.fixed_impulse);
  std::uint64_t walls = s.walls.size();
  a.field(at + "/wall_count", walls);
  s.walls.resize(walls);
  for (std::size_t k = 0; k < s.walls.size(); ++k) visit(a, s.walls[k], at + "/walls/" + std::to_string(k));
}

}  // namespace wallforce::checkpoint_archive
