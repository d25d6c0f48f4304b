#include "dem/depth_profiles.hpp"

#include <algorithm>
#include <cmath>

#include "dem/coarse_graining.hpp"
#include "dem/dem_engine.hpp"

namespace wallforce::dem {

namespace {

using coarse_graining::disk_area_below;

Bins z_bins(const ProfileGrid& grid) { return {grid.z_min, grid.bin_width, grid.bins}; }

}  // namespace

double disk_area_in_slab(double z_c, double r, double z0, double z1) {
  return disk_area_below(z1 - z_c, r) - disk_area_below(z0 - z_c, r);
}

void ProfileSums::resize(std::size_t bins) {
  for (std::vector<double>* v : {&area, &mass, &mom_x, &mom_z, &mvv_xx, &mvv_zz, &mvv_xz, &fr_xx, &fr_zz, &fr_xz})
    v->assign(bins, 0.0);
}

void profile_accumulate(ProfileSums& s, const ProfileGrid& grid, const Grains& g, const NeighborList& nl,
                        const PairForces& pf) {
  if (s.area.size() != grid.bins) s.resize(grid.bins);
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i]) continue;
    const double m = g.mass[i], vx = g.vx[i], vz = g.vz[i];
    coarse_graining::for_bins_of_grain(z_bins(grid), g.z[i], g.radius[i], [&](std::size_t b, double a, double w) {
      coarse_graining::add_grain_share(s, b, a, w, m, vx, vz);
    });
  }
  for (std::size_t p = 0; p < nl.pair_count(); ++p) {
    if (!pf.touching[p]) continue;
    const double za = g.z[nl.first[p]], zb = za + pf.branch_z[p];
    const double fx = pf.fx[p], fz = pf.fz[p], rx = pf.branch_x[p], rz = pf.branch_z[p];
    coarse_graining::for_bins_of_interval(z_bins(grid), std::min(za, zb), std::max(za, zb), [&](std::size_t b, double w) {
      coarse_graining::add_contact_share(s, b, w, fx, fz, rx, rz);
    });
  }
  ++s.samples;
}

std::vector<double> phi_2d_instant(const ProfileGrid& grid, const Grains& g) {
  std::vector<double> area(grid.bins, 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i]) continue;
    coarse_graining::for_bins_of_grain(z_bins(grid), g.z[i], g.radius[i], [&](std::size_t b, double a, double) { area[b] += a; });
  }
  for (double& a : area) a /= grid.length_x * grid.bin_width;
  return area;
}

DepthProfiles profile_finish(const ProfileSums& s, const ProfileGrid& grid, GrainShape shape) {
  DepthProfiles p;
  p.bin_width = grid.bin_width;
  const std::size_t n = grid.bins;
  for (std::vector<double>* v : {&p.z, &p.phi_2d, &p.phi_3d, &p.velocity_x, &p.temperature, &p.sigma_xx_contact,
                                 &p.sigma_xx_kinetic, &p.sigma_zz_contact, &p.sigma_zz_kinetic, &p.tau_xz_contact,
                                 &p.tau_xz_kinetic})
    v->assign(n, 0.0);
  const double ns = s.samples > 0 ? static_cast<double>(s.samples) : 1.0;
  const double volume = grid.length_x * grid.bin_width * grid.thickness;
  for (std::size_t b = 0; b < n && b < s.area.size(); ++b) {
    p.z[b] = grid.z_min + (b + 0.5) * grid.bin_width;
    p.phi_2d[b] = s.area[b] / ns / (grid.length_x * grid.bin_width);
    p.phi_3d[b] = shape == GrainShape::sphere ? 2.0 / 3.0 * p.phi_2d[b] : p.phi_2d[b];
    p.sigma_xx_contact[b] = s.fr_xx[b] / ns / volume;
    p.sigma_zz_contact[b] = s.fr_zz[b] / ns / volume;
    p.tau_xz_contact[b] = -s.fr_xz[b] / ns / volume;
    if (s.mass[b] <= 0.0) continue;
    const double m = s.mass[b] / ns;
    const double ux = s.mom_x[b] / s.mass[b], uz = s.mom_z[b] / s.mass[b];
    p.velocity_x[b] = ux;
    p.temperature[b] = 0.5 * ((s.mvv_xx[b] + s.mvv_zz[b]) / s.mass[b] - ux * ux - uz * uz);
    p.sigma_xx_kinetic[b] = (s.mvv_xx[b] / ns - m * ux * ux) / volume;
    p.sigma_zz_kinetic[b] = (s.mvv_zz[b] / ns - m * uz * uz) / volume;
    p.tau_xz_kinetic[b] = -(s.mvv_xz[b] / ns - m * ux * uz) / volume;
  }
  return p;
}

double profile_at(const std::vector<double>& z, const std::vector<double>& v, double z0) {
  const std::size_t n = std::min(z.size(), v.size());
  if (n == 0) return 0.0;
  if (z0 <= z[0]) return v[0];
  for (std::size_t b = 1; b < n; ++b)
    if (z0 <= z[b]) {
      const double f = (z0 - z[b - 1]) / (z[b] - z[b - 1]);
      return (1.0 - f) * v[b - 1] + f * v[b];
    }
  return v[n - 1];
}

double flow_depth(const std::vector<double>& phi, const ProfileGrid& grid, double z_base) {
  const std::size_t n = phi.size();
  if (n < 3) return 0.0;
  double ref = 0.0;
  for (std::size_t b = 1; b + 1 < n; ++b) {
    const double zc = grid.z_min + (b + 0.5) * grid.bin_width;
    if (zc < z_base) continue;
    ref = std::max(ref, (phi[b - 1] + phi[b] + phi[b + 1]) / 3.0);
  }
  if (ref <= 0.0) return 0.0;
  const double half = 0.5 * ref;
  for (std::size_t b = n - 1; b > 0; --b) {
    if (phi[b - 1] >= half && phi[b] < half) {
      const double z0 = grid.z_min + (b - 0.5) * grid.bin_width;
      const double top = z0 + grid.bin_width * (phi[b - 1] - half) / (phi[b - 1] - phi[b]);
      return std::max(0.0, top - z_base);
    }
  }
  return 0.0;
}

}  // namespace wallforce::dem
