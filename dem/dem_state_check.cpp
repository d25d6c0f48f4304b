#include "dem/dem_state_check.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace wallforce::dem {
namespace {

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::string grains_defect(const Grains& g) {
  const std::size_t n = g.size();
  const std::vector<std::pair<const char*, const std::vector<double>*>> arrays = {
      {"x", &g.x},           {"z", &g.z},       {"vx", &g.vx},         {"vz", &g.vz},
      {"omega", &g.omega},   {"fx", &g.fx},     {"fz", &g.fz},         {"torque", &g.torque},
      {"radius", &g.radius}, {"mass", &g.mass}, {"inv_mass", &g.inv_mass}, {"inv_inertia", &g.inv_inertia}};
  for (const auto& [name, v] : arrays) {
    if (v->size() != n) return std::string("grains/") + name + " has " + std::to_string(v->size()) + " entries for " +
                               std::to_string(n) + " grains";
    if (!all_finite(*v)) return std::string("grains/") + name + " holds a non-finite number";
  }
  if (g.fixed.size() != n) return "grains/fixed has " + std::to_string(g.fixed.size()) + " entries for " + std::to_string(n) + " grains";
  for (std::size_t i = 0; i < n; ++i) {
    if (!(g.radius[i] > 0.0)) return "grain " + std::to_string(i) + " has radius " + std::to_string(g.radius[i]) + " m (must be > 0)";
    if (!(g.mass[i] > 0.0)) return "grain " + std::to_string(i) + " has mass " + std::to_string(g.mass[i]) + " kg (must be > 0)";
    if (g.fixed[i] > 1) return "grain " + std::to_string(i) + ": fixed must be 0 or 1";
    if (g.inv_mass[i] < 0.0 || g.inv_inertia[i] < 0.0 || (g.fixed[i] && g.inv_mass[i] != 0.0))
      return "grain " + std::to_string(i) + ": inverse mass or inertia out of range for a " +
             (g.fixed[i] ? "fixed" : "free") + " grain";
  }
  return {};
}

std::string neighbors_defect(const NeighborList& nl, std::size_t n) {
  const std::size_t pairs = nl.second.size();
  if (nl.first.size() != pairs || nl.spring.size() != pairs)
    return "neighbors: first, second and spring differ in length";
  if (!all_finite(nl.spring)) return "neighbors/spring holds a non-finite number";
  if (!std::isfinite(nl.skin) || nl.skin < 0.0) return "neighbors/skin must be finite and >= 0";
  if (!std::isfinite(nl.drift_vx) || !std::isfinite(nl.drift_vz)) return "neighbors/drift_vx, drift_vz must be finite";
  if (nl.row_start.empty()) {
    if (pairs != 0) return "neighbors: pairs without row_start";
  } else {
    if (nl.row_start.size() != n + 1)
      return "neighbors/row_start has " + std::to_string(nl.row_start.size()) + " entries for " + std::to_string(n) + " grains";
    if (nl.row_start[0] != 0 || nl.row_start[n] != pairs) return "neighbors/row_start does not span the pairs";
    for (std::size_t a = 0; a < n; ++a) {
      if (nl.row_start[a + 1] < nl.row_start[a]) return "neighbors/row_start decreases at grain " + std::to_string(a);
      for (std::uint32_t p = nl.row_start[a]; p < nl.row_start[a + 1]; ++p)
        if (nl.first[p] != a || nl.second[p] >= n || nl.second[p] <= a)
          return "neighbors: pair " + std::to_string(p) + " does not belong to row " + std::to_string(a);
    }
  }
  for (const std::vector<double>* v : {&nl.x_at_build, &nl.z_at_build})
    if ((!v->empty() && v->size() != n) || !all_finite(*v)) return "neighbors: the positions at the last build do not match the grains";
  if (nl.x_at_build.size() != nl.z_at_build.size()) return "neighbors: the positions at the last build do not match the grains";
  return {};
}

}  // namespace

std::string dem_state_defect(const DemState& s) {
  if (std::string d = grains_defect(s.grains); !d.empty()) return d;
  if (std::string d = neighbors_defect(s.neighbors, s.grains.size()); !d.empty()) return d;
  if (!finite(s.fixed_impulse)) return "fixed_impulse is not finite";
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const PlaneWall& w = s.walls[k];
    if (!finite(w.point) || !finite(w.velocity) || !finite(w.force) || !finite(w.impulse) || !all_finite(w.spring) ||
        !(std::abs(w.normal.norm() - 1.0) < 1e-9))
      return "plane wall " + std::to_string(k) + ": a non-finite value or a normal that is not a unit vector";
  }
  for (std::size_t k = 0; k < s.segments.size(); ++k) {
    const SegmentWall& w = s.segments[k];
    if (!finite(w.bottom) || !finite(w.top) || !finite(w.force) || !finite(w.impulse) || !all_finite(w.spring) ||
        !((w.top - w.bottom).norm() > 0.0))
      return "segment wall " + std::to_string(k) + ": a non-finite value or no length";
  }
  return {};
}

}  // namespace wallforce::dem
