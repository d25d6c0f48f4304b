#pragma once
// A plane wall: the half-plane behind a line through `point` with unit `normal` pointing to the grains.
// A grain of radius R whose centre is at signed distance s from the line touches it with overlap R - s.
// Contacts use the same contact_force as grain pairs (the wall plays grain a, with infinite mass: m_eff = m).
// Per-grain tangential springs (a grain touches a plane at most once) and per-contact force accounting:
// every step the wall lists its contacts with their forces, and accumulates the total force and impulse,
// which is what the wall-force scene reads.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace wallforce::dem {

struct WallContactRecord {
  std::uint32_t grain = 0;
  double overlap = 0.0;     // m
  double normal = 0.0;      // N, force on the wall along -normal (push)
  double tangential = 0.0;  // N, force on the wall along the wall tangent (-n_z, n_x)
};

struct PlaneWall {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();     // m
  Eigen::Vector2d normal = Eigen::Vector2d(0.0, 1.0);  // unit, towards the grains
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s, rigid translation of the wall surface
  std::vector<double> spring;                          // per grain, m
  std::vector<WallContactRecord> contacts;             // contacts of the last force evaluation
  Eigen::Vector2d force = Eigen::Vector2d::Zero();     // N, total force on the wall, last evaluation
  Eigen::Vector2d impulse = Eigen::Vector2d::Zero();   // N s, time integral of the force (trapezoid rule)

  bool operator==(const PlaneWall& o) const {
    return point == o.point && normal == o.normal && velocity == o.velocity && spring == o.spring &&
           force == o.force && impulse == o.impulse;
  }
};

}  // namespace wallforce::dem
