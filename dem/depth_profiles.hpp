#pragma once
// Coarse-grained depth profiles of a flow periodic in x, in bins of width dz along z.
//
//   phi_2D(z)   = <sum_i A_i(bin)> / (L dz), A_i(bin) the exact area of grain i's disk section in the slab
//   phi_3D      = (2/3) phi_2D for spheres (monolayer of thickness d, as the paper); = phi_2D for disks
//   u(z)        = <sum_i w_i m_i v_i> / <sum_i w_i m_i>,  w_i = A_i(bin) / A_i (mass-weighted)
//   T(z)        = (<sum w m |v|^2> / <sum w m> - |u|^2) / 2   (2D granular temperature, m^2/s^2)
//   sigma_ab    = contact + kinetic, compressive positive, V = L dz t (t = out-of-plane thickness):
//     contact   = (1/V) <sum_pairs f_ab F_a r_b>,  F the force on the second grain, r = x_second - x_first,
//                 f_ab the fraction of the branch segment's z-extent inside the bin (line splitting)
//     kinetic   = (1/V) (<sum w m v_a v_b> - <sum w m v_a><sum w m v_b> / <sum w m>)
//   tau_xz      = -sigma_xz: the downslope shear stress that the material above a level exerts on the
//                 material below (positive in a downslope flow). Paper notation: y == z here.
// Averages <.> are over samples; contacts with base grains count (their branch starts at z = 0).
#include <cstddef>
#include <vector>

#include "dem/grain_shape.hpp"
#include "dem/grains.hpp"
#include "dem/neighbor_list.hpp"

namespace wallforce::dem {

struct PairForces;

struct ProfileGrid {
  double z_min = 0.0;       // m, bottom of the first bin
  double bin_width = 0.0;   // m
  std::size_t bins = 0;
  double length_x = 0.0;    // m
  double thickness = 0.0;   // m, out-of-plane thickness for stresses
  bool operator==(const ProfileGrid&) const = default;
};

/// Time sums over samples; plain data so that it can be checkpointed.
struct ProfileSums {
  std::size_t samples = 0;
  std::vector<double> area, mass, mom_x, mom_z, mvv_xx, mvv_zz, mvv_xz;
  std::vector<double> fr_xx, fr_zz, fr_xz;
  void resize(std::size_t bins);
  bool operator==(const ProfileSums&) const = default;
};

struct DepthProfiles {
  double bin_width = 0.0;  // m
  std::vector<double> z;   // m, bin centres
  std::vector<double> phi_2d, phi_3d;
  std::vector<double> velocity_x;          // m/s
  std::vector<double> temperature;         // m^2/s^2
  std::vector<double> sigma_xx_contact, sigma_xx_kinetic;  // Pa
  std::vector<double> sigma_zz_contact, sigma_zz_kinetic;  // Pa
  std::vector<double> tau_xz_contact, tau_xz_kinetic;      // Pa
};

/// Exact area of a disk of radius r centred at z_c inside the slab [z0, z1].
double disk_area_in_slab(double z_c, double r, double z0, double z1);

void profile_accumulate(ProfileSums& sums, const ProfileGrid& grid, const Grains& grains,
                        const NeighborList& neighbors, const PairForces& pairs);

/// phi_2D profile of one configuration (flowing grains only), for instantaneous flow depths.
std::vector<double> phi_2d_instant(const ProfileGrid& grid, const Grains& grains);

DepthProfiles profile_finish(const ProfileSums& sums, const ProfileGrid& grid, GrainShape shape);

/// Flow depth from a phi_2D profile: phi_ref = the largest 3-bin running mean above z_base; the top is the
/// highest level where phi crosses phi_ref / 2 (linear interpolation); h = top - z_base. 0 if no grains.
double flow_depth(const std::vector<double>& phi_2d, const ProfileGrid& grid, double z_base);

/// A profile's value at height z0: linear between the bin centres z (increasing), the end value beyond them.
double profile_at(const std::vector<double>& z, const std::vector<double>& values, double z0);

}  // namespace wallforce::dem
