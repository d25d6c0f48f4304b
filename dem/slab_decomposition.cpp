#include "dem/slab_decomposition.hpp"

#include <algorithm>
#include <cmath>

namespace wallforce::dem {

namespace {
// A grain's kick-drift against one listed pair's distance test and (a share of) its contact law.
constexpr double kKickWork = 2.0;

// What a step changes of grain i of `from` into grain k of `to` (the engine's Grains or a Slab): its
// kinematics and its forces, which the next step's first kick reads.
template <class From, class To>
void copy_motion(const From& from, std::size_t i, To& to, std::size_t k) {
  to.x[k] = from.x[i];
  to.z[k] = from.z[i];
  to.vx[k] = from.vx[i];
  to.vz[k] = from.vz[i];
  to.omega[k] = from.omega[i];
  to.fx[k] = from.fx[i];
  to.fz[k] = from.fz[i];
  to.torque[k] = from.torque[i];
}
}  // namespace

void slab_partition(const Grains& grains, const NeighborList& list, double length_x, const std::vector<double>& share,
                    SlabCut& cut, std::vector<Slab>& slabs) {
  const std::size_t team = share.size(), n = grains.size();
  slabs.resize(team);
  const double r_max = n > 0 ? *std::max_element(grains.radius.begin(), grains.radius.end()) : length_x;
  const std::size_t columns = std::clamp<std::size_t>(static_cast<std::size_t>(length_x / (2.0 * r_max)), team,
                                                      std::size_t{1} << 16);
  std::vector<std::uint32_t>& column = cut.column;
  column.resize(n);
  const double per_length = static_cast<double>(columns) / length_x;
  for (std::size_t i = 0; i < n; ++i)
    column[i] = static_cast<std::uint32_t>(
        std::clamp(std::floor(grains.x[i] * per_length), 0.0, static_cast<double>(columns - 1)));
  // Per grain: its kick-drift and each of its listed pairs (a pair between two slabs is computed on both).
  std::vector<double>& work = cut.column_work;
  work.assign(columns, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double row = i + 1 < list.row_start.size() ? list.row_start[i + 1] - list.row_start[i] : 0.0;
    work[column[i]] += kKickWork + row;
  }
  for (std::size_t p = 0; p < list.pair_count(); ++p) work[column[list.second[p]]] += 1.0;
  double total = 0.0;
  for (double w : work) total += w;
  // Runs of columns in order, run t ending where the cumulative work reaches its cumulative share; every run
  // keeps at least one column.
  std::vector<std::uint32_t> slab_of_column(columns, 0);
  double target = 0.0, done = 0.0;
  std::size_t c = 0;
  for (std::size_t t = 0; t < team; ++t) {
    target += share[t] * total;
    slabs[t].work = 0.0;
    const std::size_t last = columns - (team - 1 - t);  // leave a column for each later run
    bool first = true;
    while (c < last && (first || t + 1 == team || done + 0.5 * work[c] < target)) {
      slab_of_column[c] = static_cast<std::uint32_t>(t);
      done += work[c];
      slabs[t].work += work[c];
      ++c;
      first = false;
    }
  }
  cut.owner.resize(n);
  for (std::size_t i = 0; i < n; ++i) cut.owner[i] = slab_of_column[column[i]];
  cut.export_slot.resize(n);
  cut.local_of.resize(team);
  cut.pairs_of.resize(team);
}

void slab_sort_pairs(std::size_t t, std::size_t team, const NeighborList& list, SlabCut& cut) {
  std::vector<std::vector<std::uint32_t>>& mine = cut.pairs_of[t];
  mine.resize(team);
  for (std::vector<std::uint32_t>& v : mine) v.clear();
  const std::size_t np = list.pair_count(), p0 = np * t / team, p1 = np * (t + 1) / team;
  const std::uint32_t* owner = cut.owner.data();
  for (std::size_t p = p0; p < p1; ++p) {
    const std::uint32_t oa = owner[list.first[p]], ob = owner[list.second[p]];
    mine[oa].push_back(static_cast<std::uint32_t>(p));
    if (ob != oa) mine[ob].push_back(static_cast<std::uint32_t>(p));
  }
}

void slab_extract(std::size_t t, const Grains& g, const NeighborList& list, const std::vector<double>& damping,
                  const std::vector<std::uint32_t>& fixed_grains, double gravity_x, double gravity_z, SlabCut& cut,
                  Slab& slab) {
  const std::size_t n = g.size();
  const std::uint32_t me = static_cast<std::uint32_t>(t);
  const std::vector<std::uint32_t>& owner = cut.owner;
  std::vector<std::uint32_t>& local_of = cut.local_of[t];
  local_of.assign(n, SlabCut::kNone);
  slab.global.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (owner[i] == me) {
      local_of[i] = static_cast<std::uint32_t>(slab.global.size());
      slab.global.push_back(static_cast<std::uint32_t>(i));
      cut.export_slot[i] = SlabCut::kNone;  // each grain's entry is written by its owner only
    }
  slab.owned = slab.global.size();
  slab.near.valid = false;
  slab.first.clear();
  slab.second.clear();
  slab.global_pair.clear();
  slab.writes_spring.clear();
  slab.spring.clear();
  slab.damping.clear();
  slab.exported.clear();
  auto local = [&](std::uint32_t i) {
    if (local_of[i] == SlabCut::kNone) {
      local_of[i] = static_cast<std::uint32_t>(slab.global.size());
      slab.global.push_back(i);
    }
    return local_of[i];
  };
  auto exports = [&](std::uint32_t i) {
    if (cut.export_slot[i] == SlabCut::kNone) {
      cut.export_slot[i] = static_cast<std::uint32_t>(slab.exported.size());
      slab.exported.push_back(local_of[i]);
    }
  };
  // The runs in order, each increasing: the list's order.
  for (const std::vector<std::vector<std::uint32_t>>& run : cut.pairs_of)
    for (const std::uint32_t p : run[t]) {
      const std::uint32_t a = list.first[p], b = list.second[p];
      const bool own_a = owner[a] == me, own_b = owner[b] == me;
      slab.first.push_back(local(a));
      slab.second.push_back(local(b));
      slab.global_pair.push_back(p);
      slab.writes_spring.push_back(own_a ? 1 : 0);
      slab.spring.push_back(list.spring[p]);
      slab.damping.push_back(damping[p]);
      if (own_a && !own_b) exports(a);
      if (own_b && !own_a) exports(b);
    }
  const std::size_t m = slab.global.size();
  for (AlignedVector<double>* v : {&slab.x, &slab.z, &slab.vx, &slab.vz, &slab.omega, &slab.fx, &slab.fz, &slab.torque,
                                 &slab.radius, &slab.inv_mass, &slab.inv_inertia, &slab.weight_x, &slab.weight_z})
    v->resize(m);
  slab.x_at_build.resize(slab.owned);
  slab.z_at_build.resize(slab.owned);
  slab.fixed_local.clear();
  slab.fixed_rank.clear();
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t i = slab.global[k];
    copy_motion(g, i, slab, k);
    slab.radius[k] = g.radius[i];
    slab.inv_mass[k] = g.inv_mass[i];
    slab.inv_inertia[k] = g.inv_inertia[i];
    const double m = g.fixed[i] ? 0.0 : g.mass[i];  // as the serial path's reset of the forces
    slab.weight_x[k] = m * gravity_x;
    slab.weight_z[k] = m * gravity_z;
    if (k < slab.owned) {
      slab.x_at_build[k] = list.x_at_build[i];
      slab.z_at_build[k] = list.z_at_build[i];
      if (g.fixed[i]) {
        slab.fixed_local.push_back(static_cast<std::uint32_t>(k));
        slab.fixed_rank.push_back(static_cast<std::uint32_t>(
            std::lower_bound(fixed_grains.begin(), fixed_grains.end(), i) - fixed_grains.begin()));
      }
    }
  }
  slab.export_buffer[0].resize(5 * slab.exported.size());
  slab.export_buffer[1].resize(5 * slab.exported.size());
  slab.touching.resize(slab.first.size());
}

void slab_link_ghosts(const SlabCut& cut, Slab& slab) {
  const std::size_t ghosts = slab.global.size() - slab.owned;
  slab.ghost_slab.resize(ghosts);
  slab.ghost_slot.resize(ghosts);
  for (std::size_t j = 0; j < ghosts; ++j) {
    const std::uint32_t i = slab.global[slab.owned + j];
    slab.ghost_slab[j] = cut.owner[i];
    slab.ghost_slot[j] = cut.export_slot[i];
  }
}

void slab_refresh(const Grains& g, const NeighborList& list, Slab& slab) {
  for (std::size_t k = 0; k < slab.owned; ++k) copy_motion(g, slab.global[k], slab, k);
  for (std::size_t p = 0; p < slab.first.size(); ++p) slab.spring[p] = list.spring[slab.global_pair[p]];
}

void slab_list_synced(std::size_t t, const SlabCut& cut, const std::vector<std::vector<std::uint32_t>>& plane_candidates,
                      const std::vector<std::vector<std::uint32_t>>& segment_candidates, bool every_mobile,
                      std::uint32_t prescribed_begin, std::uint32_t prescribed_end, Slab& slab) {
  const std::vector<std::uint32_t>& local_of = cut.local_of[t];
  slab.prescribed.clear();
  for (std::uint32_t i = prescribed_begin; i < prescribed_end && i < local_of.size(); ++i)
    if (local_of[i] < slab.owned) slab.prescribed.push_back(local_of[i]);
  std::vector<std::uint32_t>& synced = slab.synced;
  synced.clear();
  if (every_mobile) {  // fixed_local is increasing
    std::size_t f = 0;
    for (std::uint32_t k = 0; k < slab.owned; ++k) {
      if (f < slab.fixed_local.size() && slab.fixed_local[f] == k) {
        ++f;
        continue;
      }
      synced.push_back(k);
    }
    return;
  }
  for (const auto* sets : {&plane_candidates, &segment_candidates})
    for (const std::vector<std::uint32_t>& candidates : *sets)
      for (std::uint32_t i : candidates)
        if (local_of[i] < slab.owned) synced.push_back(local_of[i]);
  std::sort(synced.begin(), synced.end());
  synced.erase(std::unique(synced.begin(), synced.end()), synced.end());
}

void slab_put_synced(const Slab& slab, Grains& grains) {
  for (std::uint32_t k : slab.synced) copy_motion(slab, k, grains, slab.global[k]);
}

void slab_take_synced(Slab& slab, const Grains& grains) {
  for (std::uint32_t k : slab.synced) {
    const std::uint32_t i = slab.global[k];
    slab.fx[k] = grains.fx[i];
    slab.fz[k] = grains.fz[i];
    slab.torque[k] = grains.torque[i];
  }
}

void slab_put_positions(const Slab& slab, const std::vector<std::uint32_t>& local, Grains& grains) {
  for (std::uint32_t k : local) {
    grains.x[slab.global[k]] = slab.x[k];
    grains.z[slab.global[k]] = slab.z[k];
  }
}

void slab_take_motion(Slab& slab, const std::vector<std::uint32_t>& local, const Grains& grains) {
  for (std::uint32_t k : local) {
    const std::uint32_t i = slab.global[k];
    slab.x[k] = grains.x[i];
    slab.z[k] = grains.z[i];
    slab.vx[k] = grains.vx[i];
    slab.vz[k] = grains.vz[i];
    slab.omega[k] = grains.omega[i];
  }
}

void slab_export(Slab& slab, int parity) {
  double* out = slab.export_buffer[parity].data();
  for (std::size_t e = 0; e < slab.exported.size(); ++e) {
    const std::uint32_t k = slab.exported[e];
    out[5 * e] = slab.x[k];
    out[5 * e + 1] = slab.z[k];
    out[5 * e + 2] = slab.vx[k];
    out[5 * e + 3] = slab.vz[k];
    out[5 * e + 4] = slab.omega[k];
  }
}

void slab_import_ghosts(Slab& slab, const std::vector<Slab>& slabs, int parity) {
  const std::size_t ghosts = slab.global.size() - slab.owned;
  for (std::size_t j = 0; j < ghosts; ++j) {
    const double* in = slabs[slab.ghost_slab[j]].export_buffer[parity].data() + 5 * std::size_t{slab.ghost_slot[j]};
    const std::size_t k = slab.owned + j;
    slab.x[k] = in[0];
    slab.z[k] = in[1];
    slab.vx[k] = in[2];
    slab.vz[k] = in[3];
    slab.omega[k] = in[4];
  }
}

void slab_gather(const Slab& slab, Grains& g, NeighborList& list) {
  for (std::size_t k = 0; k < slab.owned; ++k) copy_motion(slab, k, g, slab.global[k]);
  for (std::size_t p = 0; p < slab.first.size(); ++p)
    if (slab.writes_spring[p]) list.spring[slab.global_pair[p]] = slab.spring[p];
}

bool slab_shares(const std::vector<Slab>& slabs, const std::vector<double>& seconds, double move,
                 std::vector<double>& share) {
  const std::size_t team = slabs.size();
  std::vector<double> rate(team, 0.0);
  double total = 0.0;
  for (std::size_t t = 0; t < team; ++t) {
    if (!(slabs[t].work > 0.0 && seconds[t] > 0.0)) return false;
    rate[t] = slabs[t].work / seconds[t];
    total += rate[t];
  }
  double sum = 0.0;
  for (std::size_t t = 0; t < team; ++t) {
    share[t] += move * (rate[t] / total - share[t]);
    sum += share[t];
  }
  for (double& s : share) s /= sum;
  return true;
}

}  // namespace wallforce::dem
