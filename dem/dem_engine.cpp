#include "dem/dem_engine.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include <fmt/format.h>

#include "dem/contact_law.hpp"
#include "dem/parallel_loop.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace wallforce::dem {

namespace {

double wrap_periodic(double x, double length_x) {
  return x >= length_x ? x - length_x : (x < 0.0 ? x + length_x : x);
}

// One grain's kinematics as the pair kernel reads it.
struct GrainView {
  double x, z, vx, vz, omega, radius;
};

struct PairResult {
  double fx, fz, torque_a, torque_b;
  bool touching;
  bool too_deep;  // overlap > max_overlap_ratio (r_a + r_b): the run must stop
};

// Contact law of one pair known to touch (r2 < (r_a + r_b)^2), given its branch (dx, dz) and r2 = dx^2 + dz^2;
// `spring` is updated in place.
inline PairResult contact_interaction(const GrainView& a, const GrainView& b, double dx, double dz, double r2,
                                      double& spring, double damping, const ContactLaw& law, double max_overlap_ratio,
                                      double spring_dt) {
  const double r_sum = a.radius + b.radius;
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const double nx = dx * inv_r, nz = dz * inv_r;
  const double tx = -nz, tz = nx;
  const double spin = a.omega * a.radius + b.omega * b.radius;
  const double vrx = b.vx - a.vx - spin * tx;
  const double vrz = b.vz - a.vz - spin * tz;
  ContactKinematics k;
  k.overlap = r_sum - r;
  k.overlap_rate = -(vrx * nx + vrz * nz);
  k.tangential_velocity = vrx * tx + vrz * tz;
  k.damping = damping;
  const ContactForce f = contact_force(k, spring, law, spring_dt);
  spring = f.spring;
  // Multiplication instead of the ratio's division: the check only decides whether the run stops.
  return {f.normal * nx + f.tangential * tx, f.normal * nz + f.tangential * tz, -a.radius * f.tangential,
          -b.radius * f.tangential, true, k.overlap > max_overlap_ratio * r_sum};
}

// Serial kick-drift over contiguous arrays with the staleness flag of the neighbour list, and the serial
// kick. Restrict-qualified parameters let GCC 12 vectorize the kick (SSE2); the drift loop's periodic wrap
// still keeps it scalar. Kicks = 2 applies the closing half kick of the previous step first, in the same
// operations as kick_serial(), which saves a pass over the grains per step.
template <int Kicks>
bool kick_drift_serial(std::size_t n, double h, double dt, double length_x, double limit2, double* __restrict x,
                       double* __restrict z, double* __restrict vx, double* __restrict vz, double* __restrict omega,
                       const double* __restrict fx, const double* __restrict fz, const double* __restrict torque,
                       const double* __restrict inv_mass, const double* __restrict inv_inertia,
                       const double* __restrict x0, const double* __restrict z0) {
  int moved = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double vxi = vx[i], vzi = vz[i], omegai = omega[i];
    for (int k = 0; k < Kicks; ++k) {
      vxi += h * fx[i] * inv_mass[i];
      vzi += h * fz[i] * inv_mass[i];
      omegai += h * torque[i] * inv_inertia[i];
    }
    vx[i] = vxi;
    vz[i] = vzi;
    omega[i] = omegai;
    double xi = x[i] + dt * vxi;
    xi -= xi >= length_x ? length_x : 0.0;
    xi += xi < 0.0 ? length_x : 0.0;
    x[i] = xi;
    const double zi = z[i] + dt * vzi;
    z[i] = zi;
    double ddx = xi - x0[i];
    ddx -= ddx > 0.5 * length_x ? length_x : 0.0;
    ddx += ddx < -0.5 * length_x ? length_x : 0.0;
    const double ddz = zi - z0[i];
    moved |= ddx * ddx + ddz * ddz > limit2 ? 1 : 0;
  }
  return moved != 0;
}

void kick_serial(std::size_t n, double h, double* __restrict vx, double* __restrict vz, double* __restrict omega,
                 const double* __restrict fx, const double* __restrict fz, const double* __restrict torque,
                 const double* __restrict inv_mass, const double* __restrict inv_inertia) {
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += h * fx[i] * inv_mass[i];
    vz[i] += h * fz[i] * inv_mass[i];
    omega[i] += h * torque[i] * inv_inertia[i];
  }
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
  for (SegmentWall& w : state_.segments) w.spring.resize(g.size(), 0.0);
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.fixed[i]) fixed_grains_.push_back(static_cast<std::uint32_t>(i));
  if (!state_.forces_current) {
    compute_forces(0.0, neighbor_list_stale(state_.neighbors, g, setup_.length_x), true);
    state_.forces_current = true;
  } else {
    if (state_.neighbors.x_at_build.size() != g.size())
      throw std::invalid_argument("DemState: forces_current is set but the neighbour list does not match the grains");
    record_pair_forces();
  }
}

void DemEngine::advance(std::uint64_t steps) {
  if (setup_.threads > 1) {
    advance_parallel(steps);
    return;
  }
  Grains& g = state_.grains;
  const double dt = setup_.time_step;
  const double h = 0.5 * dt;
  const std::size_t n = g.size();
  const double length_x = setup_.length_x;
  double* __restrict x = g.x.data();
  double* __restrict z = g.z.data();
  double* __restrict vx = g.vx.data();
  double* __restrict vz = g.vz.data();
  double* __restrict omega = g.omega.data();
  const double* __restrict fx = g.fx.data();
  const double* __restrict fz = g.fz.data();
  const double* __restrict torque = g.torque.data();
  const double* __restrict inv_mass = g.inv_mass.data();
  const double* __restrict inv_inertia = g.inv_inertia.data();
  for (std::uint64_t s = 0; s < steps; ++s) {
    const NeighborList& nl = state_.neighbors;
    const double* __restrict x0 = nl.x_at_build.data();
    const double* __restrict z0 = nl.z_at_build.data();
    // Kick (after the first step, also the previous step's closing kick), drift, and whether some grain moved
    // more than skin/2 since the last list build (fused in).
    const double limit2 = 0.25 * nl.skin * nl.skin;
    const bool stale = s == 0 ? kick_drift_serial<1>(n, h, dt, length_x, limit2, x, z, vx, vz, omega, fx, fz, torque,
                                                     inv_mass, inv_inertia, x0, z0)
                              : kick_drift_serial<2>(n, h, dt, length_x, limit2, x, z, vx, vz, omega, fx, fz, torque,
                                                     inv_mass, inv_inertia, x0, z0);
    for (PlaneWall& w : state_.walls) w.point += dt * w.velocity;
    // Impulses by the trapezoid rule, the same quadrature the two half kicks apply to the grains, so that
    // momentum balances close to round-off.
    const Eigen::Vector2d fixed_before = fixed_force();
    for (PlaneWall& w : state_.walls) w.impulse += h * w.force;
    for (SegmentWall& w : state_.segments) w.impulse += h * w.force;
    compute_forces(dt, stale, s + 1 == steps);
    state_.fixed_impulse += h * (fixed_before + fixed_force());
    for (PlaneWall& w : state_.walls) w.impulse += h * w.force;
    for (SegmentWall& w : state_.segments) w.impulse += h * w.force;
    ++state_.step;
  }
  // The closing half kick of the last step (the others went into the next step's kick_drift).
  if (steps > 0) kick_serial(n, h, vx, vz, omega, fx, fz, torque, inv_mass, inv_inertia);
}

namespace {
template <class T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
}  // namespace

std::size_t DemEngine::memory_bytes() const {
  const Grains& g = state_.grains;
  const NeighborList& nl = state_.neighbors;
  std::size_t b = 0;
  for (const std::vector<double>* v : {&g.x, &g.z, &g.vx, &g.vz, &g.omega, &g.fx, &g.fz, &g.torque, &g.radius, &g.mass,
                                       &g.inv_mass, &g.inv_inertia, &nl.spring, &nl.x_at_build, &nl.z_at_build,
                                       &pairs_.fx, &pairs_.fz, &pairs_.branch_x, &pairs_.branch_z,
                                       &pair_torque_first_, &pair_torque_second_, &pair_damping_})
    b += bytes_of(*v);
  for (const std::vector<std::uint32_t>* v :
       {&nl.row_start, &nl.first, &nl.second, &nl.column_start, &nl.column_pair, &contact_pair_})
    b += bytes_of(*v);
  b += bytes_of(g.fixed) + bytes_of(pairs_.touching) + bytes_of(fixed_grains_);
  for (const PlaneWall& w : state_.walls) b += bytes_of(w.spring) + bytes_of(w.contacts);
  for (const SegmentWall& w : state_.segments) b += bytes_of(w.spring) + bytes_of(w.contacts);
  return b;
}

Eigen::Vector2d DemEngine::fixed_force() const {
  const Grains& g = state_.grains;
  double fx = 0.0, fz = 0.0;
  for (std::uint32_t i : fixed_grains_) {
    fx += g.fx[i];
    fz += g.fz[i];
  }
  return Eigen::Vector2d(fx, fz);
}

void DemEngine::compute_forces(double spring_dt, bool rebuild, bool record) {
  if (rebuild) neighbor_list_build(state_.neighbors, state_.grains, setup_.length_x, setup_.skin);
  if (rebuild || pair_damping_.size() != state_.neighbors.pair_count()) update_pair_damping();
  bool too_deep = false;
  if (setup_.threads > 1) {
    too_deep = pair_loop<false, true>(spring_dt);
    gather_forces();
  } else if (record) {
    too_deep = pair_loop<true, true>(spring_dt);
  } else {
    too_deep = pair_loop<true, false>(spring_dt);
  }
  if (too_deep) report_overlap();
  compute_wall_forces(spring_dt);
  compute_segment_forces(spring_dt);
}

void DemEngine::update_pair_damping() {
  const Grains& g = state_.grains;
  const NeighborList& nl = state_.neighbors;
  pair_damping_.resize(nl.pair_count());
  for (std::size_t p = 0; p < nl.pair_count(); ++p)
    pair_damping_[p] = normal_damping(setup_.law, 1.0 / (g.inv_mass[nl.first[p]] + g.inv_mass[nl.second[p]]));
}

void DemEngine::record_pair_forces() {
  // Re-evaluates the pair forces of the current state without touching springs or grain forces: used when
  // an engine is made from a checkpoint (the recorded per-pair forces are scratch, not state).
  const std::vector<double> springs = state_.neighbors.spring;
  update_pair_damping();
  pair_loop<false, true>(0.0);
  state_.neighbors.spring = springs;
}

template <bool Scatter, bool Record>
bool DemEngine::pair_loop(double spring_dt) {
  Grains& g = state_.grains;
  NeighborList& nl = state_.neighbors;
  const std::size_t np = nl.pair_count(), n = g.size();
  constexpr bool store = !Scatter || Record;
  if (store) {
    pairs_.fx.resize(np);
    pairs_.fz.resize(np);
    pairs_.touching.resize(np);
    pair_torque_first_.resize(np);
    pair_torque_second_.resize(np);
  }
  if (Record) {
    pairs_.branch_x.resize(np);
    pairs_.branch_z.resize(np);
  }
  const ContactLaw law = setup_.law;
  const double length_x = setup_.length_x;
  const double max_ratio = setup_.max_overlap_ratio;
  const double* __restrict x = g.x.data();
  const double* __restrict z = g.z.data();
  const double* __restrict vx = g.vx.data();
  const double* __restrict vz = g.vz.data();
  const double* __restrict omega = g.omega.data();
  const double* __restrict radius = g.radius.data();
  const std::uint32_t* __restrict second = nl.second.data();
  double* __restrict spring = nl.spring.data();
  const double* __restrict cn = pair_damping_.data();
  auto view = [&](std::uint32_t i) { return GrainView{x[i], z[i], vx[i], vz[i], omega[i], radius[i]}; };
  auto store_pair = [&](std::size_t p, const PairResult& r, double dx, double dz) {
    if (store) {
      pairs_.fx[p] = r.fx;
      pairs_.fz[p] = r.fz;
      pair_torque_first_[p] = r.torque_a;
      pair_torque_second_[p] = r.torque_b;
      pairs_.touching[p] = r.touching ? 1 : 0;
    }
    if (Record) {
      pairs_.branch_x[p] = dx;
      pairs_.branch_z[p] = dz;
    }
  };

  const std::uint32_t* __restrict first = nl.first.data();
  if (!Scatter) {
    return max_over_indices(np, setup_.threads, [&](std::size_t p) -> double {
      const GrainView va = view(first[p]), vb = view(second[p]);
      const double dx = periodic_difference(vb.x - va.x, length_x), dz = vb.z - va.z;
      const double r2 = dx * dx + dz * dz, r_sum = va.radius + vb.radius;
      PairResult r{0.0, 0.0, 0.0, 0.0, false, false};
      if (r2 < r_sum * r_sum)
        r = contact_interaction(va, vb, dx, dz, r2, spring[p], cn[p], law, max_ratio, spring_dt);
      else
        spring[p] = 0.0;
      store_pair(p, r, dx, dz);
      return r.too_deep ? 1.0 : 0.0;
    }) > 0.0;
  }

  // Serial, in two passes over flat lists. Whether a listed pair touches is unpredictable in a dense flow (a
  // quarter to a third do), and so are the row lengths: a mispredicted branch per pair or per row cost more
  // than the contact law. Pass 1 only tests the distance and appends the touching pairs to a compact list
  // without branching; pass 2 runs the contact law on that list, again in one loop with no data-dependent
  // branch.
  contact_pair_.resize(np);
  std::uint32_t* __restrict contact_pair = contact_pair_.data();
  std::uint32_t contacts = 0;
  for (std::uint32_t p = 0; p < np; ++p) {
    const std::uint32_t a = first[p], b = second[p];
    const double dx = periodic_difference(x[b] - x[a], length_x), dz = z[b] - z[a];
    const double r2 = dx * dx + dz * dz, r_sum = radius[a] + radius[b];
    const bool touching = r2 < r_sum * r_sum;
    contact_pair[contacts] = p;
    contacts += touching ? 1 : 0;
    spring[p] = branchless_select(touching, spring[p], 0.0);
    if (Record) {
      pairs_.branch_x[p] = dx;
      pairs_.branch_z[p] = dz;
    }
  }
  if (Record) {
    std::fill(pairs_.fx.begin(), pairs_.fx.end(), 0.0);
    std::fill(pairs_.fz.begin(), pairs_.fz.end(), 0.0);
    std::fill(pair_torque_first_.begin(), pair_torque_first_.end(), 0.0);
    std::fill(pair_torque_second_.begin(), pair_torque_second_.end(), 0.0);
    std::fill(pairs_.touching.begin(), pairs_.touching.end(), std::uint8_t{0});
  }

  // Pass 2, scatter. Pairs run in increasing a, then b, so each grain receives first its pairs as b (increasing
  // a), then its own row (increasing b): the order gather_forces() uses, hence identical sums on any thread count.
  double* __restrict fx = g.fx.data();
  double* __restrict fz = g.fz.data();
  double* __restrict torque = g.torque.data();
  const double gx = setup_.gravity.x(), gz = setup_.gravity.y();
  for (std::size_t i = 0; i < n; ++i) {
    const double m = g.fixed[i] ? 0.0 : g.mass[i];
    fx[i] = m * gx;
    fz[i] = m * gz;
    torque[i] = 0.0;
  }
  bool too_deep = false;
  for (std::uint32_t c = 0; c < contacts; ++c) {
    const std::uint32_t p = contact_pair[c];
    const std::uint32_t a = first[p], b = second[p];
    // Recomputing the branch costs less than storing it in pass 1 for every listed pair.
    const double dx = periodic_difference(x[b] - x[a], length_x), dz = z[b] - z[a];
    const PairResult r = contact_interaction(view(a), view(b), dx, dz, dx * dx + dz * dz, spring[p], cn[p], law,
                                             max_ratio, spring_dt);
    if (Record) store_pair(p, r, dx, dz);
    fx[b] += r.fx;
    fz[b] += r.fz;
    torque[b] += r.torque_b;
    fx[a] -= r.fx;
    fz[a] -= r.fz;
    torque[a] += r.torque_a;
    too_deep |= r.too_deep;
  }
  return too_deep;
}

void DemEngine::report_overlap() const {
  const Grains& g = state_.grains;
  const NeighborList& nl = state_.neighbors;
  std::size_t bad = 0;
  double bad_ratio = 0.0;
  for (std::size_t p = 0; p < nl.pair_count(); ++p) {
    const std::uint32_t a = nl.first[p], b = nl.second[p];
    const double r_sum = g.radius[a] + g.radius[b];
    const double dx = periodic_difference(g.x[b] - g.x[a], setup_.length_x), dz = g.z[b] - g.z[a];
    const double ratio = (r_sum - std::hypot(dx, dz)) / r_sum;
    if (ratio > bad_ratio) bad_ratio = ratio, bad = p;
  }
  throw std::runtime_error(fmt::format(
      "overlap exploded at step {}: grains {} and {} overlap by {:.3g} of r_a + r_b, above "
      "max_overlap_ratio = {} (allowed range (0, 1)); reduce time_step (now {:.4g} s) or raise "
      "normal_stiffness (now {:.4g} N/m); the pair: x = ({:.6g}, {:.6g}) m, z = ({:.6g}, {:.6g}) m, "
      "v = ({:.3g}, {:.3g}) and ({:.3g}, {:.3g}) m/s, fixed = ({}, {})",
      state_.step, nl.first[bad], nl.second[bad], bad_ratio, setup_.max_overlap_ratio, setup_.time_step,
      setup_.law.kn, g.x[nl.first[bad]], g.x[nl.second[bad]], g.z[nl.first[bad]], g.z[nl.second[bad]],
      g.vx[nl.first[bad]], g.vz[nl.first[bad]], g.vx[nl.second[bad]], g.vz[nl.second[bad]], g.fixed[nl.first[bad]],
      g.fixed[nl.second[bad]]));
}

// Several threads, one parallel region per call, so that a step costs four barriers and no thread start-up
// (entering a region wakes the team; at 2000 grains a step takes some 40 us). Per step:
//   kick-drift (omp for) | list rebuild, wall motion, impulses (single) | phase A: pair forces of the rows of
//   the thread's own block of grains, the serial path's two passes | phase B: the thread's grains summed in
//   the serial scatter's order | walls, impulses, step count (single).
// The arithmetic and the order of every sum are the serial path's, so the state is bitwise the same for any
// thread count. Exceptions (a deep overlap, a bad list) cannot leave an OpenMP region: the single blocks catch
// them, every thread stops at the next barrier, and the call rethrows after the region.
void DemEngine::advance_parallel(std::uint64_t steps) {
  Grains& g = state_.grains;
  NeighborList& nl = state_.neighbors;
  const double dt = setup_.time_step, h = 0.5 * dt, length_x = setup_.length_x;
  const double max_ratio = setup_.max_overlap_ratio;
  const ContactLaw law = setup_.law;
  const std::size_t n = g.size();
  const int threads = setup_.threads;
  constexpr std::size_t kPad = 64;  // one flag per cache line
  std::vector<std::uint8_t> moved(static_cast<std::size_t>(threads) * kPad, 0), deep(moved.size(), 0);
  thread_contacts_.resize(static_cast<std::size_t>(threads));
  bool failed = false;
  std::exception_ptr error;
  Eigen::Vector2d fixed_before = Eigen::Vector2d::Zero();
  double* x = g.x.data();
  double* z = g.z.data();
  double* vx = g.vx.data();
  double* vz = g.vz.data();
  double* omega = g.omega.data();
  double* fx = g.fx.data();
  double* fz = g.fz.data();
  double* torque = g.torque.data();
  const double* inv_mass = g.inv_mass.data();
  const double* inv_inertia = g.inv_inertia.data();
  const double* radius = g.radius.data();
  const double gx = setup_.gravity.x(), gz = setup_.gravity.y();
#pragma omp parallel num_threads(threads)
  {
#ifdef _OPENMP
    const int tid = omp_get_thread_num(), team = omp_get_num_threads();
#else
    const int tid = 0, team = 1;
#endif
    for (std::uint64_t s = 0; s < steps; ++s) {
      const int kicks = s == 0 ? 1 : 2;
      const double* x0 = nl.x_at_build.data();
      const double* z0 = nl.z_at_build.data();
      const double limit2 = 0.25 * nl.skin * nl.skin;
      std::uint8_t my_moved = 0;
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < kicks; ++k) {
          vx[i] += h * fx[i] * inv_mass[i];
          vz[i] += h * fz[i] * inv_mass[i];
          omega[i] += h * torque[i] * inv_inertia[i];
        }
        x[i] = wrap_periodic(x[i] + dt * vx[i], length_x);
        z[i] += dt * vz[i];
        const double ddx = periodic_difference(x[i] - x0[i], length_x);
        const double ddz = z[i] - z0[i];
        my_moved |= ddx * ddx + ddz * ddz > limit2 ? 1 : 0;
      }
      moved[static_cast<std::size_t>(tid) * kPad] = my_moved;
#pragma omp barrier
      const bool record = s + 1 == steps;
#pragma omp single
      {
        try {
          bool stale = false;
          for (int t = 0; t < threads; ++t) stale |= moved[static_cast<std::size_t>(t) * kPad] != 0;
          for (PlaneWall& w : state_.walls) w.point += dt * w.velocity;
          fixed_before = fixed_force();
          for (PlaneWall& w : state_.walls) w.impulse += h * w.force;
          for (SegmentWall& w : state_.segments) w.impulse += h * w.force;
          if (stale) neighbor_list_build(nl, g, length_x, setup_.skin);
          if (stale || pair_damping_.size() != nl.pair_count()) update_pair_damping();
          if (record) {
            const std::size_t np = nl.pair_count();
            for (std::vector<double>* v : {&pairs_.fx, &pairs_.fz, &pair_torque_first_, &pair_torque_second_,
                                           &pairs_.branch_x, &pairs_.branch_z})
              v->resize(np);
            pairs_.touching.resize(np);
          }
        } catch (...) {
          error = std::current_exception();
          failed = true;
        }
      }
      if (failed) break;  // read after the single's barrier: the same for every thread
      // Thread t owns the grains [g0, g1) and so the rows of the list [row_start[g0], row_start[g1]). Phase A: the
      // serial two passes on its rows, the touching pairs' forces kept in its compact list. Phase B: each grain's
      // sum in the serial scatter's order, which is increasing pair index: first the pairs of lower threads whose
      // b it owns (their rows come first), then its own rows in order (pairs whose b a higher thread owns are
      // left to that thread).
      const std::size_t g0 = n * static_cast<std::size_t>(tid) / static_cast<std::size_t>(team);
      const std::size_t g1 = n * static_cast<std::size_t>(tid + 1) / static_cast<std::size_t>(team);
      const std::uint32_t* first = nl.first.data();
      const std::uint32_t* second = nl.second.data();
      ThreadContacts& mine = thread_contacts_[static_cast<std::size_t>(tid)];
      {
        const std::size_t p0 = nl.row_start[g0], p1 = nl.row_start[g1];
        double* spring = nl.spring.data();
        const double* cn = pair_damping_.data();
        mine.pair.resize(p1 - p0);
        std::uint32_t count = 0;
        for (std::size_t p = p0; p < p1; ++p) {
          const std::uint32_t a = first[p], b = second[p];
          const double dx = periodic_difference(x[b] - x[a], length_x), dz = z[b] - z[a];
          const double r2 = dx * dx + dz * dz, r_sum = radius[a] + radius[b];
          const bool touching = r2 < r_sum * r_sum;
          mine.pair[count] = static_cast<std::uint32_t>(p);
          count += touching ? 1 : 0;
          spring[p] = branchless_select(touching, spring[p], 0.0);
          if (record) {
            pairs_.branch_x[p] = dx;
            pairs_.branch_z[p] = dz;
            pairs_.touching[p] = touching ? 1 : 0;
            pairs_.fx[p] = pairs_.fz[p] = pair_torque_first_[p] = pair_torque_second_[p] = 0.0;
          }
        }
        mine.count = count;
        mine.fx.resize(count);
        mine.fz.resize(count);
        mine.torque_a.resize(count);
        mine.torque_b.resize(count);
        std::uint8_t my_deep = 0;
        for (std::uint32_t c = 0; c < count; ++c) {
          const std::uint32_t p = mine.pair[c];
          const std::uint32_t a = first[p], b = second[p];
          const double dx = periodic_difference(x[b] - x[a], length_x), dz = z[b] - z[a];
          const GrainView va{x[a], z[a], vx[a], vz[a], omega[a], radius[a]};
          const GrainView vb{x[b], z[b], vx[b], vz[b], omega[b], radius[b]};
          const PairResult r =
              contact_interaction(va, vb, dx, dz, dx * dx + dz * dz, spring[p], cn[p], law, max_ratio, dt);
          mine.fx[c] = r.fx;
          mine.fz[c] = r.fz;
          mine.torque_a[c] = r.torque_a;
          mine.torque_b[c] = r.torque_b;
          if (record) {
            pairs_.fx[p] = r.fx;
            pairs_.fz[p] = r.fz;
            pair_torque_first_[p] = r.torque_a;
            pair_torque_second_[p] = r.torque_b;
          }
          my_deep |= r.too_deep ? 1 : 0;
        }
        deep[static_cast<std::size_t>(tid) * kPad] = my_deep;
      }
#pragma omp barrier
      for (std::size_t i = g0; i < g1; ++i) {
        const double m = g.fixed[i] ? 0.0 : g.mass[i];
        fx[i] = m * gx;
        fz[i] = m * gz;
        torque[i] = 0.0;
      }
      for (int u = 0; u < tid; ++u) {
        const ThreadContacts& lower = thread_contacts_[static_cast<std::size_t>(u)];
        for (std::uint32_t c = 0; c < lower.count; ++c) {
          const std::uint32_t b = second[lower.pair[c]];
          if (b < g0 || b >= g1) continue;
          fx[b] += lower.fx[c];
          fz[b] += lower.fz[c];
          torque[b] += lower.torque_b[c];
        }
      }
      for (std::uint32_t c = 0; c < mine.count; ++c) {
        const std::uint32_t p = mine.pair[c];
        const std::uint32_t a = first[p], b = second[p];
        if (b < g1) {
          fx[b] += mine.fx[c];
          fz[b] += mine.fz[c];
          torque[b] += mine.torque_b[c];
        }
        fx[a] -= mine.fx[c];
        fz[a] -= mine.fz[c];
        torque[a] += mine.torque_a[c];
      }
#pragma omp barrier
#pragma omp single
      {
        try {
          for (int t = 0; t < threads; ++t)
            if (deep[static_cast<std::size_t>(t) * kPad]) report_overlap();
          compute_wall_forces(dt);
          compute_segment_forces(dt);
          state_.fixed_impulse += h * (fixed_before + fixed_force());
          for (PlaneWall& w : state_.walls) w.impulse += h * w.force;
          for (SegmentWall& w : state_.segments) w.impulse += h * w.force;
          ++state_.step;
        } catch (...) {
          error = std::current_exception();
          failed = true;
        }
      }
      if (failed) break;
    }
    if (!failed && steps > 0) {
      // The closing half kick of the last step.
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        vx[i] += h * fx[i] * inv_mass[i];
        vz[i] += h * fz[i] * inv_mass[i];
        omega[i] += h * torque[i] * inv_inertia[i];
      }
    }
  }
  if (error) std::rethrow_exception(error);
}

void DemEngine::gather_forces() {
  Grains& g = state_.grains;
  const NeighborList& nl = state_.neighbors;
  const std::size_t n = g.size();
  const double gx = setup_.gravity.x(), gz = setup_.gravity.y();
  for_each_index(n, setup_.threads, [&](std::size_t i) {
    const double m = g.fixed[i] ? 0.0 : g.mass[i];
    double fx = m * gx, fz = m * gz, tq = 0.0;
    for (std::uint32_t k = nl.column_start[i]; k < nl.column_start[i + 1]; ++k) {
      const std::uint32_t p = nl.column_pair[k];
      fx += pairs_.fx[p];
      fz += pairs_.fz[p];
      tq += pair_torque_second_[p];
    }
    for (std::uint32_t p = nl.row_start[i]; p < nl.row_start[i + 1]; ++p) {
      fx -= pairs_.fx[p];
      fz -= pairs_.fz[p];
      tq += pair_torque_first_[p];
    }
    g.fx[i] = fx;
    g.fz[i] = fz;
    g.torque[i] = tq;
  });
}

Eigen::Vector2d DemEngine::wall_contact(std::size_t i, double overlap, double nx, double nz,
                                        const Eigen::Vector2d& wall_velocity, double spring_dt, double& spring,
                                        ContactForce& f) {
  // The wall is grain a, of infinite mass; the grain is b; n points from the wall to the grain, t = (-n_z, n_x).
  Grains& g = state_.grains;
  if (overlap > setup_.max_overlap_ratio * 2.0 * g.radius[i])
    throw std::runtime_error(fmt::format(
        "overlap exploded at step {}: grain {} overlaps a wall by {:.3g} of its diameter, above "
        "max_overlap_ratio = {} (allowed range (0, 1)); reduce time_step (now {:.4g} s)",
        state_.step, i, overlap / (2.0 * g.radius[i]), setup_.max_overlap_ratio, setup_.time_step));
  const double tx = -nz, tz = nx;
  // Contact point of the grain sits at -R n from its centre: its velocity is v - omega R t.
  const double vrx = g.vx[i] - g.omega[i] * g.radius[i] * tx - wall_velocity.x();
  const double vrz = g.vz[i] - g.omega[i] * g.radius[i] * tz - wall_velocity.y();
  ContactKinematics k;
  k.overlap = overlap;
  k.overlap_rate = -(vrx * nx + vrz * nz);
  k.tangential_velocity = vrx * tx + vrz * tz;
  k.damping = normal_damping(setup_.law, g.mass[i]);
  f = contact_force(k, spring, setup_.law, spring_dt);
  spring = f.spring;
  const double fx = f.normal * nx + f.tangential * tx;
  const double fz = f.normal * nz + f.tangential * tz;
  g.fx[i] += fx;
  g.fz[i] += fz;
  g.torque[i] += -g.radius[i] * f.tangential;
  return Eigen::Vector2d(fx, fz);
}

void DemEngine::compute_wall_forces(double spring_dt) {
  const Grains& g = state_.grains;
  for (PlaneWall& w : state_.walls) {
    w.contacts.clear();
    w.force.setZero();
    const double nx = w.normal.x(), nz = w.normal.y();
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (g.fixed[i]) continue;
      const double s = (g.x[i] - w.point.x()) * nx + (g.z[i] - w.point.y()) * nz;
      const double overlap = g.radius[i] - s;
      if (overlap <= 0.0) {
        w.spring[i] = 0.0;
        continue;
      }
      ContactForce f;
      const Eigen::Vector2d on_grain = wall_contact(i, overlap, nx, nz, w.velocity, spring_dt, w.spring[i], f);
      w.force -= on_grain;
      w.contacts.push_back({static_cast<std::uint32_t>(i), overlap, f.normal, -f.tangential});
    }
  }
}

void DemEngine::compute_segment_forces(double spring_dt) {
  const Grains& g = state_.grains;
  for (SegmentWall& w : state_.segments) {
    w.contacts.clear();
    w.force.setZero();
    const double x_lo = std::min(w.bottom.x(), w.top.x()), x_hi = std::max(w.bottom.x(), w.top.x());
    const double z_lo = std::min(w.bottom.y(), w.top.y()), z_hi = std::max(w.bottom.y(), w.top.y());
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double r = g.radius[i];
      // Bounding-box rejection keeps the loop a few compares per grain away from the wall.
      if (g.fixed[i] || g.x[i] < x_lo - r || g.x[i] > x_hi + r || g.z[i] < z_lo - r || g.z[i] > z_hi + r) {
        w.spring[i] = 0.0;
        continue;
      }
      const SegmentGeometry c = segment_contact(g.x[i], g.z[i], r, w);
      if (c.overlap <= 0.0) {
        w.spring[i] = 0.0;
        continue;
      }
      ContactForce f;
      const Eigen::Vector2d on_grain =
          wall_contact(i, c.overlap, c.nx, c.nz, Eigen::Vector2d::Zero(), spring_dt, w.spring[i], f);
      w.force -= on_grain;
      w.contacts.push_back({static_cast<std::uint32_t>(i), c.overlap, -on_grain.x(), -on_grain.y(), f.normal,
                            c.contact_z, c.face});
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
  for (const SegmentWall& w : engine.state().segments)
    for (const SegmentContactRecord& c : w.contacts)
      e += 0.5 * law.kn * c.overlap * c.overlap + 0.5 * law.kt * w.spring[c.grain] * w.spring[c.grain];
  return e;
}

std::size_t contact_count(const DemEngine& engine) {
  std::size_t c = 0;
  for (std::uint8_t t : engine.pair_forces().touching) c += t;
  for (const PlaneWall& w : engine.state().walls) c += w.contacts.size();
  for (const SegmentWall& w : engine.state().segments) c += w.contacts.size();
  return c;
}

}  // namespace wallforce::dem
