#include "dem/depth_profiles.hpp"

#include <algorithm>
#include <cmath>

#include "dem/dem_engine.hpp"

namespace wallforce::dem {

namespace {

// Area of a disk of radius r below the level s measured from its centre.
double disk_area_below(double s, double r) {
  if (s <= -r) return 0.0;
  if (s >= r) return M_PI * r * r;
  return r * r * (0.5 * M_PI + std::asin(s / r)) + s * std::sqrt(r * r - s * s);
}

// Calls f(bin, weight) for each bin that the interval [lo, hi] crosses, weight = fraction inside.
template <class F>
void for_bins_of_interval(const ProfileGrid& grid, double lo, double hi, F&& f) {
  const double span = hi - lo;
  const double b0 = std::floor((lo - grid.z_min) / grid.bin_width);
  const double b1 = std::floor((hi - grid.z_min) / grid.bin_width);
  const auto last = static_cast<long>(grid.bins) - 1;
  if (span <= 1e-12 * grid.bin_width) {
    const auto b = static_cast<long>(b0);
    if (b >= 0 && b <= last) f(static_cast<std::size_t>(b), 1.0);
    return;
  }
  for (long b = std::max(0L, static_cast<long>(b0)); b <= std::min(last, static_cast<long>(b1)); ++b) {
    const double z0 = grid.z_min + b * grid.bin_width;
    const double inside = std::min(hi, z0 + grid.bin_width) - std::max(lo, z0);
    if (inside > 0.0) f(static_cast<std::size_t>(b), inside / span);
  }
}

template <class F>
void for_bins_of_grain(const ProfileGrid& grid, double z, double r, F&& f) {
  const double area = M_PI * r * r;
  const double b0 = std::floor((z - r - grid.z_min) / grid.bin_width);
  const double b1 = std::floor((z + r - grid.z_min) / grid.bin_width);
  const auto last = static_cast<long>(grid.bins) - 1;
  for (long b = std::max(0L, static_cast<long>(b0)); b <= std::min(last, static_cast<long>(b1)); ++b) {
    const double z0 = grid.z_min + b * grid.bin_width;
    const double a = disk_area_in_slab(z, r, z0, z0 + grid.bin_width);
    if (a > 0.0) f(static_cast<std::size_t>(b), a, a / area);
  }
}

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
    for_bins_of_grain(grid, g.z[i], g.radius[i], [&](std::size_t b, double a, double w) {
      s.area[b] += a;
      s.mass[b] += w * m;
      s.mom_x[b] += w * m * vx;
      s.mom_z[b] += w * m * vz;
      s.mvv_xx[b] += w * m * vx * vx;
      s.mvv_zz[b] += w * m * vz * vz;
      s.mvv_xz[b] += w * m * vx * vz;
    });
  }
  for (std::size_t p = 0; p < nl.pair_count(); ++p) {
    if (!pf.touching[p]) continue;
    const double za = g.z[nl.first[p]], zb = za + pf.branch_z[p];
    const double fx = pf.fx[p], fz = pf.fz[p], rx = pf.branch_x[p], rz = pf.branch_z[p];
    for_bins_of_interval(grid, std::min(za, zb), std::max(za, zb), [&](std::size_t b, double w) {
      s.fr_xx[b] += w * fx * rx;
      s.fr_zz[b] += w * fz * rz;
      s.fr_xz[b] += w * fx * rz;
    });
  }
  ++s.samples;
}

std::vector<double> phi_2d_instant(const ProfileGrid& grid, const Grains& g) {
  std::vector<double> area(grid.bins, 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i]) continue;
    for_bins_of_grain(grid, g.z[i], g.radius[i], [&](std::size_t b, double a, double) { area[b] += a; });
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
