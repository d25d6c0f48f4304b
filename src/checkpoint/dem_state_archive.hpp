#pragma once
// The field archive shared by the DEM checkpoint files: one list of fields per struct serves writing and
// reading, so the two can never disagree. Integers are stored as doubles, exact below 2^53 (indices, counts
// and step numbers are far below). Each DemState is stored under a prefix (the chute: "/state").
// Integrity: writer and reader checksum every field in visit order (its path and its values as stored)
// and the scene the run was made with; the file stores the writer's sum in the root attribute
// "checksum", and reading a file whose fields do not give it back is refused as damaged (issue 18).
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "dem/chute_scene.hpp"
#include "dem/dem_engine.hpp"
#include "core/checksum.hpp"
#include "core/error.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce::checkpoint_archive {

struct CheckpointWriter {
  Hdf5Writer& file;
  Checksum checksum;
  void values(const std::string& path, const std::vector<double>& v, const char* unit) {
    checksum.add(path);
    checksum.add_length(v.size());
    for (double x : v) checksum.add(x);
    file.write_dataset(path, v, unit);
  }
  void field(const std::string& path, std::vector<double>& v) { values(path, v, "SI"); }
  template <typename Int>
  void field(const std::string& path, std::vector<Int>& v) { values(path, std::vector<double>(v.begin(), v.end()), "1"); }
  void field(const std::string& path, double& x) { values(path, {x}, "SI"); }
  void field(const std::string& path, std::uint64_t& x) { scalar(path, static_cast<double>(x)); }
  void field(const std::string& path, int& x) { scalar(path, static_cast<double>(x)); }
  void field(const std::string& path, bool& x) { scalar(path, x ? 1.0 : 0.0); }
  void field(const std::string& path, Eigen::Vector2d& v) { values(path, {v.x(), v.y()}, "SI"); }
  template <typename Enum>
  void choice(const std::string& path, Enum& e, int /*count*/) {
    scalar(path, static_cast<double>(static_cast<int>(e)));
  }
  void scalar(const std::string& path, double x) { values(path, {x}, "1"); }
  /// A field that older checkpoints lack (CheckpointReader::added_field()).
  template <typename T>
  void added_field(const std::string& path, T& x) { field(path, x); }
  /// After the last field: the scene joins the sum, which is stored.
  void seal(const std::string& scene_toml) {
    checksum.add(scene_toml);
    file.set_attribute("/", "checksum", checksum.hex());
  }
};

struct CheckpointReader {
  const Hdf5Reader& file;
  Checksum checksum;
  std::vector<double> read(const std::string& path) {
    if (!file.exists(path))
      throw InputError("checkpoint '" + file.path().string() + "' lacks '" + path +
                       "': made by another version of wallforce, or damaged");
    std::vector<double> v = file.read_dataset(path);
    checksum.add(path);
    checksum.add_length(v.size());
    for (double x : v) checksum.add(x);
    return v;
  }
  double scalar(const std::string& path) {
    const std::vector<double> v = read(path);
    if (v.size() != 1) throw InputError("checkpoint '" + file.path().string() + "': '" + path + "' is not a scalar");
    return v[0];
  }
  void field(const std::string& path, std::vector<double>& v) { v = read(path); }
  /// A count or index stored as a double: a whole number in [min, max] (converting anything else is undefined).
  double whole(const std::string& path, double x, double max, double min = 0.0) const {
    if (!(x >= min && x <= max && x == std::floor(x)))
      throw InputError("checkpoint '" + file.path().string() + "': '" + path + "' holds " + std::to_string(x) +
                       " where a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "] belongs");
    return x;
  }
  template <typename Int>
  void field(const std::string& path, std::vector<Int>& v) {
    const std::vector<double> d = read(path);
    v.resize(d.size());
    const double max = static_cast<double>(std::numeric_limits<Int>::max());
    const double min = static_cast<double>(std::numeric_limits<Int>::min());
    for (std::size_t i = 0; i < d.size(); ++i) v[i] = static_cast<Int>(whole(path, d[i], max, min));
  }
  void field(const std::string& path, double& x) { x = scalar(path); }
  void field(const std::string& path, std::uint64_t& x) {
    x = static_cast<std::uint64_t>(whole(path, scalar(path), 9007199254740992.0));  // 2^53
  }
  void field(const std::string& path, int& x) { x = static_cast<int>(whole(path, scalar(path), 2147483647.0)); }
  void field(const std::string& path, bool& x) { x = scalar(path) != 0.0; }
  void field(const std::string& path, Eigen::Vector2d& v) {
    const std::vector<double> d = read(path);
    if (d.size() != 2) throw InputError("checkpoint '" + file.path().string() + "': '" + path + "' is not a 2-vector");
    v = Eigen::Vector2d(d[0], d[1]);
  }
  /// A field that older checkpoints lack: read when present (and summed), else `x` keeps its default, which
  /// must be safe (such a file's writer summed no such field either).
  template <typename T>
  void added_field(const std::string& path, T& x) {
    if (file.exists(path)) field(path, x);
  }
  /// An enumeration stored as its index, which must be one of the `count` values.
  template <typename Enum>
  void choice(const std::string& path, Enum& e, int count) {
    const double k = scalar(path);
    if (!(k >= 0.0 && k < count && k == std::floor(k)))
      throw InputError("checkpoint '" + file.path().string() + "': '" + path + "' is not one of its choices");
    e = static_cast<Enum>(static_cast<int>(k));
  }
  /// After the last field: the stored checksum must be that of what was read and of `scene_toml`.
  void verify(const std::string& scene_toml) {
    checksum.add(scene_toml);
    const std::string stored = file.read_string_attribute("/", "checksum").value_or("");
    if (stored != checksum.hex())
      throw InputError("checkpoint '" + file.path().string() + "' is damaged: " +
                       (stored.empty() ? std::string("it has no checksum (made by an older wallforce?)")
                                       : "its checksum does not match its contents") +
                       "; remove it to start the run afresh");
  }
};

/// Refuses a checkpoint whose state is inconsistent (a defect in words, empty when none).
inline void refuse_defect(const std::filesystem::path& file, const std::string& where, const std::string& defect) {
  if (!defect.empty())
    throw InputError("checkpoint '" + file.string() + "' is damaged: " + where + ": " + defect +
                     "; remove it to start the run afresh");
}

/// Every series of one sampling has one entry per sample.
inline std::string series_defect(std::initializer_list<const std::vector<double>*> series) {
  for (const std::vector<double>* v : series)
    if (v->size() != (*series.begin())->size()) return "its time series differ in length";
  return {};
}

/// A chute's per-sample series: one entry per sample, the bulk stresses for the averaging samples only.
inline std::string chute_series_defect(const dem::ChuteTimeSeries& s) {
  if (std::string d = series_defect({&s.time, &s.kinetic_energy, &s.mean_velocity, &s.flow_depth, &s.phi_3d_bulk,
                                     &s.basal_shear, &s.basal_normal, &s.contact_count});
      !d.empty())
    return d;
  if (s.bulk_shear.size() != s.bulk_normal.size() || s.bulk_shear.size() > s.time.size())
    return "its bulk-stress series do not match its samples";
  return {};
}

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
  // Since 24 Dec 2026; without them the stale test discounts no drift, which is safe (neighbor_list.hpp).
  a.added_field(at + "/neighbors/drift_vx", n.drift_vx);
  a.added_field(at + "/neighbors/drift_vz", n.drift_vz);
  a.added_field(at + "/neighbors/built_at_step", n.built_at_step);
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
