#pragma once
// A wall of finite height: the line segment from `bottom` to `top` (zero thickness), the obstacle of
// Faug et al., PRE 80, 021305 (2009), Sec. II B 2 (a wall normal to the bed, x/d = 900 in the paper).
//
// Geometry (segment_contact): the closest point of the segment to a grain centre p is
//   c = a + s (b - a),  s = clamp(((p - a).(b - a)) / |b - a|^2, 0, 1),
// the grain touches with overlap delta = R - |p - c|, and the contact normal points from c to p. So a grain
// meets the upstream face (0 < s < 1, n_x < 0), the downstream face (0 < s < 1, n_x > 0) or the top end
// (s = 1, n along p - top: a rounded corner of zero radius), and a segment being convex, a grain touches it
// at most once: one tangential spring per grain suffices.
// Contacts use the one contact law (contact_law.hpp) with the wall as grain a of infinite mass
// (m_eff = m of the grain), exactly as PlaneWall.
// Per-contact records (Eq. 7): the engine lists every contact of the last force evaluation with its force
// on the wall; `force` is their sum and `impulse` its time integral (trapezoid rule, as the grains' kicks).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace wallforce::dem {

enum class SegmentFace : std::uint8_t { upstream = 0, top = 1, downstream = 2, bottom = 3 };

struct SegmentContactRecord {
  std::uint32_t grain = 0;
  double overlap = 0.0;   // m
  double force_x = 0.0;   // N, force of the grain on the wall
  double force_z = 0.0;   // N
  double normal = 0.0;    // N, normal contact force magnitude N (>= 0)
  double contact_z = 0.0; // m, height of the contact point
  SegmentFace face = SegmentFace::upstream;
};

struct SegmentWall {
  Eigen::Vector2d bottom = Eigen::Vector2d::Zero();  // m
  Eigen::Vector2d top = Eigen::Vector2d(0.0, 1.0);   // m
  std::vector<double> spring;                        // per grain, m
  std::vector<SegmentContactRecord> contacts;        // contacts of the last force evaluation
  Eigen::Vector2d force = Eigen::Vector2d::Zero();   // N, total force of the grains on the wall
  Eigen::Vector2d impulse = Eigen::Vector2d::Zero(); // N s, time integral of `force`

  bool operator==(const SegmentWall& o) const {
    return bottom == o.bottom && top == o.top && spring == o.spring && force == o.force && impulse == o.impulse;
  }
};

struct SegmentGeometry {
  double overlap = 0.0;  // m, > 0 in contact
  double nx = 0.0, nz = 0.0;  // unit normal from the wall to the grain centre
  double contact_z = 0.0;     // m, the closest point's height
  SegmentFace face = SegmentFace::upstream;
};

/// Closest-point geometry of a grain (centre x, z, radius r) against the segment; overlap <= 0: no contact.
inline SegmentGeometry segment_contact(double x, double z, double r, const SegmentWall& w) {
  const double ax = w.bottom.x(), az = w.bottom.y();
  const double ex = w.top.x() - ax, ez = w.top.y() - az;
  const double s = std::clamp(((x - ax) * ex + (z - az) * ez) / (ex * ex + ez * ez), 0.0, 1.0);
  const double cx = ax + s * ex, cz = az + s * ez;
  const double dx = x - cx, dz = z - cz;
  const double dist = std::sqrt(dx * dx + dz * dz);
  SegmentGeometry g;
  g.overlap = r - dist;
  if (g.overlap <= 0.0 || dist == 0.0) {
    g.overlap = std::min(g.overlap, 0.0);
    return g;
  }
  g.nx = dx / dist;
  g.nz = dz / dist;
  g.contact_z = cz;
  // Which side of the directed segment bottom -> top the centre lies on: left (cross > 0) is upstream for
  // a segment pointing up (+z) with the flow along +x.
  const double cross = ex * dz - ez * dx;
  g.face = s >= 1.0 ? SegmentFace::top : s <= 0.0 ? SegmentFace::bottom
                                                   : (cross > 0.0 ? SegmentFace::upstream : SegmentFace::downstream);
  return g;
}

}  // namespace wallforce::dem
