#include "dem/dem_engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "dem/contact_law.hpp"
#include "dem/double8.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace wallforce::dem {

struct PairRecord {  // PairForces and the pair torques as the kernels write them
  double *fx, *fz, *torque_a, *torque_b, *branch_x, *branch_z;
  std::uint8_t* touching;
};

namespace {

// Wall clock for the load balance of the slabs (advance_slabs()).
double clock_seconds() {
#ifdef _OPENMP
  return omp_get_wtime();
#else
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
#endif
}

// The grain arrays the pair kernels read.
struct GrainArrays {
  const double *x, *z, *vx, *vz, *omega, *radius;
};

// What the law reads of a touching pair (a, b): the branch from a to b, b's velocity relative to a's, the sum
// of the spins' contact-point speeds and the radii. Of one pair (double) or of eight (Double8).
template <class Real>
struct PairKinematicsOf {
  Real dx, dz, dvx, dvz, spin, radius_a, radius_b;
};
using PairKinematics = PairKinematicsOf<double>;

template <class Real>
struct PairResultOf {
  Real fx, fz, torque_a, torque_b;
  MaskOf<Real> too_deep;  // overlap > max_overlap_ratio (r_a + r_b): the run must stop
};
using PairResult = PairResultOf<double>;

// Pair p = (a, b) of the grain arrays, its branch taken across the periodic boundary.
inline PairKinematics pair_kinematics(const GrainArrays& g, std::uint32_t a, std::uint32_t b, double length_x) {
  return {periodic_difference(g.x[b] - g.x[a], length_x),
          g.z[b] - g.z[a],
          g.vx[b] - g.vx[a],
          g.vz[b] - g.vz[a],
          g.omega[a] * g.radius[a] + g.omega[b] * g.radius[b],
          g.radius[a],
          g.radius[b]};
}

// Contact law of one pair known to touch (r^2 < (r_a + r_b)^2); `spring` is updated in place. With
// Real = Double8, of eight pairs, each lane to the bits of one pair.
template <class Real>
inline PairResultOf<Real> contact_interaction(const PairKinematicsOf<Real>& pk, Real& spring, Real damping,
                                              const ContactLaw& law, double max_overlap_ratio, double spring_dt) {
  using std::sqrt;
  const Real r_sum = pk.radius_a + pk.radius_b;
  const Real r = sqrt(pk.dx * pk.dx + pk.dz * pk.dz);
  const Real inv_r = Real(1.0) / r;
  const Real nx = pk.dx * inv_r, nz = pk.dz * inv_r;
  const Real tx = -nz, tz = nx;
  const Real vrx = pk.dvx - pk.spin * tx;
  const Real vrz = pk.dvz - pk.spin * tz;
  ContactKinematicsOf<Real> k;
  k.overlap = r_sum - r;
  k.overlap_rate = -(vrx * nx + vrz * nz);
  k.tangential_velocity = vrx * tx + vrz * tz;
  k.damping = damping;
  const ContactForceOf<Real> f = contact_force(k, spring, law, spring_dt);
  spring = f.spring;
  // Multiplication instead of the ratio's division: the check only decides whether the run stops.
  return {f.normal * nx + f.tangential * tx, f.normal * nz + f.tangential * tz, -pk.radius_a * f.tangential,
          -pk.radius_b * f.tangential, k.overlap > max_overlap_ratio * r_sum};
}

// One flag per thread and step parity, a cache line apart: what the threads of a step tell each other (some
// grain moved more than skin/2, some overlap too deep). Step s's flags are read after its barrier and written
// again at step s + 2, after a barrier every reader has passed.
class TeamFlags {
 public:
  explicit TeamFlags(int threads) : threads_(static_cast<std::size_t>(threads)), flags_(2 * threads_ * kPad, 0) {}
  std::uint8_t& at(std::uint64_t s, int t) { return flags_[((s & 1) * threads_ + static_cast<std::size_t>(t)) * kPad]; }
  bool any(std::uint64_t s, int team) {
    bool any = false;
    for (int t = 0; t < team; ++t) any |= at(s, t) != 0;
    return any;
  }

 private:
  static constexpr std::size_t kPad = 64;
  std::size_t threads_;
  std::vector<std::uint8_t> flags_;
};

// This thread's number and its team's size (0 and 1 outside OpenMP).
struct TeamMember {
  int tid, team;
};
TeamMember team_member() {
#ifdef _OPENMP
  return {omp_get_thread_num(), omp_get_num_threads()};
#else
  return {0, 1};
#endif
}


// The force computation is two passes over flat lists. Whether a listed pair touches is unpredictable in a
// dense flow (a quarter to a third do), and so are the row lengths: a mispredicted branch per pair or per row
// cost more than the contact law. Pass 1 only tests the distance and appends the touching pairs to a compact
// list without branching; pass 2 runs the contact law on that list, again in one loop with no data-dependent
// branch. Both serve one thread (all pairs) and each slab of a team (its pairs).

// Pass 1's test of pair p = (a, b), without a branch: p is appended to touching_pair (at `count`) when the
// grains touch, and a pair that does not touch has its spring set to zero.
struct PairDistance {
  double dx, dz, r2, r_sum;
  bool touching;
};
inline PairDistance pair_distance(const double* __restrict x, const double* __restrict z,
                                  const double* __restrict radius, std::uint32_t a, std::uint32_t b, std::uint32_t p,
                                  double length_x, double* __restrict spring, std::uint32_t* __restrict touching_pair,
                                  std::uint32_t& count) {
  const double dx = periodic_difference(x[b] - x[a], length_x), dz = z[b] - z[a];
  const double r2 = dx * dx + dz * dz, r_sum = radius[a] + radius[b];
  const bool touching = r2 < r_sum * r_sum;
  touching_pair[count] = p;
  count += touching ? 1 : 0;
  spring[p] = branchless_select(touching, spring[p], 0.0);
  return {dx, dz, r2, r_sum, touching};
}

// Where pass 1 puts the listed pairs within `reach` of touching (r < r_a + r_b + reach), and how many.
struct NearOut {
  std::uint32_t *pair, *first, *second;
  double reach;
  std::uint32_t count;
};

// Pass 1 over the n listed pairs: the touching ones go to `touching_pair`; returns how many touch. The spring
// of a pair that does not touch is set to zero (pass 2 updates the others), and Record keeps each pair's branch
// and flag, its force zeroed for pass 2. With `near`, the pairs within near->reach of touching go there too.
template <bool Record>
std::uint32_t list_touching_pairs(std::uint32_t n, const std::uint32_t* __restrict first,
                                  const std::uint32_t* __restrict second, const GrainArrays& grains, double length_x,
                                  double* __restrict spring, std::uint32_t* __restrict touching_pair,
                                  const PairRecord& record, NearOut* near = nullptr) {
  const double* __restrict x = grains.x;
  const double* __restrict z = grains.z;
  const double* __restrict radius = grains.radius;
  std::uint32_t count = 0, near_count = 0;
  const double reach = near ? near->reach : 0.0;
  for (std::uint32_t p = 0; p < n; ++p) {
    const std::uint32_t a = first[p], b = second[p];
    const PairDistance d = pair_distance(x, z, radius, a, b, p, length_x, spring, touching_pair, count);
    const double dx = d.dx, dz = d.dz, r2 = d.r2, r_sum = d.r_sum;
    const bool touching = d.touching;
    if (near) {
      near->pair[near_count] = p;
      near->first[near_count] = a;
      near->second[near_count] = b;
      near_count += r2 < (r_sum + reach) * (r_sum + reach) ? 1 : 0;
    }
    if (Record) {
      record.branch_x[p] = dx;
      record.branch_z[p] = dz;
      record.touching[p] = touching ? 1 : 0;
      record.fx[p] = record.fz[p] = record.torque_a[p] = record.torque_b[p] = 0.0;
    }
  }
  if (near) near->count = near_count;
  return count;
}

// Pass 1 over the near pairs only (NearPairs, near_pairs.hpp): the same test, on pair[q] = (first[q], second[q]).
std::uint32_t list_touching_near_pairs(std::uint32_t n, const std::uint32_t* __restrict pair,
                                       const std::uint32_t* __restrict first, const std::uint32_t* __restrict second,
                                       const GrainArrays& grains, double length_x, double* __restrict spring,
                                       std::uint32_t* __restrict touching_pair) {
  const double* __restrict x = grains.x;
  const double* __restrict z = grains.z;
  const double* __restrict radius = grains.radius;
  std::uint32_t count = 0;
  for (std::uint32_t q = 0; q < n; ++q)
    pair_distance(x, z, radius, first[q], second[q], pair[q], length_x, spring, touching_pair, count);
  return count;
}

// Pass 1 of an unrecorded step over the n listed pairs (first, second): the near pairs' pass while they are
// valid, else the full pass, which finds them within 2 half_reach (both grains of a pair may move; a millionth
// more for the rounding of r2), from the positions of grains [0, tested).
std::uint32_t list_touching_pairs_near(NearPairs& near, double half_reach, std::uint64_t positions_step,
                                       std::uint32_t n, const std::uint32_t* first, const std::uint32_t* second,
                                       const GrainArrays& grains, std::size_t tested, double length_x, double* spring,
                                       std::uint32_t* touching_pair) {
  if (near.valid)
    return list_touching_near_pairs(static_cast<std::uint32_t>(near.pair.size()), near.pair.data(), near.first.data(),
                                    near.second.data(), grains, length_x, spring, touching_pair);
  for (auto* v : {&near.pair, &near.first, &near.second}) v->resize(n);
  NearOut out{near.pair.data(), near.first.data(), near.second.data(), 2.000002 * half_reach, 0};
  const std::uint32_t count =
      list_touching_pairs<false>(n, first, second, grains, length_x, spring, touching_pair, PairRecord{}, &out);
  for (auto* v : {&near.pair, &near.first, &near.second}) v->resize(out.count);
  near.x_at.assign(grains.x, grains.x + tested);
  near.z_at.assign(grains.z, grains.z + tested);
  near.step = positions_step;
  near.valid = true;
  return count;
}

// Pass 2: the contact law on the `count` touching pairs, in list order; each result goes to sink(c, a, b, r).
// Returns whether some pair overlaps beyond max_overlap_ratio. The springs are updated in place.
template <bool Record, class Sink>
bool touching_pair_forces(const std::uint32_t* __restrict touching_pair, std::uint32_t count,
                          const std::uint32_t* __restrict first, const std::uint32_t* __restrict second,
                          const GrainArrays& grains, double length_x, double* __restrict spring,
                          const double* __restrict damping, const ContactLaw& law, double max_overlap_ratio,
                          double spring_dt, const PairRecord& record, Sink&& sink) {
  bool too_deep = false;
  std::uint32_t c = 0;
#ifdef WALLFORCE_DOUBLE8
  // Eight pairs at a time: the law is a long chain of dependent operations (a square root and two divisions
  // among them) that one pair at a time leaves mostly waiting. Each lane gives the bits of the scalar loop
  // below, which takes the rest, and the forces are still added pair by pair in list order. Gathering the
  // pairs' values beat staging them by scalar loads (docs/dem.md, "Eight contacts at a time, and the near pairs").
  if constexpr (!Record) {
    const Double8 half(0.5 * length_x), minus_half(-0.5 * length_x), length(length_x);
    alignas(64) double fx[8], fz[8], torque_a[8], torque_b[8];
    alignas(32) std::uint32_t ia[8], ib[8];
    auto at = [](const double* v, __m256i i) {
      return Double8(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), kAll, i, v, 8));
    };
    const GrainArrays& g = grains;
    for (; c + 8 <= count; c += 8) {
      const __m256i p = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(touching_pair + c));
      const __m256i a = _mm256_i32gather_epi32(reinterpret_cast<const int*>(first), p, 4);
      const __m256i b = _mm256_i32gather_epi32(reinterpret_cast<const int*>(second), p, 4);
      // pair_kinematics(), lane by lane
      const Double8 d0 = at(g.x, b) - at(g.x, a), ra = at(g.radius, a), rb = at(g.radius, b);
      const Double8 dx =
          branchless_select(d0 > half, d0 - length, branchless_select(d0 < minus_half, d0 + length, d0));
      const PairKinematicsOf<Double8> pk{dx,
                                         at(g.z, b) - at(g.z, a),
                                         at(g.vx, b) - at(g.vx, a),
                                         at(g.vz, b) - at(g.vz, a),
                                         at(g.omega, a) * ra + at(g.omega, b) * rb,
                                         ra,
                                         rb};
      Double8 u = at(spring, p);
      const PairResultOf<Double8> r = contact_interaction(pk, u, at(damping, p), law, max_overlap_ratio, spring_dt);
      _mm512_i32scatter_pd(spring, p, u.v, 8);
      _mm512_store_pd(fx, r.fx.v);
      _mm512_store_pd(fz, r.fz.v);
      _mm512_store_pd(torque_a, r.torque_a.v);
      _mm512_store_pd(torque_b, r.torque_b.v);
      _mm256_store_si256(reinterpret_cast<__m256i*>(ia), a);
      _mm256_store_si256(reinterpret_cast<__m256i*>(ib), b);
      for (std::uint32_t l = 0; l < 8; ++l)
        sink(c + l, ia[l], ib[l], PairResult{fx[l], fz[l], torque_a[l], torque_b[l], false});
      too_deep |= r.too_deep.bits != 0;
    }
  }
#endif
  for (; c < count; ++c) {
    const std::uint32_t p = touching_pair[c];
    const std::uint32_t a = first[p], b = second[p];
    // Recomputing the branch costs less than storing it in pass 1 for every listed pair.
    double u = spring[p];
    const PairResult r =
        contact_interaction(pair_kinematics(grains, a, b, length_x), u, damping[p], law, max_overlap_ratio, spring_dt);
    spring[p] = u;
    if (Record) {
      record.fx[p] = r.fx;
      record.fz[p] = r.fz;
      record.torque_a[p] = r.torque_a;
      record.torque_b[p] = r.torque_b;
    }
    sink(c, a, b, r);
    too_deep |= r.too_deep;
  }
  return too_deep;
}

// A pair's force added to its grains: to b, and its reaction to a. to_b false: a thread that does not own b
// (the owner adds it there).
inline void add_pair_force(double* __restrict fx, double* __restrict fz, double* __restrict torque, std::uint32_t a,
                           std::uint32_t b, const PairResult& r, bool to_b) {
  if (to_b) {
    fx[b] += r.fx;
    fz[b] += r.fz;
    torque[b] += r.torque_b;
  }
  fx[a] -= r.fx;
  fz[a] -= r.fz;
  torque[a] += r.torque_a;
}

// The forces of the grains [i0, i1) before their pairs: the weight of the mobile ones.
void reset_forces(Grains& g, std::size_t i0, std::size_t i1, const Eigen::Vector2d& gravity) {
  for (std::size_t i = i0; i < i1; ++i) {
    const double m = g.fixed[i] ? 0.0 : g.mass[i];
    g.fx[i] = m * gravity.x();
    g.fz[i] = m * gravity.y();
    g.torque[i] = 0.0;
  }
}

// The kick-drift over contiguous arrays with the staleness flag of the neighbour list, and the closing kick.
// Restrict-qualified parameters let GCC vectorize both (the drift's periodic wrap as selects). Kicks = 2
// applies the closing half kick of the previous step first, in the same operations as kick_serial(), which
// saves a pass over the grains per step. The kinematics x, z, vx, vz, omega are updated in place. Returns
// kMovedFar (the list is stale) when some grain moved more than sqrt(limit2) since the list build (x0, z0),
// less the list's drift c (neighbor_list.hpp), and, with Near, kMovedNear when some grain moved more than
// sqrt(near_limit2) since the near pairs were found (xn, zn), less the drift cn since then.
constexpr int kMovedFar = 1, kMovedNear = 2;
template <int Kicks, bool Near = false>
int kick_drift_arrays(std::size_t n, double h, double dt, double length_x, double limit2, ListDrift c,
                      double* __restrict x, double* __restrict z, double* __restrict vx, double* __restrict vz,
                      double* __restrict omega, const double* __restrict fx, const double* __restrict fz,
                      const double* __restrict torque, const double* __restrict inv_mass,
                      const double* __restrict inv_inertia, const double* __restrict x0,
                      const double* __restrict z0, const double* __restrict xn = nullptr,
                      const double* __restrict zn = nullptr, double near_limit2 = 0.0, ListDrift cn = {}) {
  int moved = 0, moved_near = 0;
  auto displacement2 = [length_x](double xi, double zi, double xr, double zr, ListDrift d) {
    double ddx = xi - xr;
    ddx -= ddx > 0.5 * length_x ? length_x : 0.0;
    ddx += ddx < -0.5 * length_x ? length_x : 0.0;
    ddx -= d.x;
    const double ddz = zi - zr - d.z;
    return ddx * ddx + ddz * ddz;
  };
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
    moved |= displacement2(xi, zi, x0[i], z0[i], c) > limit2 ? 1 : 0;
    if constexpr (Near) moved_near |= displacement2(xi, zi, xn[i], zn[i], cn) > near_limit2 ? 1 : 0;
  }
  return (moved != 0 ? kMovedFar : 0) | (moved_near != 0 ? kMovedNear : 0);
}

// Kick-drift of the engine's grains in place; first: the first step of an advance() call, whose previous
// closing kick was already applied. With near pairs, also their test (kick_drift_arrays()).
int kick_drift(bool first, double h, double dt, double length_x, double limit2, ListDrift c, Grains& g,
               const NeighborList& nl, const double* xn, const double* zn, double near_limit2, ListDrift cn) {
  auto run = [&](auto kicks, auto near) {
    return kick_drift_arrays<decltype(kicks)::value, decltype(near)::value>(
        g.size(), h, dt, length_x, limit2, c, g.x.data(), g.z.data(), g.vx.data(), g.vz.data(), g.omega.data(),
        g.fx.data(), g.fz.data(), g.torque.data(), g.inv_mass.data(), g.inv_inertia.data(), nl.x_at_build.data(),
        nl.z_at_build.data(), xn, zn, near_limit2, cn);
  };
  using One = std::integral_constant<int, 1>;
  using Two = std::integral_constant<int, 2>;
  if (xn) return first ? run(One{}, std::true_type{}) : run(Two{}, std::true_type{});
  return first ? run(One{}, std::false_type{}) : run(Two{}, std::false_type{});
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
  if (setup_.threads < 1) throw std::invalid_argument(fmt::format("threads = {} must be >= 1", setup_.threads));
  if (!(setup_.length_x > 0.0)) throw std::invalid_argument("length_x must be in (0, inf) m");
  if (!(setup_.max_overlap_ratio > 0.0 && setup_.max_overlap_ratio < 1.0))
    throw std::invalid_argument(
        fmt::format("max_overlap_ratio = {} must be in (0, 1)", setup_.max_overlap_ratio));
  prepare_state(false);
}

void DemEngine::prepare_state(bool patch_list) {
  const Grains& g = state_.grains;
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
  fixed_grains_.clear();
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.fixed[i]) fixed_grains_.push_back(static_cast<std::uint32_t>(i));
  if (!state_.forces_current) {
    const bool stale = neighbor_list_stale(state_.neighbors, g, setup_.length_x, state_.step, setup_.time_step);
    compute_forces(0.0, stale ? (patch_list ? ListRefresh::patch : ListRefresh::build) : ListRefresh::none,
                   state_.step, true);
    state_.forces_current = true;
  } else {
    if (state_.neighbors.x_at_build.size() != g.size())
      throw std::invalid_argument("DemState: forces_current is set but the neighbour list does not match the grains");
    record_pair_forces();
  }
}

void DemEngine::grains_changed() {
  state_.forces_current = false;
  slabs_current_ = false;
  // The walls' candidates, the rows' contact counts and the pairs' damping were those of the old grains'
  // numbering, even where the list needs no patch (grains were only removed): all afresh.
  candidates_of_build_ = 0;
  build_scratch_.touching_of_build = 0;
  pair_damping_.clear();
  prepare_state(true);
}

void DemEngine::advance(std::uint64_t steps, bool record_pairs, const StepHooks& hooks) {
  // Two threads would write a prescribed grain that is some wall's candidate (a mobile grain) at once.
  const Grains& g = state_.grains;
  if (hooks.prescribed_end > g.size() || hooks.prescribed_begin > hooks.prescribed_end)
    throw std::invalid_argument(fmt::format("StepHooks: prescribed grains [{}, {}) outside the {} grains",
                                            hooks.prescribed_begin, hooks.prescribed_end, g.size()));
  for (std::uint32_t i = hooks.prescribed_begin; i < hooks.prescribed_end; ++i)
    if (!g.fixed[i])
      throw std::invalid_argument(fmt::format("StepHooks: prescribed grain {} is not fixed (inv_mass = 0)", i));
  const std::uint64_t every = setup_.reorder_interval;
  // The steps go in pieces that end where a renumbering is due, at multiples of `every` (so the same steps
  // renumber however the scene batches its calls); the hooks see their step within this call throughout.
  for (std::uint64_t done = 0; done < steps;) {
    if (every > 0 && state_.step % every == 0 && reordered_at_ != state_.step) reorder_grains();
    const std::uint64_t piece = every > 0 ? std::min(steps - done, every - state_.step % every) : steps - done;
    const bool record = record_pairs && done + piece == steps;
    if (done == 0) {
      advance_steps(piece, record, hooks);
    } else {
      auto shift = [done](const std::function<void(std::uint64_t)>& f) -> std::function<void(std::uint64_t)> {
        if (!f) return {};
        return [&f, done](std::uint64_t k) { f(done + k); };
      };
      advance_steps(piece, record, StepHooks{shift(hooks.before_step), shift(hooks.after_step), shift(hooks.side),
                                             hooks.prescribed_begin, hooks.prescribed_end});
    }
    done += piece;
  }
}

int DemEngine::team_size() const {
  return static_cast<int>(std::clamp<std::size_t>(state_.grains.size() / std::max<std::size_t>(setup_.min_grains_per_thread, 1),
                                                  1, static_cast<std::size_t>(setup_.threads)));
}

void DemEngine::reorder_grains() {
  reordered_at_ = state_.step;
  slabs_current_ = false;
  Grains& g = state_.grains;
  NeighborList& nl = state_.neighbors;
  const std::size_t n = g.size();
  if (n < 2) return;
  // The mobile grains' slots, and those grains ordered by (column, row, index) of their cell: a cell size that
  // does not depend on the skin, so that any skin renumbers alike.
  const double cell = 2.0 * *std::max_element(g.radius.begin(), g.radius.end());
  const double z_min = *std::min_element(g.z.begin(), g.z.end());
  std::vector<std::uint32_t> slots;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order;
  for (std::size_t i = 0; i < n; ++i) {
    if (g.fixed[i]) continue;
    slots.push_back(static_cast<std::uint32_t>(i));
    const auto column = static_cast<std::uint64_t>(std::clamp(g.x[i] / cell, 0.0, 1e9));
    const auto row = static_cast<std::uint64_t>(std::clamp((g.z[i] - z_min) / cell, 0.0, 1e9));
    order.emplace_back((column << 32) | row, static_cast<std::uint32_t>(i));
  }
  std::sort(order.begin(), order.end());
  std::vector<std::uint32_t> renumber(n);
  for (std::size_t i = 0; i < n; ++i) renumber[i] = static_cast<std::uint32_t>(i);
  bool moved = false;
  for (std::size_t k = 0; k < slots.size(); ++k) {
    renumber[order[k].second] = slots[k];
    moved |= order[k].second != slots[k];
  }
  if (!moved) return;
  std::vector<double> scratch(n);
  auto permute = [&](std::vector<double>& v) {
    if (v.size() != n) return;
    for (std::size_t i = 0; i < n; ++i) scratch[renumber[i]] = v[i];
    v.swap(scratch);
  };
  for (std::vector<double>* v : {&g.x, &g.z, &g.vx, &g.vz, &g.omega, &g.fx, &g.fz, &g.torque, &g.radius, &g.mass,
                                 &g.inv_mass, &g.inv_inertia, &nl.x_at_build, &nl.z_at_build})
    permute(*v);
  for (PlaneWall& w : state_.walls) permute(w.spring);
  for (SegmentWall& w : state_.segments) permute(w.spring);
  // The pairs renumbered, each in the row of its lower grain, the rows in order again. A pair's spring does
  // not depend on which grain is first: the tangential velocity and the normal and tangential forces of the
  // contact law are the same when the two swap (n and t change sign, and so does the relative velocity).
  const std::size_t pairs = nl.pair_count();
  std::vector<std::uint32_t> row_start(n + 1, 0), second(pairs);
  std::vector<double> spring(pairs);
  for (std::size_t p = 0; p < pairs; ++p)
    ++row_start[std::min(renumber[nl.first[p]], renumber[nl.second[p]]) + 1];
  for (std::size_t a = 0; a < n; ++a) row_start[a + 1] += row_start[a];
  std::vector<std::uint32_t> fill(row_start.begin(), row_start.end() - 1);
  for (std::size_t p = 0; p < pairs; ++p) {
    const std::uint32_t a = renumber[nl.first[p]], b = renumber[nl.second[p]];
    const std::uint32_t q = fill[std::min(a, b)]++;
    second[q] = std::max(a, b);
    spring[q] = nl.spring[p];
  }
  for (std::size_t a = 0; a < n; ++a)
    for (std::uint32_t q = row_start[a] + 1; q < row_start[a + 1]; ++q)  // insertion sort: rows are short
      for (std::uint32_t r = q; r > row_start[a] && second[r - 1] > second[r]; --r) {
        std::swap(second[r - 1], second[r]);
        std::swap(spring[r - 1], spring[r]);
      }
  for (std::size_t a = 0; a < n; ++a)
    std::fill(nl.first.begin() + row_start[a], nl.first.begin() + row_start[a + 1], static_cast<std::uint32_t>(a));
  nl.row_start.swap(row_start);
  nl.second.swap(second);
  nl.spring.swap(spring);
  ++nl.builds;  // what is keyed on the list (walls' candidates) follows
  candidates_of_build_ = 0;
  build_scratch_.touching_of_build = 0;
  update_pair_damping();
}

void DemEngine::advance_steps(std::uint64_t steps, bool record_pairs, const StepHooks& hooks) {
  const int team = team_size();
  if (team == 1) {
    advance_serial(steps, record_pairs, hooks);
  } else {
    advance_slabs(steps, record_pairs, hooks, team);
  }
}

void DemEngine::advance_serial(std::uint64_t steps, bool record_pairs, const StepHooks& hooks) {
  Grains& g = state_.grains;
  const double dt = setup_.time_step;
  const double h = 0.5 * dt;
  const std::size_t n = g.size();
  const double length_x = setup_.length_x;
  near_.valid = false;  // the scene may have moved, added or removed grains since the last call
  for (std::uint64_t s = 0; s < steps; ++s) {
    if (hooks.before_step) hooks.before_step(s);
    const NeighborList& nl = state_.neighbors;
    // Kick (after the first step, also the previous step's closing kick), drift, and whether some grain moved
    // more than skin/2 since the last list build, less the list's drift (fused in).
    const ListDrift c = list_drift(nl, state_.step + 1, dt);
    // The near pairs' test against where they were found, the drift since then discounted as the list's.
    const ListDrift c_near = list_drift(nl, near_.step, dt);
    const double near = near_half_reach();
    const int moved = kick_drift(s == 0, h, dt, length_x, 0.25 * nl.skin * nl.skin, c, g, nl,
                                 near_.valid ? near_.x_at.data() : nullptr, near_.z_at.data(), near * near,
                                 {c.x - c_near.x, c.z - c_near.z});
    const bool stale = (moved & kMovedFar) != 0 || drift_too_far(nl, c);
    if ((moved & kMovedNear) != 0) near_.valid = false;
    for (PlaneWall& w : state_.walls) w.point += dt * w.velocity;
    if (hooks.side) hooks.side(s);
    // Impulses by the trapezoid rule, the same quadrature the two half kicks apply to the grains, so that
    // momentum balances close to round-off.
    const Eigen::Vector2d fixed_before = fixed_force();
    for (PlaneWall& w : state_.walls) w.impulse += h * w.force;
    for (SegmentWall& w : state_.segments) w.impulse += h * w.force;
    compute_forces(dt, stale ? ListRefresh::build : ListRefresh::none, state_.step + 1, record_pairs && s + 1 == steps);
    state_.fixed_impulse += h * (fixed_before + fixed_force());
    for (PlaneWall& w : state_.walls) w.impulse += h * w.force;
    for (SegmentWall& w : state_.segments) w.impulse += h * w.force;
    ++state_.step;
    if (hooks.after_step) hooks.after_step(s);
  }
  // The closing half kick of the last step (the others went into the next step's kick_drift).
  if (steps > 0)
    kick_serial(n, h, g.vx.data(), g.vz.data(), g.omega.data(), g.fx.data(), g.fz.data(), g.torque.data(),
                g.inv_mass.data(), g.inv_inertia.data());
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
                                       &pair_torque_first_, &pair_torque_second_, &pair_damping_,
                                       &fixed_force_steps_})
    b += bytes_of(*v);
  for (const std::vector<std::uint32_t>* v :
       {&nl.row_start, &nl.first, &nl.second, &contact_pair_, &near_.pair, &near_.first, &near_.second})
    b += bytes_of(*v);
  b += bytes_of(near_.x_at) + bytes_of(near_.z_at);
  // The slabs' private copies (advance_slabs()).
  for (const Slab& sl : slabs_) {
    for (const AlignedVector<double>* v : {&sl.x, &sl.z, &sl.vx, &sl.vz, &sl.omega, &sl.fx, &sl.fz, &sl.torque,
                                           &sl.radius, &sl.inv_mass, &sl.inv_inertia, &sl.weight_x, &sl.weight_z,
                                           &sl.x_at_build, &sl.z_at_build})
      b += v->capacity() * sizeof(double);
    for (const std::vector<double>* v : {&sl.spring, &sl.damping, &sl.rec_fx, &sl.rec_fz, &sl.rec_torque_a,
                                         &sl.rec_torque_b, &sl.rec_branch_x, &sl.rec_branch_z,
                                         &sl.export_buffer[0], &sl.export_buffer[1]})
      b += bytes_of(*v);
    for (const std::vector<std::uint32_t>* v : {&sl.global, &sl.first, &sl.second, &sl.global_pair, &sl.touching,
                                                &sl.exported, &sl.ghost_slab, &sl.ghost_slot, &sl.fixed_local,
                                                &sl.fixed_rank, &sl.near.pair, &sl.near.first, &sl.near.second})
      b += bytes_of(*v);
    b += bytes_of(sl.near.x_at) + bytes_of(sl.near.z_at);
    b += bytes_of(sl.writes_spring) + bytes_of(sl.rec_touching);
  }
  for (const std::vector<std::uint32_t>& v : slab_cut_.local_of) b += bytes_of(v);
  b += bytes_of(slab_cut_.owner) + bytes_of(slab_cut_.export_slot);
  b += bytes_of(g.fixed) + bytes_of(pairs_.touching) + bytes_of(fixed_grains_);
  for (const PlaneWall& w : state_.walls) b += bytes_of(w.spring) + bytes_of(w.contacts);
  for (const SegmentWall& w : state_.segments) b += bytes_of(w.spring) + bytes_of(w.contacts);
  return b;
}

// The end of a threaded step with walls or hooks, on one thread, in the serial path's order: the walls move and
// their impulses take the old force first, as in advance_serial(); the pair forces do not depend on the walls,
// so doing it after them changes no number. fixed_now: the fixed grains' force of the step.
void DemEngine::serial_step_end(std::uint64_t s, std::uint64_t steps, bool any_deep, const Eigen::Vector2d& fixed_now,
                                Eigen::Vector2d& fixed_before, const StepHooks& hooks,
                                const std::exception_ptr& side_error) {
  ++serial_step_ends_;
  if (any_deep) report_overlap();
  walls_step_end(state_.step);
  state_.fixed_impulse += 0.5 * setup_.time_step * (fixed_before + fixed_now);
  fixed_before = fixed_now;
  ++state_.step;
  if (side_error) std::rethrow_exception(side_error);
  if (hooks.after_step) hooks.after_step(s);
  if (hooks.before_step && s + 1 < steps) hooks.before_step(s + 1);
}

void DemEngine::walls_step_end(std::uint64_t step) {
  const double dt = setup_.time_step, h = 0.5 * dt;
  for (PlaneWall& w : state_.walls) w.point += dt * w.velocity;
  for (PlaneWall& w : state_.walls) w.impulse += h * w.force;
  for (SegmentWall& w : state_.segments) w.impulse += h * w.force;
  compute_wall_forces(dt, step);
  compute_segment_forces(dt, step);
  for (PlaneWall& w : state_.walls) w.impulse += h * w.force;
  for (SegmentWall& w : state_.segments) w.impulse += h * w.force;
}

void DemEngine::close_team_step(std::uint64_t s, Eigen::Vector2d& fixed_before) {
  const Eigen::Vector2d fixed_now = fixed_force_of_step(s);
  state_.fixed_impulse += 0.5 * setup_.time_step * (fixed_before + fixed_now);
  fixed_before = fixed_now;
  ++state_.step;
}

Eigen::Vector2d DemEngine::fixed_force_of_step(std::uint64_t s) const {
  const std::size_t n_fixed = fixed_grains_.size();
  const double* f = fixed_force_steps_.data() + (s & 1) * 2 * n_fixed;
  double fx = 0.0, fz = 0.0;
  for (std::size_t k = 0; k < n_fixed; ++k) {
    fx += f[2 * k];
    fz += f[2 * k + 1];
  }
  return Eigen::Vector2d(fx, fz);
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

void DemEngine::compute_forces(double spring_dt, ListRefresh refresh, std::uint64_t positions_step, bool record) {
  const bool patched = refresh == ListRefresh::patch &&
                       neighbor_list_patch(state_.neighbors, state_.grains, setup_.length_x, positions_step,
                                           setup_.time_step, build_scratch_);
  const bool rebuild = refresh == ListRefresh::build || (refresh == ListRefresh::patch && !patched);
  // A region of its own, so that the build's worksharing constructs bind to this thread alone even when this
  // engine steps as another engine's side task, inside that engine's team.
  if (rebuild) {
#ifdef _OPENMP
    const int team = omp_in_parallel() ? 1 : team_size();
#else
    const int team = 1;
#endif
#pragma omp parallel num_threads(team)
    neighbor_list_build_team(state_.neighbors, state_.grains, setup_.length_x, setup_.skin, positions_step,
                             build_scratch_);
  }
  if (rebuild || patched || pair_damping_.size() != state_.neighbors.pair_count()) {
    update_pair_damping();
    near_.valid = false;
  }
  // Also with several threads: advance_slabs() takes every step, so this runs once per call at most.
  const bool too_deep = record ? pair_loop<true>(spring_dt, true, positions_step)
                               : pair_loop<false>(spring_dt, true, positions_step);
  if (too_deep) report_overlap();
  compute_wall_forces(spring_dt, state_.step);
  compute_segment_forces(spring_dt, state_.step);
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
  pair_loop<true>(0.0, false, state_.step);
  state_.neighbors.spring = springs;
}

PairRecord DemEngine::pair_record() {
  const std::size_t np = state_.neighbors.pair_count();
  for (std::vector<double>* v :
       {&pairs_.fx, &pairs_.fz, &pair_torque_first_, &pair_torque_second_, &pairs_.branch_x, &pairs_.branch_z})
    v->resize(np);
  pairs_.touching.resize(np);
  return {pairs_.fx.data(),       pairs_.fz.data(),       pair_torque_first_.data(), pair_torque_second_.data(),
          pairs_.branch_x.data(), pairs_.branch_z.data(), pairs_.touching.data()};
}

template <bool Record>
bool DemEngine::pair_loop(double spring_dt, bool scatter, std::uint64_t positions_step) {
  Grains& g = state_.grains;
  NeighborList& nl = state_.neighbors;
  const std::uint32_t np = static_cast<std::uint32_t>(nl.pair_count());
  const std::size_t n = g.size();
  const PairRecord record = Record ? pair_record() : PairRecord{};
  const GrainArrays grains{g.x.data(), g.z.data(), g.vx.data(), g.vz.data(), g.omega.data(), g.radius.data()};
  contact_pair_.resize(np);
  std::uint32_t contacts = 0;
  if constexpr (Record) {
    contacts = list_touching_pairs<true>(np, nl.first.data(), nl.second.data(), grains, setup_.length_x,
                                         nl.spring.data(), contact_pair_.data(), record);
    near_.valid = false;
  } else {
    contacts = list_touching_pairs_near(near_, near_half_reach(), positions_step, np, nl.first.data(),
                                        nl.second.data(), grains, n, setup_.length_x, nl.spring.data(),
                                        contact_pair_.data());
  }
  auto pass_2 = [&](auto&& sink) {
    return touching_pair_forces<Record>(contact_pair_.data(), contacts, nl.first.data(), nl.second.data(), grains,
                                        setup_.length_x, nl.spring.data(), pair_damping_.data(), setup_.law,
                                        setup_.max_overlap_ratio, spring_dt, record, sink);
  };
  if (!scatter) return pass_2([](std::uint32_t, std::uint32_t, std::uint32_t, const PairResult&) {});
  reset_forces(g, 0, n, setup_.gravity);
  double* fx = g.fx.data();
  double* fz = g.fz.data();
  double* torque = g.torque.data();
  // Pairs run in increasing a, then b, so each grain receives first its pairs as b (increasing a), then its
  // own row (increasing b): the order a slab sums in (advance_slabs()), hence identical sums on any thread count.
  return pass_2([fx, fz, torque](std::uint32_t, std::uint32_t a, std::uint32_t b, const PairResult& r) {
    add_pair_force(fx, fz, torque, a, b, r, true);
  });
}

namespace {

// Listed pair p, grains a and b, at ia and ib of the arrays.
DeepestPair pair_overlap(std::uint64_t p, std::uint32_t a, std::uint32_t b, std::size_t ia, std::size_t ib,
                         const double* x, const double* z, const double* vx, const double* vz, const double* radius,
                         double length_x) {
  const double r_sum = radius[ia] + radius[ib];
  const double dx = periodic_difference(x[ib] - x[ia], length_x), dz = z[ib] - z[ia];
  return {(r_sum - std::hypot(dx, dz)) / r_sum, p, a, b, {x[ia], x[ib]}, {z[ia], z[ib]}, {vx[ia], vx[ib]},
          {vz[ia], vz[ib]}};
}

// The serial scan's choice, in any order of the pairs: the first of the deepest that overlap (a NaN never).
void keep_deeper(DeepestPair& deepest, const DeepestPair& c) {
  if (c.ratio > deepest.ratio || (c.ratio == deepest.ratio && c.ratio > 0.0 && c.pair < deepest.pair)) deepest = c;
}

}  // namespace

void DemEngine::report_overlap() const {
  const Grains& g = state_.grains;
  const NeighborList& nl = state_.neighbors;
  auto pair = [&](std::size_t p) {
    return pair_overlap(p, nl.first[p], nl.second[p], nl.first[p], nl.second[p], g.x.data(), g.z.data(), g.vx.data(),
                        g.vz.data(), g.radius.data(), setup_.length_x);
  };
  DeepestPair deepest;
  for (std::size_t p = 0; p < nl.pair_count(); ++p) keep_deeper(deepest, pair(p));
  if (deepest.pair == DeepestPair::kNone && nl.pair_count() > 0) {  // none overlaps: the first pair is named
    deepest = pair(0);
    deepest.ratio = 0.0;
  }
  throw_overlap(deepest, state_.step);
}

void DemEngine::throw_overlap(const DeepestPair& d, std::uint64_t step) const {
  const Grains& g = state_.grains;
  throw OverlapExploded(fmt::format(
      "overlap exploded at step {}: grains {} and {} overlap by {:.3g} of r_a + r_b, above "
      "max_overlap_ratio = {} (allowed range (0, 1)); reduce time_step (now {:.4g} s) or raise "
      "normal_stiffness (now {:.4g} N/m); the pair: x = ({:.6g}, {:.6g}) m, z = ({:.6g}, {:.6g}) m, "
      "v = ({:.3g}, {:.3g}) and ({:.3g}, {:.3g}) m/s, fixed = ({}, {})",
      step, d.a, d.b, d.ratio, setup_.max_overlap_ratio, setup_.time_step, setup_.law.kn, d.x[0],
      d.x[1], d.z[0], d.z[1], d.vx[0], d.vz[0], d.vx[1], d.vz[1], g.fixed[d.a], g.fixed[d.b]), d.a, d.b);
}

DeepestPair DemEngine::slab_deepest_pair(const Slab& sl) const {
  DeepestPair deepest;
  for (std::size_t p = 0; p < sl.first.size(); ++p)
    if (sl.writes_spring[p])
      keep_deeper(deepest, pair_overlap(sl.global_pair[p], sl.global[sl.first[p]], sl.global[sl.second[p]],
                                        sl.first[p], sl.second[p], sl.x.data(), sl.z.data(), sl.vx.data(),
                                        sl.vz.data(), sl.radius.data(), setup_.length_x));
  return deepest;
}

template <bool Record>
bool DemEngine::slab_forces(Slab& sl, std::uint64_t positions_step) {
  const std::size_t m = sl.global.size();
  double* fx = sl.fx.data();
  double* fz = sl.fz.data();
  double* torque = sl.torque.data();
  std::copy_n(sl.weight_x.data(), m, fx);  // a ghost's sums are never read
  std::copy_n(sl.weight_z.data(), m, fz);
  std::fill_n(torque, m, 0.0);
  const GrainArrays grains{sl.x.data(), sl.z.data(), sl.vx.data(), sl.vz.data(), sl.omega.data(), sl.radius.data()};
  const std::uint32_t np = static_cast<std::uint32_t>(sl.first.size());
  PairRecord record{};
  if (Record) {
    for (std::vector<double>* v : {&sl.rec_fx, &sl.rec_fz, &sl.rec_torque_a, &sl.rec_torque_b, &sl.rec_branch_x,
                                   &sl.rec_branch_z})
      v->resize(np);
    sl.rec_touching.resize(np);
    record = {sl.rec_fx.data(),       sl.rec_fz.data(),       sl.rec_torque_a.data(), sl.rec_torque_b.data(),
              sl.rec_branch_x.data(), sl.rec_branch_z.data(), sl.rec_touching.data()};
  }
  std::uint32_t count = 0;
  if constexpr (Record) {
    count = list_touching_pairs<true>(np, sl.first.data(), sl.second.data(), grains, setup_.length_x,
                                      sl.spring.data(), sl.touching.data(), record);
    sl.near.valid = false;
  } else {
    count = list_touching_pairs_near(sl.near, near_half_reach(), positions_step, np, sl.first.data(), sl.second.data(),
                                     grains, sl.owned, setup_.length_x, sl.spring.data(), sl.touching.data());
  }
  return touching_pair_forces<Record>(
      sl.touching.data(), count, sl.first.data(), sl.second.data(), grains, setup_.length_x, sl.spring.data(),
      sl.damping.data(), setup_.law, setup_.max_overlap_ratio, setup_.time_step, record,
      [fx, fz, torque](std::uint32_t, std::uint32_t a, std::uint32_t b, const PairResult& r) {
        add_pair_force(fx, fz, torque, a, b, r, true);
      });
}

// Several threads on slabs of x (slab_decomposition.hpp), one parallel region per call. Per step, each thread:
//   kick-drift of its owned grains in place, their copy into its export buffer of the step's parity | barrier |
//   (when some grain moved more than skin/2: its grains and springs back into the engine's arrays, the list
//   built by the team, the slabs cut and extracted again) or its ghosts from the owners' export buffers |
//   the serial pair loop on its arrays.
// One barrier per step: an export buffer of parity s is read during step s and written again at step s + 2,
// after the barrier of step s + 1, which every reader passes only when done; everything else a thread writes
// is its own. Step s - 1's overlap check and books (fixed-grain impulse, step count, on thread 0) come after
// step s's barrier: nothing else in the region reads them. On a deep overlap the team stops a step late,
// having drifted in place: the call is then replayed on one thread from its start, which stops where the
// serial path stops with the same state and report (the numbers are the same on any thread count).
// With walls or step hooks, two more barriers: after the forces (every slab's synced grains in the engine's
// arrays), and after the step's serial end on one thread (serial_step_end()). Where one slab owns every grain
// the hooks prescribe (StepHooks::prescribed_begin) and one every wall's candidate, the walls run on their
// thread after its forces and the hooks on theirs, and (a late end, with hooks) no more barrier: step s's
// overlap check, failures and books (fixed grains' impulse, step count, on the hooks' thread) come after step
// s + 1's barrier, as without walls. Its hooks have then run and the grains drifted on, which a call that stops
// leaves so (the scene is discarded, StepHooks), but the report is step s's: the slabs that found the overlap
// keep their deepest pair (slab_deepest_pair()). Without hooks, one barrier after the walls instead: the
// overlap check is exact before the next step.
void DemEngine::advance_slabs(std::uint64_t steps, bool record_pairs, const StepHooks& hooks, int threads) {
  Grains& g = state_.grains;
  NeighborList& nl = state_.neighbors;
  const double dt = setup_.time_step, h = 0.5 * dt, length_x = setup_.length_x;
  const ContactLaw law = setup_.law;
  // Walls and step hooks: a serial end to every step, on the engine's arrays, which hold the current values
  // of the synced grains there (Slab::synced); its overlap check is exact, so the call is never replayed
  // (hooks act on the scene). A plane wall moving along its normal visits every mobile grain: all are synced.
  const bool serial_end =
      !state_.walls.empty() || !state_.segments.empty() || hooks.before_step || hooks.after_step || hooks.side;
  // This call's slabs are the last call's when nothing was built or changed since (the same for every thread).
  bool reuse_cut = slabs_current_ && slab_build_ == nl.builds && slab_cut_.owner.size() == g.size();
  slabs_current_ = false;  // until the call ends with the slabs gathered
  std::optional<DemState> start;  // for the replay of a call that stops on an overlap
  if (!serial_end) start = state_;
  if (serial_end) refresh_wall_candidates();
  const bool every_mobile = std::any_of(state_.walls.begin(), state_.walls.end(),
                                        [](const PlaneWall& w) { return w.velocity.dot(w.normal) != 0.0; });
  const bool any_hook = hooks.before_step || hooks.after_step || hooks.side;
  // The step's end on the slabs' own threads (set at each cut, the same for every thread): the thread of the
  // slab that owns every prescribed grain (the books' and the side task's too; thread 0 without hooks), and of
  // the slab that owns every wall's candidate.
  bool owned_end = false, late_end = false;
  std::uint32_t hooks_thread = 0, walls_thread = 0;
  auto set_step_end = [&] {
    owned_end = late_end = false;
    if (!serial_end || every_mobile || (any_hook && hooks.prescribed_begin == hooks.prescribed_end)) return;
    std::uint32_t at_hooks = SlabCut::kNone, at_walls = SlabCut::kNone;
    bool split = false;
    auto meet = [&](std::uint32_t& at, std::uint32_t i) {
      const std::uint32_t o = slab_cut_.owner[i];
      split |= at != SlabCut::kNone && at != o;
      at = o;
    };
    for (std::uint32_t i = hooks.prescribed_begin; i < hooks.prescribed_end; ++i) meet(at_hooks, i);
    for (const auto* sets : {&plane_candidates_, &segment_candidates_})
      for (const std::vector<std::uint32_t>& candidates : *sets)
        for (std::uint32_t i : candidates) meet(at_walls, i);
    if (split) return;
    hooks_thread = at_hooks == SlabCut::kNone ? 0 : at_hooks;
    walls_thread = at_walls == SlabCut::kNone ? hooks_thread : at_walls;
    owned_end = true;
    late_end = any_hook;
  };
  // What a serial end's walls and hooks set, into a slab.
  auto take_serial_end = [&g](Slab& sl) {
    slab_take_synced(sl, g);
    slab_take_motion(sl, sl.fixed_local, g);
  };
  // An owned end's failures, each written by one thread before the step's barrier and read by all after it.
  std::exception_ptr walls_error, hooks_error;
  std::vector<DeepestPair> deepest(static_cast<std::size_t>(threads));  // a late end's overlap, per thread
  std::uint64_t late_deep_step = 0;
  bool late_deep = false;
  bool failed = false;
  std::exception_ptr error, side_error;
  TeamFlags moved(threads), deep(threads), near_moved(threads);
  if (pair_damping_.size() != nl.pair_count()) update_pair_damping();
  const std::size_t n_fixed = fixed_grains_.size();
  fixed_force_steps_.resize(4 * n_fixed);  // [step parity][fixed grain][x, z]
  Eigen::Vector2d fixed_before = fixed_force();
  bool overlap_found = false;
  PairRecord record_arrays{};
  const std::uint64_t first_step = state_.step;  // state_.step itself trails inside the region
  const double gx = setup_.gravity.x(), gz = setup_.gravity.y();
  if (hooks.before_step && steps > 0) hooks.before_step(0);
#pragma omp parallel num_threads(threads)
  {
    const TeamMember me = team_member();
    const int tid = me.tid, team = me.team;
    // The team may be smaller than asked (OMP_THREAD_LIMIT); the slabs are the team's.
    auto cut = [&] {
      if (slab_share_.size() != static_cast<std::size_t>(team)) {
        slab_share_.assign(static_cast<std::size_t>(team), 1.0 / team);
        slab_share_timed_ = false;
      } else if (slabs_.size() == static_cast<std::size_t>(team)) {
        std::vector<double> seconds(static_cast<std::size_t>(team));
        for (std::size_t t = 0; t < seconds.size(); ++t) seconds[t] = slab_seconds_[t * kBusyStride];
        slab_share_timed_ |= slab_shares(slabs_, seconds, slab_share_timed_ ? 0.5 : 1.0, slab_share_);
      }
      slab_partition(g, nl, length_x, slab_share_, slab_cut_, slabs_);
      slab_seconds_.assign(static_cast<std::size_t>(team) * kBusyStride, 0.0);
    };
    const std::size_t t = static_cast<std::size_t>(tid);
    // This thread's slab from the cut; on a new list, the team first sets the pairs' damping.
    auto extract = [&](bool new_list) {
      slab_sort_pairs(t, static_cast<std::size_t>(team), nl, slab_cut_);
      if (new_list) {
#pragma omp for schedule(static)
        for (std::size_t p = 0; p < nl.pair_count(); ++p)
          pair_damping_[p] = normal_damping(law, 1.0 / (g.inv_mass[nl.first[p]] + g.inv_mass[nl.second[p]]));
      } else {
#pragma omp barrier
      }
      slab_extract(t, g, nl, pair_damping_, fixed_grains_, gx, gz, slab_cut_, slabs_[t]);
#pragma omp barrier
      slab_link_ghosts(slab_cut_, slabs_[t]);
    };
    auto list_synced = [&] {
      if (serial_end)
        slab_list_synced(t, slab_cut_, plane_candidates_, segment_candidates_, every_mobile, hooks.prescribed_begin,
                         hooks.prescribed_end, slabs_[t]);
    };
#pragma omp single
    {
      reuse_cut = reuse_cut && slabs_.size() == static_cast<std::size_t>(team);
      if (!reuse_cut) cut();
      set_step_end();
    }
    if (reuse_cut)
      slab_refresh(g, nl, slabs_[t]);
    else
      extract(false);
    list_synced();
    Slab* mine = &slabs_[t];
    double busy = 0.0;  // seconds of this thread's own work since the cut
    bool stop = false;  // the same for every thread: read from flags all of them see
    bool books_due = false;  // the last step ended late: its checks and books after this step's barrier
    // A late end's checks of step k, after the next barrier: the same for every thread.
    auto late_end_stops = [&](std::uint64_t k) {
      if (!deep.any(k, team)) return walls_error || side_error || hooks_error;
      if (tid == 0) late_deep = true, late_deep_step = first_step + k;
      return true;
    };
    for (std::uint64_t s = 0; s < steps && !stop; ++s) {
      {
        const double started = clock_seconds();
        const ListDrift c = list_drift(nl, first_step + s + 1, dt);
        Slab& sl = *mine;
        if (serial_end && !owned_end) take_serial_end(sl);  // the mode of the last step's end
        const ListDrift c_near = list_drift(nl, sl.near.step, dt);
        auto run = [&](auto kicks, auto near) {
          return kick_drift_arrays<decltype(kicks)::value, decltype(near)::value>(
              sl.owned, h, dt, length_x, 0.25 * nl.skin * nl.skin, c, sl.x.data(), sl.z.data(), sl.vx.data(),
              sl.vz.data(), sl.omega.data(), sl.fx.data(), sl.fz.data(), sl.torque.data(), sl.inv_mass.data(),
              sl.inv_inertia.data(), sl.x_at_build.data(), sl.z_at_build.data(), sl.near.x_at.data(),
              sl.near.z_at.data(), near_half_reach() * near_half_reach(), {c.x - c_near.x, c.z - c_near.z});
        };
        using One = std::integral_constant<int, 1>;
        using Two = std::integral_constant<int, 2>;
        const int my_moved = sl.near.valid ? (s == 0 ? run(One{}, std::true_type{}) : run(Two{}, std::true_type{}))
                                           : (s == 0 ? run(One{}, std::false_type{}) : run(Two{}, std::false_type{}));
        slab_export(sl, static_cast<int>(s & 1));
        moved.at(s, tid) = (my_moved & kMovedFar) != 0 || drift_too_far(nl, c);
        near_moved.at(s, tid) = (my_moved & kMovedNear) != 0;
        busy += clock_seconds() - started;
      }
#pragma omp barrier
      if (!serial_end && s > 0) {
        if (deep.any(s - 1, team)) {
          stop = true;
          break;
        }
        if (tid == 0) close_team_step(s - 1, fixed_before);  // nothing else in the region reads them
      }
      if (books_due) {
        books_due = false;
        if (late_end_stops(s - 1)) {
          stop = true;
          break;
        }
        if (tid == static_cast<int>(hooks_thread)) close_team_step(s - 1, fixed_before);
      }
      const bool stale = moved.any(s, team);
      if (near_moved.any(s, team)) mine->near.valid = false;  // some grain, maybe a ghost, moved too far
      if (stale) {
        slab_gather(*mine, g, nl);
        slab_seconds_[static_cast<std::size_t>(tid) * kBusyStride] += busy;
        busy = 0.0;
#pragma omp barrier
        neighbor_list_build_team(nl, g, length_x, setup_.skin, first_step + s + 1, build_scratch_);
#pragma omp single
        {
          pair_damping_.resize(nl.pair_count());
          candidates_of_build_ = 0;  // what the walls keyed on the old list
          if (serial_end) refresh_wall_candidates();
          cut();
          set_step_end();
        }
        extract(true);
        list_synced();
        mine = &slabs_[t];
      } else {
        slab_import_ghosts(*mine, slabs_, static_cast<int>(s & 1));
      }
      const bool record = record_pairs && s + 1 == steps;
      if (record) {
#pragma omp single
        record_arrays = pair_record();
      }
      const double started = clock_seconds();
      Slab& sl = *mine;
      // Independent work on the last thread (with an owned end, the hooks' thread, which the hooks' reads of it
      // follow), in its measured time: the shares then give it fewer grains.
      if (hooks.side && tid == (owned_end ? static_cast<int>(hooks_thread) : team - 1) && !side_error) {
        try {
          hooks.side(s);
        } catch (...) {
          side_error = std::current_exception();
        }
      }
      deep.at(s, tid) = (record ? slab_forces<true>(sl, first_step + s + 1) : slab_forces<false>(sl, first_step + s + 1)) ? 1 : 0;
      if (late_end && deep.at(s, tid)) deepest[static_cast<std::size_t>(tid)] = slab_deepest_pair(sl);
      if (record) {  // into the engine's record by global pair, from the slab of each pair's first grain
        const std::pair<double*, const double*> fields[] = {
            {record_arrays.fx, sl.rec_fx.data()},         {record_arrays.fz, sl.rec_fz.data()},
            {record_arrays.torque_a, sl.rec_torque_a.data()}, {record_arrays.torque_b, sl.rec_torque_b.data()},
            {record_arrays.branch_x, sl.rec_branch_x.data()}, {record_arrays.branch_z, sl.rec_branch_z.data()}};
        for (std::size_t p = 0; p < sl.first.size(); ++p) {
          if (!sl.writes_spring[p]) continue;
          const std::uint32_t q = sl.global_pair[p];
          for (const auto& [to, from] : fields) to[q] = from[p];
          record_arrays.touching[q] = sl.rec_touching[p];
        }
      }
      double* fixed_out = fixed_force_steps_.data() + (s & 1) * 2 * n_fixed;
      for (std::size_t k = 0; k < sl.fixed_local.size(); ++k) {
        fixed_out[2 * sl.fixed_rank[k]] = sl.fx[sl.fixed_local[k]];
        fixed_out[2 * sl.fixed_rank[k] + 1] = sl.fz[sl.fixed_local[k]];
      }
      if (serial_end && owned_end) {
        // Before the barrier, beside the other threads' forces: the walls, and the hooks (which then run before
        // this step's overlap check; a call that stops on it leaves the scene to be discarded, StepHooks). A
        // pair's deep overlap, found after the barrier, reports first, as in the serial path.
        if (tid == static_cast<int>(walls_thread)) {
          slab_put_synced(sl, g);
          try {
            walls_step_end(first_step + s);
          } catch (...) {
            walls_error = std::current_exception();
          }
          slab_take_synced(sl, g);
        }
        if (tid == static_cast<int>(hooks_thread) && !side_error && (hooks.after_step || hooks.before_step)) {
          slab_put_positions(sl, sl.prescribed, g);
          try {
            if (hooks.after_step) hooks.after_step(s);
            if (hooks.before_step && s + 1 < steps) hooks.before_step(s + 1);
          } catch (...) {
            hooks_error = std::current_exception();
          }
        }
      }
      if (late_end) {  // what the hooks set, back into the slab; no barrier (the next step's checks the step)
        if (tid == static_cast<int>(hooks_thread)) slab_take_motion(sl, sl.prescribed, g);
        books_due = true;
      }
      busy += clock_seconds() - started;
      if (serial_end && !late_end) {
        if (!owned_end) {
          slab_put_synced(sl, g);
          slab_put_positions(sl, sl.fixed_local, g);
        }
#pragma omp barrier
        if (deep.any(s, team)) {  // the same for every thread; the overlap's report reads every grain
          slab_gather(sl, g, nl);
#pragma omp barrier
        }
        if (!owned_end || deep.any(s, team)) {
#pragma omp single
          {
            try {
              serial_step_end(s, steps, deep.any(s, team), fixed_force_of_step(s), fixed_before, hooks, side_error);
            } catch (...) {
              error = std::current_exception();
              failed = true;
            }
          }
          stop = failed;  // read after the single's barrier: the same for every thread
        } else if (walls_error || side_error || hooks_error) {
          stop = true;
        } else if (tid == static_cast<int>(hooks_thread)) {  // the books, and what the hooks set
          const double books_started = clock_seconds();
          close_team_step(s, fixed_before);
          slab_take_motion(sl, sl.prescribed, g);
          busy += clock_seconds() - books_started;
        }
      }
    }
    slab_seconds_[static_cast<std::size_t>(tid) * kBusyStride] += busy;
    if (books_due && !stop) {  // the last step's checks and books
#pragma omp barrier
      stop = late_end_stops(steps - 1);
      if (tid == static_cast<int>(hooks_thread) && !stop) close_team_step(steps - 1, fixed_before);
    }
    if (!serial_end && !stop && steps > 0) {  // the last step's overlap check and books
#pragma omp barrier
      stop = deep.any(steps - 1, team);
      if (tid == 0 && !stop) close_team_step(steps - 1, fixed_before);
    }
    if (serial_end) {
      Slab& sl = *mine;
      if (!owned_end) take_serial_end(sl);
      if (!stop && steps > 0)  // the closing half kick of the last step
        kick_serial(sl.owned, h, sl.vx.data(), sl.vz.data(), sl.omega.data(), sl.fx.data(), sl.fz.data(),
                    sl.torque.data(), sl.inv_mass.data(), sl.inv_inertia.data());
      slab_gather(sl, g, nl);
    } else if (stop) {
      if (tid == 0) overlap_found = true;
    } else {
      Slab& sl = *mine;
      if (steps > 0)  // the closing half kick of the last step
        kick_serial(sl.owned, h, sl.vx.data(), sl.vz.data(), sl.omega.data(), sl.fx.data(), sl.fz.data(),
                    sl.torque.data(), sl.inv_mass.data(), sl.inv_inertia.data());
      slab_gather(sl, g, nl);
    }
  }
  // In the serial path's order: a pair's overlap, the walls, the side task, the hooks.
  if (late_deep) {  // the report of the step that overlapped, from the slabs that saw it
    DeepestPair d;
    for (const DeepestPair& c : deepest) keep_deeper(d, c);
    throw_overlap(d, late_deep_step);
  }
  for (const std::exception_ptr& e : {error, walls_error, side_error, hooks_error})
    if (e) std::rethrow_exception(e);
  if (!overlap_found) {
    slabs_current_ = true;
    slab_build_ = nl.builds;
  }
  if (overlap_found) {
    state_ = *start;
    advance_serial(steps, record_pairs, {});
    throw std::logic_error("advance_slabs(): a deep overlap on the team did not recur on one thread");
  }
}

Eigen::Vector2d DemEngine::wall_contact(std::size_t i, double overlap, double nx, double nz,
                                        const Eigen::Vector2d& wall_velocity, double spring_dt, std::uint64_t step,
                                        double& spring, ContactForce& f) {
  // The wall is grain a, of infinite mass; the grain is b; n points from the wall to the grain, t = (-n_z, n_x).
  Grains& g = state_.grains;
  if (overlap > setup_.max_overlap_ratio * 2.0 * g.radius[i])
    throw std::runtime_error(fmt::format(
        "overlap exploded at step {}: grain {} overlaps a wall by {:.3g} of its diameter, above "
        "max_overlap_ratio = {} (allowed range (0, 1)); reduce time_step (now {:.4g} s)",
        step, i, overlap / (2.0 * g.radius[i]), setup_.max_overlap_ratio, setup_.time_step));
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

void DemEngine::refresh_wall_candidates() {
  const Grains& g = state_.grains;
  const NeighborList& nl = state_.neighbors;
  bool same_segments = candidate_segments_.size() == state_.segments.size();
  for (std::size_t k = 0; same_segments && k < state_.segments.size(); ++k)
    same_segments = candidate_segments_[k].bottom == state_.segments[k].bottom &&
                    candidate_segments_[k].top == state_.segments[k].top;
  if (candidates_of_build_ == nl.builds && nl.builds != 0 && same_segments &&
      plane_candidates_.size() == state_.walls.size() && nl.x_at_build.size() == g.size())
    return;
  candidates_of_build_ = nl.builds;
  const std::size_t n = std::min(g.size(), nl.x_at_build.size());
  const double reach = nl.skin;  // the list's own: the stale test holds every grain within nl.skin / 2 of x_at_build
  plane_candidates_.resize(state_.walls.size());
  for (std::size_t k = 0; k < state_.walls.size(); ++k) {
    PlaneWall& w = state_.walls[k];
    std::vector<std::uint32_t>& c = plane_candidates_[k];
    c.clear();
    const double nx = w.normal.x(), nz = w.normal.y();
    for (std::size_t i = 0; i < n; ++i) {
      if (g.fixed[i]) continue;
      const double s = (nl.x_at_build[i] - w.point.x()) * nx + (nl.z_at_build[i] - w.point.y()) * nz;
      if (s < g.radius[i] + reach) c.push_back(static_cast<std::uint32_t>(i));
      else w.spring[i] = 0.0;
    }
  }
  segment_candidates_.resize(state_.segments.size());
  candidate_segments_.clear();
  for (std::size_t k = 0; k < state_.segments.size(); ++k) {
    SegmentWall& w = state_.segments[k];
    SegmentWall geometry;
    geometry.bottom = w.bottom;
    geometry.top = w.top;
    candidate_segments_.push_back(geometry);
    std::vector<std::uint32_t>& c = segment_candidates_[k];
    c.clear();
    const double x_lo = std::min(w.bottom.x(), w.top.x()), x_hi = std::max(w.bottom.x(), w.top.x());
    const double z_lo = std::min(w.bottom.y(), w.top.y()), z_hi = std::max(w.bottom.y(), w.top.y());
    for (std::size_t i = 0; i < n; ++i) {
      const double r = g.radius[i] + reach, x = nl.x_at_build[i], z = nl.z_at_build[i];
      if (!g.fixed[i] && x >= x_lo - r && x <= x_hi + r && z >= z_lo - r && z <= z_hi + r)
        c.push_back(static_cast<std::uint32_t>(i));
      else
        w.spring[i] = 0.0;
    }
  }
}

void DemEngine::compute_wall_forces(double spring_dt, std::uint64_t step) {
  const Grains& g = state_.grains;
  refresh_wall_candidates();
  for (std::size_t k = 0; k < state_.walls.size(); ++k) {
    PlaneWall& w = state_.walls[k];
    w.contacts.clear();
    w.force.setZero();
    const double nx = w.normal.x(), nz = w.normal.y();
    auto visit = [&](std::size_t i) {
      const double s = (g.x[i] - w.point.x()) * nx + (g.z[i] - w.point.y()) * nz;
      const double overlap = g.radius[i] - s;
      if (overlap <= 0.0) {
        w.spring[i] = 0.0;
        return;
      }
      ContactForce f;
      const Eigen::Vector2d on_grain = wall_contact(i, overlap, nx, nz, w.velocity, spring_dt, step, w.spring[i], f);
      w.force -= on_grain;
      w.contacts.push_back({static_cast<std::uint32_t>(i), overlap, f.normal, -f.tangential});
    };
    if (w.velocity.dot(w.normal) != 0.0) {
      for (std::size_t i = 0; i < g.size(); ++i)
        if (!g.fixed[i]) visit(i);
    } else {
      for (std::uint32_t i : plane_candidates_[k]) visit(i);
    }
  }
}

void DemEngine::compute_segment_forces(double spring_dt, std::uint64_t step) {
  const Grains& g = state_.grains;
  refresh_wall_candidates();
  for (std::size_t k = 0; k < state_.segments.size(); ++k) {
    SegmentWall& w = state_.segments[k];
    w.contacts.clear();
    w.force.setZero();
    const double x_lo = std::min(w.bottom.x(), w.top.x()), x_hi = std::max(w.bottom.x(), w.top.x());
    const double z_lo = std::min(w.bottom.y(), w.top.y()), z_hi = std::max(w.bottom.y(), w.top.y());
    for (std::uint32_t i : segment_candidates_[k]) {
      const double r = g.radius[i];
      // Bounding-box rejection keeps the loop a few compares per grain away from the wall.
      if (g.x[i] < x_lo - r || g.x[i] > x_hi + r || g.z[i] < z_lo - r || g.z[i] > z_hi + r) {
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
          wall_contact(i, c.overlap, c.nx, c.nz, Eigen::Vector2d::Zero(), spring_dt, step, w.spring[i], f);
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
