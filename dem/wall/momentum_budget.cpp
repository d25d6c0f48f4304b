#include "dem/wall/momentum_budget.hpp"

#include <algorithm>
#include <cmath>

namespace wallforce::dem {

namespace {

struct Section {
  double flux = 0.0, stress = 0.0, k = 0.0, beta = 0.0;
};

// The line j's flux, stress and k, beta from the columns either side of it (rows above z_min).
Section section(const GridFieldSums& s, const FieldGrid& grid, std::size_t j, double z_min) {
  Section r;
  const std::size_t nx = grid.x.count, nz = grid.z.count;
  const double ns = static_cast<double>(s.samples), t = grid.thickness;
  double mvv = 0.0, mass = 0.0, mom = 0.0, pxx = 0.0, pzz = 0.0;
  std::size_t columns = 0;
  for (std::size_t ix = j > 0 ? j - 1 : 0; ix <= j && ix < nx; ++ix, ++columns)
    for (std::size_t iz = 0; iz < nz; ++iz) {
      if (grid.z.lower(iz) + 0.5 * grid.z.width < z_min) continue;
      const std::size_t k = iz * nx + ix;
      mvv += s.mvv_xx[k], mass += s.mass[k], mom += s.mom_x[k];
      // P = contact + kinetic (the latter per cell: fluctuations about the cell's own mean velocity)
      const double kin_xx = s.mass[k] > 0.0 ? s.mvv_xx[k] - s.mom_x[k] * s.mom_x[k] / s.mass[k] : 0.0;
      const double kin_zz = s.mass[k] > 0.0 ? s.mvv_zz[k] - s.mom_z[k] * s.mom_z[k] / s.mass[k] : 0.0;
      pxx += s.fr_xx[k] + kin_xx, pzz += s.fr_zz[k] + kin_zz;
    }
  if (columns == 0 || ns == 0.0) return r;
  r.flux = mvv / (static_cast<double>(columns) * ns * grid.x.width * t);
  for (std::size_t iz = 0; iz < nz; ++iz) r.stress += s.line_fx[iz * (nx + 1) + j];
  r.stress /= ns * t;
  r.k = pzz != 0.0 ? pxx / pzz : 0.0;
  r.beta = mom != 0.0 ? mvv * mass / (mom * mom) : 0.0;
  return r;
}

}  // namespace

MomentumBudget momentum_budget(const GridFieldSums& s, const FieldGrid& grid, std::size_t line_in,
                               std::size_t line_out, double z_top, double gravity, double theta) {
  MomentumBudget b;
  const std::size_t nx = grid.x.count, nz = grid.z.count;
  if (s.samples == 0 || s.mass.size() != grid.cells() || line_in >= line_out || line_out > nx) return b;
  const double ns = static_cast<double>(s.samples), t = grid.thickness;
  const Section in = section(s, grid, line_in, -HUGE_VAL), out = section(s, grid, line_out, z_top);
  b.flux_in = in.flux, b.stress_in = in.stress, b.k_in = in.k, b.beta_in = in.beta;
  b.flux_out = out.flux, b.stress_out = out.stress, b.k_out = out.k, b.beta_out = out.beta;
  double mass = 0.0, fx = 0.0, fz = 0.0, bed_x = 0.0, bed_z = 0.0, dp = 0.0;
  const bool bed = s.bed_records > 0 && s.bed_fx.size() == nx;
  for (std::size_t ix = line_in; ix < line_out; ++ix) {
    for (std::size_t iz = 0; iz < nz; ++iz) mass += s.mass[iz * nx + ix];
    fx += s.base_fx[ix], fz += s.base_fz[ix];
    if (bed) bed_x += s.bed_fx[ix], bed_z += s.bed_fz[ix];
    dp += s.column_px_last[ix] - s.column_px_first[ix];
  }
  b.mass = mass / (ns * t);
  b.weight = b.mass * gravity * std::sin(theta);
  b.weight_normal = b.mass * gravity * std::cos(theta);
  b.basal_shear_sampled = fx / (ns * t);
  const double nb = bed ? static_cast<double>(s.bed_records) : ns;
  b.basal_shear = bed ? bed_x / (nb * t) : b.basal_shear_sampled;
  b.bed_normal_load = (bed ? bed_z : fz) / (nb * t);
  const double span = s.last_time - s.first_time;
  b.momentum_change = span > 0.0 ? dp / (span * t) : 0.0;
  b.wall_force = b.flux_in + b.stress_in - b.flux_out - b.stress_out + b.weight + b.basal_shear - b.momentum_change;
  b.wall_force_sampled = s.wall_fx / (ns * t);
  return b;
}

MomentumBudget momentum_budget_over_lines(const GridFieldSums& s, const FieldGrid& grid, std::size_t first_in,
                                          std::size_t last_in, std::size_t line_out, double z_top, double gravity,
                                          double theta) {
  MomentumBudget mean;
  using Term = double MomentumBudget::*;
  static constexpr Term terms[] = {
      &MomentumBudget::flux_in,      &MomentumBudget::stress_in,          &MomentumBudget::flux_out,
      &MomentumBudget::stress_out,   &MomentumBudget::weight,             &MomentumBudget::basal_shear,
      &MomentumBudget::momentum_change, &MomentumBudget::bed_normal_load, &MomentumBudget::weight_normal,
      &MomentumBudget::mass,         &MomentumBudget::wall_force,         &MomentumBudget::wall_force_sampled,
      &MomentumBudget::basal_shear_sampled, &MomentumBudget::k_in,        &MomentumBudget::beta_in,
      &MomentumBudget::k_out,        &MomentumBudget::beta_out};
  std::size_t n = 0;
  for (std::size_t j = first_in; j <= last_in && j < line_out; ++j, ++n) {
    const MomentumBudget b = momentum_budget(s, grid, j, line_out, z_top, gravity, theta);
    for (Term t : terms) mean.*t += b.*t;
  }
  if (n > 0)
    for (Term t : terms) mean.*t /= static_cast<double>(n);
  return mean;
}

}  // namespace wallforce::dem
