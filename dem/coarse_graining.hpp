#pragma once
// The coarse-graining kernels every measured field shares (the chute's depth profiles, depth_profiles.hpp,
// and the wall scene's x-z fields, grid_fields.hpp): a grain is spread over bins along z by the exact area of
// its disk in each slab, and a contact's branch segment (centre to centre) is split between the bins it crosses
// by the fraction of its length in each ("line splitting": the contact stress whose divergence is the contact
// force density, so the momentum balance of any union of bins holds term by term; Goldhirsch, Granular Matter
// 12, 239 (2010); Weinhart et al., Granular Matter 14, 289 (2012), the MercuryDPM coarse-graining).
#include <algorithm>
#include <cmath>
#include <cstddef>

namespace wallforce::dem {

/// Equal bins along one axis: bin b is [min + b width, min + (b + 1) width), b < count.
struct Bins {
  double min = 0.0, width = 0.0;
  std::size_t count = 0;
  double lower(std::size_t b) const { return min + static_cast<double>(b) * width; }
  /// The bin holding v, or -1 outside.
  long index(double v) const {
    const double b = std::floor((v - min) / width);
    return b >= 0.0 && b < static_cast<double>(count) ? static_cast<long>(b) : -1;
  }
};

namespace coarse_graining {

/// Area of a disk of radius r below the level s measured from its centre.
inline double disk_area_below(double s, double r) {
  if (s <= -r) return 0.0;
  if (s >= r) return M_PI * r * r;
  return r * r * (0.5 * M_PI + std::asin(s / r)) + s * std::sqrt(r * r - s * s);
}

/// Calls f(bin, weight) for each bin that the interval [lo, hi] crosses, weight = the fraction inside.
template <class F>
void for_bins_of_interval(const Bins& bins, double lo, double hi, F&& f) {
  const double span = hi - lo;
  const double b0 = std::floor((lo - bins.min) / bins.width);
  const double b1 = std::floor((hi - bins.min) / bins.width);
  const auto last = static_cast<long>(bins.count) - 1;
  if (span <= 1e-12 * bins.width) {
    const auto b = static_cast<long>(b0);
    if (b >= 0 && b <= last) f(static_cast<std::size_t>(b), 1.0);
    return;
  }
  for (long b = std::max(0L, static_cast<long>(b0)); b <= std::min(last, static_cast<long>(b1)); ++b) {
    const double z0 = bins.min + b * bins.width;
    const double inside = std::min(hi, z0 + bins.width) - std::max(lo, z0);
    if (inside > 0.0) f(static_cast<std::size_t>(b), inside / span);
  }
}

/// Calls f(bin, area, weight) for each slab a disk of radius r centred at z crosses: its area there and
/// the fraction of the disk's area that is.
template <class F>
void for_bins_of_grain(const Bins& bins, double z, double r, F&& f) {
  const double area = M_PI * r * r;
  const double b0 = std::floor((z - r - bins.min) / bins.width);
  const double b1 = std::floor((z + r - bins.min) / bins.width);
  const auto last = static_cast<long>(bins.count) - 1;
  for (long b = std::max(0L, static_cast<long>(b0)); b <= std::min(last, static_cast<long>(b1)); ++b) {
    const double z0 = bins.min + b * bins.width;
    const double a = disk_area_below(z0 + bins.width - z, r) - disk_area_below(z0 - z, r);
    if (a > 0.0) f(static_cast<std::size_t>(b), a, a / area);
  }
}

/// Adds a grain's share w (of its mass m) with area a to bin k of sums holding area, mass, momentum and
/// momentum-flux vectors (the chute's profiles and the x-z grid alike).
template <class Sums>
void add_grain_share(Sums& s, std::size_t k, double a, double w, double m, double vx, double vz) {
  s.area[k] += a;
  s.mass[k] += w * m;
  s.mom_x[k] += w * m * vx;
  s.mom_z[k] += w * m * vz;
  s.mvv_xx[k] += w * m * vx * vx;
  s.mvv_zz[k] += w * m * vz * vz;
  s.mvv_xz[k] += w * m * vx * vz;
}

/// Adds a contact's share w of its branch (r) and force (F on the second grain) to bin k.
template <class Sums>
void add_contact_share(Sums& s, std::size_t k, double w, double fx, double fz, double rx, double rz) {
  s.fr_xx[k] += w * fx * rx;
  s.fr_zz[k] += w * fz * rz;
  s.fr_xz[k] += w * fx * rz;
}

/// Line splitting on a grid: calls f(ix, iz, weight) for each cell of x_bins x z_bins that the segment from
/// (xa, za) to (xa + rx, za + rz) crosses, weight = the fraction of its length inside (parts off the grid
/// are left out). The cuts are where it crosses grid lines; each piece lies in the cell of its midpoint. Up to
/// 62 cuts are made (a branch 30 cells long); beyond, the last piece spans several cells and goes to its midpoint's.
template <class F>
void for_cells_of_segment(const Bins& x_bins, const Bins& z_bins, double xa, double za, double rx, double rz, F&& f) {
  double cuts[64];
  std::size_t n = 0;
  cuts[n++] = 0.0;
  auto add_cuts = [&](const Bins& bins, double a, double r) {
    if (std::abs(r) <= 1e-12 * bins.width) return;
    const double lo = std::min(a, a + r), hi = std::max(a, a + r);
    for (double line = bins.min + std::ceil((lo - bins.min) / bins.width) * bins.width; line < hi && n < 63;
         line += bins.width)
      if (line > lo) cuts[n++] = (line - a) / r;
  };
  add_cuts(x_bins, xa, rx);
  add_cuts(z_bins, za, rz);
  cuts[n++] = 1.0;
  std::sort(cuts, cuts + n);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double w = cuts[k + 1] - cuts[k];
    if (w <= 0.0) continue;
    const double t = 0.5 * (cuts[k] + cuts[k + 1]);
    const long ix = x_bins.index(xa + t * rx), iz = z_bins.index(za + t * rz);
    if (ix >= 0 && iz >= 0) f(static_cast<std::size_t>(ix), static_cast<std::size_t>(iz), w);
  }
}

}  // namespace coarse_graining
}  // namespace wallforce::dem
