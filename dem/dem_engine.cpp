#include "dem/dem_engine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "dem/contact_law.hpp"
#include "dem/parallel_loop.hpp"

namespace wallforce::dem {

namespace {

double wrap_periodic(double x, double length_x) {
  if (x >= length_x) return x - length_x;
  if (x < 0.0) return x + length_x;
  return x;
}

}  // namespace

DemEngine::DemEngine(DemSetup setup, DemState state) : setup_(std::move(setup)), state_(std::move(state)) {
  const Grains& g = state_.grains;
  if (setup_.threads < 1) throw std::invalid_argument(fmt::format("threads = {} must be >= 1", setup_.threads));
  if (!(setup_.length_x > 0.0)) throw std::invalid_argument("length_x must be in (0, inf) m");
  if (!(setup_.max_overlap_ratio > 0.0 && setup_.max_overlap_ratio < 1.0))
    throw std::invalid_argument(
        fmt::format("max_overlap_ratio = {} must be in (0, 1)", setup_.max_overlap_ratio));
  if (g.size() > 0) {
    const double m_min = *std::min_element(g.mass.begin(), g.mass.end());
    const double r_min = *std::min_element(g.radius.begin(), g.radius.end());
    check_time_step(setup_.time_step, setup_.law, m_min, r_min, setup_.shape);
    const double r_max = *std::max_element(g.radius.begin(), g.radius.end());
    if (!(setup_.length_x > 2.0 * (2.0 * r_max + setup_.skin)))
      throw std::invalid_argument(fmt::format(
          "length_x = {} m must exceed twice the neighbour reach 2 (2 r_max + skin) = {} m", setup_.length_x,
          2.0 * (2.0 * r_max + setup_.skin)));
  }
  for (PlaneWall& w : state_.walls) w.spring.resize(g.size(), 0.0);
  if (!state_.forces_current) {
    compute_forces(0.0);
    state_.forces_current = true;
  }
}

void DemEngine::advance(std::uint64_t steps) {
  Grains& g = state_.grains;
  const double dt = setup_.time_step;
  const double h = 0.5 * dt;
  const std::size_t n = g.size();
  for (std::uint64_t s = 0; s < steps; ++s) {
    for_each_index(n, setup_.threads, [&](std::size_t i) {
      g.vx[i] += h * g.fx[i] * g.inv_mass[i];
      g.vz[i] += h * g.fz[i] * g.inv_mass[i];
      g.omega[i] += h * g.torque[i] * g.inv_inertia[i];
      g.x[i] = wrap_periodic(g.x[i] + dt * g.vx[i], setup_.length_x);
      g.z[i] += dt * g.vz[i];
    });
    for (PlaneWall& w : state_.walls) w.point += dt * w.velocity;
    compute_forces(dt);
    for_each_index(n, setup_.threads, [&](std::size_t i) {
      g.vx[i] += h * g.fx[i] * g.inv_mass[i];
      g.vz[i] += h * g.fz[i] * g.inv_mass[i];
      g.omega[i] += h * g.torque[i] * g.inv_inertia[i];
    });
    for (PlaneWall& w : state_.walls) w.impulse += dt * w.force;
    ++state_.step;
  }
}

void DemEngine::compute_forces(double spring_dt) {
  if (neighbor_list_stale(state_.neighbors, state_.grains, setup_.length_x))
    neighbor_list_build(state_.neighbors, state_.grains, setup_.length_x, setup_.skin);
  compute_pair_forces(spring_dt);
  gather_forces();
  compute_wall_forces(spring_dt);
}

void DemEngine::compute_pair_forces(double spring_dt) {
  const Grains& g = state_.grains;
  NeighborList& nl = state_.neighbors;
  const std::size_t np = nl.pair_count();
  pairs_.fx.resize(np);
  pairs_.fz.resize(np);
  pairs_.branch_x.resize(np);
  pairs_.branch_z.resize(np);
  pairs_.touching.resize(np);
  pair_torque_first_.resize(np);
  pair_torque_second_.resize(np);
  const ContactLaw law = setup_.law;
  const double length_x = setup_.length_x;
  const double worst = max_over_indices(np, setup_.threads, [&](std::size_t p) -> double {
    const std::uint32_t a = nl.first[p], b = nl.second[p];
    const double dx = periodic_difference(g.x[b] - g.x[a], length_x);
    const double dz = g.z[b] - g.z[a];
    pairs_.branch_x[p] = dx;
    pairs_.branch_z[p] = dz;
    const double r_sum = g.radius[a] + g.radius[b];
    const double r2 = dx * dx + dz * dz;
    if (r2 >= r_sum * r_sum) {
      nl.spring[p] = 0.0;
      pairs_.fx[p] = pairs_.fz[p] = 0.0;
      pair_torque_first_[p] = pair_torque_second_[p] = 0.0;
      pairs_.touching[p] = 0;
      return 0.0;
    }
    const double r = std::sqrt(r2);
    const double nx = dx / r, nz = dz / r;
    const double tx = -nz, tz = nx;
    const double spin = g.omega[a] * g.radius[a] + g.omega[b] * g.radius[b];
    const double vrx = g.vx[b] - g.vx[a] - spin * tx;
    const double vrz = g.vz[b] - g.vz[a] - spin * tz;
    ContactKinematics k;
    k.overlap = r_sum - r;
    k.overlap_rate = -(vrx * nx + vrz * nz);
    k.tangential_velocity = vrx * tx + vrz * tz;
    k.effective_mass = 1.0 / (g.inv_mass[a] + g.inv_mass[b]);
    const ContactForce f = contact_force(k, nl.spring[p], law, spring_dt);
    nl.spring[p] = f.spring;
    pairs_.fx[p] = f.normal * nx + f.tangential * tx;
    pairs_.fz[p] = f.normal * nz + f.tangential * tz;
    pair_torque_first_[p] = -g.radius[a] * f.tangential;
    pair_torque_second_[p] = -g.radius[b] * f.tangential;
    pairs_.touching[p] = 1;
    return k.overlap / r_sum;
  });
  if (worst > setup_.max_overlap_ratio) {
    std::size_t bad = 0;
    double bad_ratio = 0.0;
    for (std::size_t p = 0; p < np; ++p) {
      const double r_sum = g.radius[nl.first[p]] + g.radius[nl.second[p]];
      const double ratio = (r_sum - std::hypot(pairs_.branch_x[p], pairs_.branch_z[p])) / r_sum;
      if (ratio > bad_ratio) bad_ratio = ratio, bad = p;
    }
    throw std::runtime_error(fmt::format(
        "overlap exploded at step {}: grains {} and {} overlap by {:.3g} of r_a + r_b, above "
        "max_overlap_ratio = {} (allowed range (0, 1)); reduce time_step (now {:.4g} s) or raise "
        "normal_stiffness (now {:.4g} N/m)",
        state_.step, nl.first[bad], nl.second[bad], bad_ratio, setup_.max_overlap_ratio, setup_.time_step,
        setup_.law.kn));
  }
}

void DemEngine::gather_forces() {
  Grains& g = state_.grains;
  const NeighborList& nl = state_.neighbors;
  const std::size_t n = g.size();
  const double gx = setup_.gravity.x(), gz = setup_.gravity.y();
  for_each_index(n, setup_.threads, [&](std::size_t i) {
    const double m = g.fixed[i] ? 0.0 : g.mass[i];
    double fx = m * gx, fz = m * gz, tq = 0.0;
    for (std::uint32_t p = nl.row_start[i]; p < nl.row_start[i + 1]; ++p) {
      fx -= pairs_.fx[p];
      fz -= pairs_.fz[p];
      tq += pair_torque_first_[p];
    }
    for (std::uint32_t k = nl.column_start[i]; k < nl.column_start[i + 1]; ++k) {
      const std::uint32_t p = nl.column_pair[k];
      fx += pairs_.fx[p];
      fz += pairs_.fz[p];
      tq += pair_torque_second_[p];
    }
    g.fx[i] = fx;
    g.fz[i] = fz;
    g.torque[i] = tq;
  });
}

void DemEngine::compute_wall_forces(double spring_dt) {
  Grains& g = state_.grains;
  const ContactLaw law = setup_.law;
  for (PlaneWall& w : state_.walls) {
    w.contacts.clear();
    w.force.setZero();
    // Grain a is the wall: n from the wall to the grain is w.normal; the pair normal (a -> b) is w.normal.
    const double nx = w.normal.x(), nz = w.normal.y();
    const double tx = -nz, tz = nx;
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (g.fixed[i]) continue;
      const double s = (g.x[i] - w.point.x()) * nx + (g.z[i] - w.point.y()) * nz;
      const double overlap = g.radius[i] - s;
      if (overlap <= 0.0) {
        w.spring[i] = 0.0;
        continue;
      }
      // Contact point of the grain sits at -R n from its centre: its velocity is v - omega R t.
      const double vrx = g.vx[i] - g.omega[i] * g.radius[i] * tx - w.velocity.x();
      const double vrz = g.vz[i] - g.omega[i] * g.radius[i] * tz - w.velocity.y();
      ContactKinematics k;
      k.overlap = overlap;
      k.overlap_rate = -(vrx * nx + vrz * nz);
      k.tangential_velocity = vrx * tx + vrz * tz;
      k.effective_mass = g.mass[i];
      const ContactForce f = contact_force(k, w.spring[i], law, spring_dt);
      if (overlap > setup_.max_overlap_ratio * 2.0 * g.radius[i])
        throw std::runtime_error(fmt::format(
            "overlap exploded at step {}: grain {} overlaps a wall by {:.3g} of its diameter, above "
            "max_overlap_ratio = {} (allowed range (0, 1)); reduce time_step (now {:.4g} s)",
            state_.step, i, overlap / (2.0 * g.radius[i]), setup_.max_overlap_ratio, setup_.time_step));
      w.spring[i] = f.spring;
      const double fx = f.normal * nx + f.tangential * tx;
      const double fz = f.normal * nz + f.tangential * tz;
      g.fx[i] += fx;
      g.fz[i] += fz;
      g.torque[i] += -g.radius[i] * f.tangential;
      w.force -= Eigen::Vector2d(fx, fz);
      w.contacts.push_back({static_cast<std::uint32_t>(i), overlap, f.normal, -f.tangential});
    }
  }
}

double kinetic_energy(const Grains& g) {
  double e = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i]) continue;
    e += 0.5 * g.mass[i] * (g.vx[i] * g.vx[i] + g.vz[i] * g.vz[i]);
    if (g.inv_inertia[i] > 0.0) e += 0.5 * g.omega[i] * g.omega[i] / g.inv_inertia[i];
  }
  return e;
}

double elastic_energy(const DemEngine& engine) {
  const Grains& g = engine.state().grains;
  const NeighborList& nl = engine.state().neighbors;
  const PairForces& pf = engine.pair_forces();
  const ContactLaw& law = engine.setup().law;
  double e = 0.0;
  for (std::size_t p = 0; p < nl.pair_count(); ++p) {
    if (!pf.touching[p]) continue;
    const double overlap = g.radius[nl.first[p]] + g.radius[nl.second[p]] - std::hypot(pf.branch_x[p], pf.branch_z[p]);
    e += 0.5 * law.kn * overlap * overlap + 0.5 * law.kt * nl.spring[p] * nl.spring[p];
  }
  for (const PlaneWall& w : engine.state().walls) {
    for (const WallContactRecord& c : w.contacts) {
      e += 0.5 * law.kn * c.overlap * c.overlap + 0.5 * law.kt * w.spring[c.grain] * w.spring[c.grain];
    }
  }
  return e;
}

std::size_t contact_count(const DemEngine& engine) {
  std::size_t c = 0;
  for (std::uint8_t t : engine.pair_forces().touching) c += t;
  for (const PlaneWall& w : engine.state().walls) c += w.contacts.size();
  return c;
}

}  // namespace wallforce::dem
