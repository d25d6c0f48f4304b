#include "dem/wall/wall_measures.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/statistics.hpp"
#include "dem/depth_profiles.hpp"

namespace wallforce::dem {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kOccupied = 0.3;  // phi_2D above which a field cell holds material (dense flow ~0.8)

}  // namespace

ForceStatistics force_statistics(const WallSeries& s, std::size_t first, std::size_t blocks) {
  ForceStatistics r;
  const std::vector<double> fn(s.normal.begin() + static_cast<long>(first), s.normal.end());
  const std::vector<double> ft(s.tangential.begin() + static_cast<long>(first), s.tangential.end());
  r.normal = block_average(fn, blocks);
  r.tangential = block_average(ft, blocks);
  const double t_q = student_t_975(blocks - 1);
  r.normal_ci = t_q * r.normal.standard_error;
  r.tangential_ci = t_q * r.tangential.standard_error;
  std::vector<double> ratios;
  for (std::size_t k = first; k < s.max_ratio.size(); ++k)
    if (s.max_ratio[k] > 0.0) ratios.push_back(s.max_ratio[k]);
  if (!ratios.empty()) {
    r.max_ratio_mean = std::accumulate(ratios.begin(), ratios.end(), 0.0) / static_cast<double>(ratios.size());
    double var = 0.0;
    for (double x : ratios) var += (x - r.max_ratio_mean) * (x - r.max_ratio_mean);
    r.max_ratio_std = std::sqrt(var / static_cast<double>(ratios.size()));
    r.max_ratio_median = quantile(ratios, 0.5);
    r.max_ratio_p95 = quantile(ratios, 0.95);
  }
  return r;
}

void add_grain_fields(WallFieldSums& f, const Grains& g, std::size_t first, double x_grid, double cell) {
  for (std::size_t i = first; i < g.size(); ++i) {
    const long ix = static_cast<long>(std::floor((g.x[i] - x_grid) / cell));
    const long iz = static_cast<long>(std::floor(g.z[i] / cell));
    if (ix < 0 || iz < 0 || ix >= static_cast<long>(f.nx) || iz >= static_cast<long>(f.nz)) continue;
    const std::size_t k = static_cast<std::size_t>(iz) * f.nx + static_cast<std::size_t>(ix);
    f.area[k] += M_PI * g.radius[i] * g.radius[i];
    f.mass[k] += g.mass[i];
    f.mom_x[k] += g.mass[i] * g.vx[i];
    f.mom_z[k] += g.mass[i] * g.vz[i];
  }
  ++f.samples;
}

WallFields average_fields(const WallFieldSums& f, double cell, std::size_t nx_up, double z_base) {
  WallFields out;
  out.nx = f.nx, out.nz = f.nz, out.cell = cell;
  for (std::size_t ix = 0; ix < f.nx; ++ix) out.x.push_back((static_cast<double>(ix) - static_cast<double>(nx_up) + 0.5) * cell);
  for (std::size_t iz = 0; iz < f.nz; ++iz) out.z.push_back((static_cast<double>(iz) + 0.5) * cell - z_base);
  const double samples = static_cast<double>(std::max<std::uint64_t>(f.samples, 1));
  out.phi_2d.resize(f.nx * f.nz);
  out.velocity_x.resize(f.nx * f.nz);
  out.velocity_z.resize(f.nx * f.nz);
  for (std::size_t k = 0; k < f.nx * f.nz; ++k) {
    out.phi_2d[k] = f.area[k] / (samples * cell * cell);
    out.velocity_x[k] = f.mass[k] > 0.0 ? f.mom_x[k] / f.mass[k] : 0.0;
    out.velocity_z[k] = f.mass[k] > 0.0 ? f.mom_z[k] / f.mass[k] : 0.0;
  }
  ProfileGrid column_grid;
  column_grid.z_min = 0.0;
  column_grid.bin_width = cell;
  column_grid.bins = f.nz;
  out.surface_height.resize(f.nx);
  for (std::size_t ix = 0; ix < f.nx; ++ix) {
    std::vector<double> phi(f.nz);
    for (std::size_t iz = 0; iz < f.nz; ++iz) phi[iz] = out.phi_2d[iz * f.nx + ix];
    out.surface_height[ix] = flow_depth(phi, column_grid, z_base);
  }
  return out;
}

DeadZone measure_dead_zone(const WallFields& f, double v_t, std::size_t nx_up, double z_base) {
  DeadZone r;
  const double cell = f.cell;
  r.dead.resize(f.nx * f.nz);
  for (std::size_t k = 0; k < f.nx * f.nz; ++k)
    r.dead[k] = f.phi_2d[k] > kOccupied && std::hypot(f.velocity_x[k], f.velocity_z[k]) < v_t ? 1.0 : 0.0;
  r.dead_height.resize(f.nx);
  for (std::size_t ix = 0; ix < f.nx; ++ix) {
    // Dead height: the highest dead cell with no moving material below it. Cells the time average leaves
    // nearly empty (phi_2D <= 0.3: centre binning in a locally ordered packing) do not interrupt it.
    std::size_t top = 0;
    for (std::size_t iz = 0; iz < f.nz; ++iz) {
      const std::size_t k = iz * f.nx + ix;
      if (r.dead[k] > 0.0) top = iz + 1;
      else if (f.phi_2d[k] > kOccupied) break;
    }
    r.dead_height[ix] = top > 0 ? std::max(0.0, static_cast<double>(top) * cell - z_base) : 0.0;
  }
  // The columns upstream of the wall with a dead cell above the bed, contiguous from the wall up to gaps of
  // two columns (its thin upstream tail flickers in the time average).
  std::size_t gap = 0;
  for (std::size_t ix = nx_up; ix-- > 0;) {
    if (r.dead_height[ix] <= 0.0) {
      if (++gap > 2) break;
      continue;
    }
    r.columns = nx_up - ix;
    gap = 0;
  }
  for (std::size_t ix = nx_up - r.columns; ix < nx_up; ++ix) r.area += r.dead_height[ix] * cell;
  const double L = static_cast<double>(r.columns) * cell;
  r.length = L;
  // alpha_zm: the paper's triangle (Fig. 5) of length L and the dead height at the wall (largest of the three
  // columns next to it), tan = h_dz / L;
  // the triangle of the same length and area is kept beside it (the dead zone is not a triangle).
  for (std::size_t ix = nx_up - std::min<std::size_t>(r.columns, 3); ix < nx_up; ++ix)
    r.height = std::max(r.height, r.dead_height[ix]);
  r.alpha_zm_deg = L > 0.0 ? std::atan(r.height / L) / kDeg : 0.0;
  r.alpha_zm_area_deg = L > 0.0 ? std::atan(2.0 * r.area / (L * L)) / kDeg : 0.0;
  return r;
}

FreeSurface measure_free_surface(const WallFields& out, const WallFieldSums& f, std::size_t nx_up,
                                 std::size_t dead_columns, double wall_height) {
  FreeSurface r;
  // Free-surface angle: least-squares line of h(x) over the influence zone [-L, 0) (at least 3 columns).
  const std::size_t n = std::min(nx_up, std::max<std::size_t>(dead_columns, 3));
  const std::vector<double> x(out.x.begin() + static_cast<long>(nx_up - n), out.x.begin() + static_cast<long>(nx_up));
  const std::vector<double> h(out.surface_height.begin() + static_cast<long>(nx_up - n),
                              out.surface_height.begin() + static_cast<long>(nx_up));
  r.alpha_sl_deg = std::atan(least_squares_slope(x, h)) / kDeg;
  if (nx_up > 0) r.h2 = std::max(0.0, out.surface_height[nx_up - 1] - wall_height);
  double px = 0.0, pz = 0.0;
  for (std::size_t ix = nx_up >= 2 ? nx_up - 2 : 0; ix < nx_up; ++ix)
    for (std::size_t iz = 0; iz < f.nz; ++iz)
      if (out.z[iz] > wall_height) px += f.mom_x[iz * f.nx + ix], pz += f.mom_z[iz * f.nx + ix];
  r.alpha_deg = px != 0.0 || pz != 0.0 ? std::atan2(pz, px) / kDeg : 0.0;
  return r;
}

BasalFriction measure_basal_friction(const WallFieldSums& f, double bin, std::size_t nb_up, double thickness,
                                     double L, int degree) {
  BasalFriction r;
  const double samples = static_cast<double>(std::max<std::uint64_t>(f.samples, 1));
  std::vector<double> xi, mu;
  for (std::size_t b = 0; b < f.basal_bins; ++b) {
    const double x = (static_cast<double>(b) - static_cast<double>(nb_up) + 0.5) * bin;
    const double area = samples * bin * thickness;
    const double tau = f.basal_fx[b] / area, sigma = -f.basal_fz[b] / area;
    r.x.push_back(x);
    r.shear_stress.push_back(tau);
    r.normal_stress.push_back(sigma);
    r.friction.push_back(sigma > 0.0 ? tau / sigma : 0.0);
    if (L > 0.0 && x >= -L && x < 0.0 && sigma > 0.0) xi.push_back(x / L), mu.push_back(tau / sigma);
  }
  r.fit = polynomial_fit(xi, mu, degree);
  r.mu_zm = r.fit.empty() ? 0.0 : polynomial_value(r.fit, -1.0 / 3.0);
  return r;
}

double surface_height_near_inlet(const WallFields& out, std::size_t nx_up, double channel_upstream, double d) {
  double height = 0.0;
  std::size_t columns = 0;
  const double cell = out.cell;
  for (std::size_t k = 0; k < nx_up; ++k) {
    const double from_inlet = (static_cast<double>(k) + 0.5) * cell - (channel_upstream - static_cast<double>(nx_up) * cell);
    if (from_inlet >= 10.0 * d && from_inlet <= 20.0 * d) height += out.surface_height[k], ++columns;
  }
  return columns > 0 ? height / static_cast<double>(columns) : 0.0;
}

std::vector<double> column_surface_heights(const GridFields& f, const FieldGrid& grid, double z_base) {
  const std::size_t nx = grid.x.count, nz = grid.z.count;
  ProfileGrid column;
  column.z_min = grid.z.min;
  column.bin_width = grid.z.width;
  column.bins = nz;
  std::vector<double> h(nx, 0.0), phi(nz);
  if (f.phi_2d.size() != grid.cells()) return h;
  for (std::size_t ix = 0; ix < nx; ++ix) {
    for (std::size_t iz = 0; iz < nz; ++iz) phi[iz] = f.phi_2d[iz * nx + ix];
    h[ix] = flow_depth(phi, column, z_base);
  }
  return h;
}

double channel_uniform_depth(const std::vector<double>& surface, std::size_t first, std::size_t count,
                             double flat_tolerance) {
  if (count < 2 || first + count > surface.size()) return 0.0;
  // Least-squares line over the window, columns numbered from its centre.
  const double centre = 0.5 * static_cast<double>(count - 1);
  double mean = 0.0, sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < count; ++k) mean += surface[first + k];
  mean /= static_cast<double>(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double t = static_cast<double>(k) - centre;
    sxy += t * (surface[first + k] - mean), sxx += t * t;
  }
  const double change = sxy / sxx * static_cast<double>(count - 1);
  return mean > 0.0 && std::abs(change) < flat_tolerance * mean ? mean : 0.0;
}

InfluenceZone measure_influence_zone(const std::vector<double>& surface, std::size_t nx_up, double cell, double h1,
                                     std::size_t margin, std::size_t inlet_columns,
                                     const std::vector<double>& wall_free) {
  InfluenceZone r;
  nx_up = std::min(nx_up, surface.size());
  const bool profile = !wall_free.empty();
  if (profile) nx_up = std::min(nx_up, wall_free.size());
  auto smoothed = [&](const std::vector<double>& h, std::size_t ix) {
    const std::size_t lo = ix >= 4 ? ix - 4 : 0, hi = std::min(nx_up, ix + 5);
    double sum = 0.0;
    for (std::size_t k = lo; k < hi; ++k) sum += h[k];
    return sum / static_cast<double>(hi - lo);
  };
  std::size_t undisturbed = 0;  // first undisturbed column from the wall; 0: none found
  bool found = false;
  for (std::size_t ix = nx_up; ix-- > 0;)
    if (smoothed(surface, ix) <= (1.0 + kUndisturbedTolerance) * (profile ? smoothed(wall_free, ix) : h1)) {
      undisturbed = ix, found = true;
      break;
    }
  r.length = static_cast<double>(nx_up - (found ? undisturbed + 1 : 0)) * cell;
  const std::size_t wanted = found && undisturbed + 1 >= margin ? undisturbed + 1 - margin : 0;
  r.inlet_reached = !found || wanted < inlet_columns;
  r.line_in = std::min(std::max(wanted, inlet_columns), nx_up > 0 ? nx_up - 1 : 0);
  return r;
}

ChannelFlow measure_channel_flow(const GridFieldSums& s, const FieldGrid& grid, const std::vector<double>& surface,
                                 std::size_t b, std::size_t e) {
  ChannelFlow r;
  const std::size_t nx = grid.x.count, nz = grid.z.count;
  e = std::min(e, nx);
  if (b >= e || s.samples == 0 || s.mass.size() != grid.cells()) return r;
  double mass = 0.0, mom = 0.0, h = 0.0;
  for (std::size_t ix = b; ix < e; ++ix) {
    for (std::size_t iz = 0; iz < nz; ++iz) mass += s.mass[iz * nx + ix], mom += s.mom_x[iz * nx + ix];
    h += ix < surface.size() ? surface[ix] : 0.0;
  }
  const double per_column = static_cast<double>(s.samples) * static_cast<double>(e - b) * grid.x.width * grid.thickness;
  r.h = h / static_cast<double>(e - b);
  r.mass_flux = mom / per_column;
  r.u = mass > 0.0 ? mom / mass : 0.0;
  return r;
}

double load_weighted_friction(const GridFieldSums& s, std::size_t b, std::size_t e) {
  double fx = 0.0, fz = 0.0;
  for (std::size_t ix = b; ix < e && ix < s.base_fx.size(); ++ix) fx += s.base_fx[ix], fz += s.base_fz[ix];
  return fz > 0.0 ? -fx / fz : 0.0;
}

BlockInterval block_interval(const std::vector<double>& v) {
  BlockInterval r;
  if (v.empty()) return r;
  const double n = static_cast<double>(v.size());
  r.mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  if (v.size() < 2) return r;
  double var = 0.0;
  for (double x : v) var += (x - r.mean) * (x - r.mean);
  r.ci = student_t_975(v.size() - 1) * std::sqrt(var / (n - 1.0) / n);
  return r;
}

}  // namespace wallforce::dem
