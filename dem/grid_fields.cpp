#include "dem/grid_fields.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wallforce::dem {

void GridFieldSums::resize(const FieldGrid& grid) {
  const std::size_t cells = grid.cells(), lines = (grid.x.count + 1) * grid.z.count;
  for (std::vector<double>* v : {&area, &mass, &mom_x, &mom_z, &mvv_xx, &mvv_zz, &mvv_xz, &fr_xx, &fr_zz, &fr_xz})
    v->assign(cells, 0.0);
  line_fx.assign(lines, 0.0);
  line_fz.assign(lines, 0.0);
  for (std::vector<double>* v : {&base_fx, &base_fz, &column_px_first, &column_px_last, &bed_fx, &bed_fz})
    v->assign(grid.x.count, 0.0);
}

void grid_add_bed_forces(GridFieldSums& s, const FieldGrid& grid, const Grains& g, std::size_t base_end) {
  if (s.area.size() != grid.cells()) s.resize(grid);
  for (std::size_t i = 0; i < base_end && i < g.size(); ++i) {
    const long ix = grid.x.index(g.x[i]);
    if (ix < 0) continue;
    s.bed_fx[static_cast<std::size_t>(ix)] -= g.fx[i];
    s.bed_fz[static_cast<std::size_t>(ix)] -= g.fz[i];
  }
  ++s.bed_records;
}

void grid_accumulate(GridFieldSums& s, const FieldGrid& grid, const Grains& g, std::size_t base_end,
                     std::size_t first_free, const NeighborList& nl, const PairForces& pf, double time) {
  if (pf.touching.size() != nl.pair_count())
    throw std::logic_error("grid_accumulate: the pair forces are not those of the current neighbour list");
  if (s.area.size() != grid.cells()) s.resize(grid);
  const std::size_t nx = grid.x.count, nz = grid.z.count;
  std::vector<double> column_px(nx, 0.0);
  for (std::size_t i = first_free; i < g.size(); ++i) {
    const long ix = grid.x.index(g.x[i]);
    if (ix < 0) continue;
    const double m = g.mass[i], vx = g.vx[i], vz = g.vz[i];
    column_px[static_cast<std::size_t>(ix)] += m * vx;
    coarse_graining::for_bins_of_grain(grid.z, g.z[i], g.radius[i], [&](std::size_t iz, double a, double w) {
      coarse_graining::add_grain_share(s, iz * nx + static_cast<std::size_t>(ix), a, w, m, vx, vz);
    });
  }
  for (std::size_t p = 0; p < nl.pair_count(); ++p) {
    if (!pf.touching[p]) continue;
    const std::size_t a = nl.first[p], b = nl.second[p];  // a < b: a base grain comes first
    const double xa = g.x[a], za = g.z[a], rx = pf.branch_x[p], rz = pf.branch_z[p], fx = pf.fx[p], fz = pf.fz[p];
    coarse_graining::for_cells_of_segment(grid.x, grid.z, xa, za, rx, rz, [&](std::size_t ix, std::size_t iz, double w) {
      coarse_graining::add_contact_share(s, iz * nx + ix, w, fx, fz, rx, rz);
    });
    if (a < base_end) {
      if (b < first_free) continue;  // the base and a prescribed grain: not the flow
      const long ix = grid.x.index(g.x[b]);
      if (ix >= 0) s.base_fx[static_cast<std::size_t>(ix)] += fx, s.base_fz[static_cast<std::size_t>(ix)] += fz;
      continue;
    }
    if (rx == 0.0) continue;
    // Lines strictly between the two centres: the force on the downstream grain of the pair.
    const double lo = std::min(xa, xa + rx), hi = std::max(xa, xa + rx);
    const double sign = rx > 0.0 ? 1.0 : -1.0;
    const double j0 = std::max(0.0, std::floor((lo - grid.x.min) / grid.x.width) + 1.0);
    for (double j = j0; j <= static_cast<double>(nx); ++j) {
      const double line = grid.x.min + j * grid.x.width;
      if (line >= hi) break;
      if (line <= lo) continue;
      const double zc = za + rz * (line - xa) / rx;
      const long iz = std::clamp(static_cast<long>(std::floor((zc - grid.z.min) / grid.z.width)), 0L,
                                 static_cast<long>(nz) - 1);
      const std::size_t k = static_cast<std::size_t>(iz) * (nx + 1) + static_cast<std::size_t>(j);
      s.line_fx[k] += sign * fx;
      s.line_fz[k] += sign * fz;
    }
  }
  if (s.samples == 0) s.column_px_first = column_px, s.first_time = time;
  s.column_px_last = std::move(column_px);
  s.last_time = time;
  ++s.samples;
}

GridFields grid_means(const GridFieldSums& s, const FieldGrid& grid) {
  GridFields f;
  const std::size_t n = grid.cells();
  for (std::vector<double>* v : {&f.phi_2d, &f.density, &f.velocity_x, &f.velocity_z, &f.sigma_xx, &f.sigma_zz,
                                 &f.tau_xz, &f.momentum_flux_xx, &f.momentum_flux_xz})
    v->assign(n, 0.0);
  if (s.samples == 0 || s.area.size() != n) return f;
  const double ns = static_cast<double>(s.samples), cell_area = grid.x.width * grid.z.width;
  const double volume = cell_area * grid.thickness;
  for (std::size_t k = 0; k < n; ++k) {
    f.phi_2d[k] = s.area[k] / (ns * cell_area);
    f.density[k] = s.mass[k] / (ns * volume);
    f.momentum_flux_xx[k] = s.mvv_xx[k] / (ns * volume);
    f.momentum_flux_xz[k] = s.mvv_xz[k] / (ns * volume);
    double kxx = 0.0, kzz = 0.0, kxz = 0.0;
    if (s.mass[k] > 0.0) {
      const double m = s.mass[k] / ns, ux = s.mom_x[k] / s.mass[k], uz = s.mom_z[k] / s.mass[k];
      f.velocity_x[k] = ux, f.velocity_z[k] = uz;
      kxx = s.mvv_xx[k] / ns - m * ux * ux;
      kzz = s.mvv_zz[k] / ns - m * uz * uz;
      kxz = s.mvv_xz[k] / ns - m * ux * uz;
    }
    f.sigma_xx[k] = (s.fr_xx[k] / ns + kxx) / volume;
    f.sigma_zz[k] = (s.fr_zz[k] / ns + kzz) / volume;
    f.tau_xz[k] = -(s.fr_xz[k] / ns + kxz) / volume;
  }
  return f;
}

GridFieldSums grid_sum(const std::vector<GridFieldSums>& blocks) {
  GridFieldSums t;
  if (blocks.empty()) return t;
  t = blocks.front();
  for (std::size_t b = 1; b < blocks.size(); ++b) {
    const GridFieldSums& s = blocks[b];
    auto add = [](std::vector<double>& to, const std::vector<double>& from) {
      for (std::size_t k = 0; k < to.size() && k < from.size(); ++k) to[k] += from[k];
    };
    add(t.area, s.area), add(t.mass, s.mass), add(t.mom_x, s.mom_x), add(t.mom_z, s.mom_z);
    add(t.mvv_xx, s.mvv_xx), add(t.mvv_zz, s.mvv_zz), add(t.mvv_xz, s.mvv_xz);
    add(t.fr_xx, s.fr_xx), add(t.fr_zz, s.fr_zz), add(t.fr_xz, s.fr_xz);
    add(t.line_fx, s.line_fx), add(t.line_fz, s.line_fz), add(t.base_fx, s.base_fx), add(t.base_fz, s.base_fz);
    add(t.bed_fx, s.bed_fx), add(t.bed_fz, s.bed_fz);
    t.samples += s.samples;
    t.bed_records += s.bed_records;
    t.wall_fx += s.wall_fx;
    t.last_time = s.last_time;
    t.column_px_last = s.column_px_last;
  }
  return t;
}

}  // namespace wallforce::dem
