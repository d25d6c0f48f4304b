#pragma once
// The time stepper: forces from the one contact law, integrated by velocity Verlet.
//
// Scheme (velocity Verlet, kick-drift-kick, for translation and rotation alike):
//   v += (dt/2) F/m,  omega += (dt/2) tau/I,  x += dt v,   F, tau <- forces(x, v),   v += (dt/2) F/m, ...
// It is symplectic and second order for conservative forces; the dissipative forces (dashpot, Coulomb) and the
// tangential spring increment u += v_t dt see the mid-step velocity v(t + dt/2), as LAMMPS fix nve/sphere does.
// At coarse resolution this lag lowers the effective restitution (docs/dem.md, work-precision).
//
// Parallelism without races and with reproducible sums: each thread owns the grains of a slab of x and computes
// every force on them, in the order in which one thread scatters them (the neighbour list's), a pair between
// two slabs on both sides. Results are bitwise identical for any thread count (slab_decomposition.hpp,
// dem_engine.cpp, advance_slabs()).
//
// In-run invariant: any overlap above max_overlap_ratio (r_a + r_b) stops the run with the offending pair,
// overlap and step (std::runtime_error), since it means dt or kn no longer resolve the contacts.
#include <cstdint>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "dem/contact_law.hpp"
#include "dem/contact_parameters.hpp"
#include "dem/grain_shape.hpp"
#include "dem/grains.hpp"
#include "dem/near_pairs.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/plane_wall.hpp"
#include "dem/segment_wall.hpp"
#include "dem/slab_decomposition.hpp"

namespace wallforce::dem {

struct PairRecord;  // dem_engine.cpp

/// What is fixed for a run.
struct DemSetup {
  ContactLaw law;
  double time_step = 4e-6;                               // s
  Eigen::Vector2d gravity = Eigen::Vector2d(0.0, -9.81);  // m/s^2 in the (x, z) frame
  double length_x = 0.0;                                  // m, periodic length along x
  double skin = 0.0;                                      // m, Verlet skin
  double max_overlap_ratio = 0.1;                         // delta / (r_a + r_b) that aborts the run
  GrainShape shape = GrainShape::sphere;
  int threads = 1;                                        // OpenMP threads; results are identical for any count
  // Every this many steps (0: never) the mobile grains are renumbered in space (DemEngine::reorder_grains()),
  // so that grains near in space are near in memory. It changes the order of every force sum, so a
  // run differs from one renumbered at other steps (or never) in the last bits, and then as chaotic flows do;
  // any thread count and any skin still give the same bits.
  std::uint64_t reorder_interval = 0;
  // A team takes at most one thread per this many grains (fewer cost more in barriers than they save; the wall
  // scene's 526-grain control cell ran 2.2 times slower on two threads than on one). Speed only.
  std::size_t min_grains_per_thread = 1000;
};

/// What a scene does at every step k (0, 1, ... within one advance() call): for scenes that prescribe the motion
/// of some grains step by step, or step another engine beside this one. Each may be empty; an exception thrown
/// by one ends the call, at the latest after that step, and is rethrown.
struct StepHooks {
  // On several threads the grains live in slabs during a call (advance_slabs()): at a hook the engine's arrays
  // hold the current positions and velocities of the fixed grains, the only ones a hook may prescribe, and the
  // current state of the walls' candidates; the other grains are as they were at the call's start.
  /// Serial, before step k's kick-drift: may set prescribed grains' positions and velocities (prescribed_state()).
  std::function<void(std::uint64_t)> before_step;
  /// Serial, after step k (forces, walls, impulses and the step count done; the velocities are the mid-step
  /// ones, as the closing half kick is fused into the next step's).
  std::function<void(std::uint64_t)> after_step;
  /// Independent work that touches none of this engine's data (another engine's step): on several threads it
  /// runs on the team's last thread (with an owned end, below: the hooks' thread) just before its step k's pair
  /// forces, inside that thread's measured time, so that the cut gives the thread fewer grains; on one thread,
  /// before step k's forces.
  std::function<void(std::uint64_t)> side;
  /// The grains the hooks prescribe, and the only ones they read of this engine: [prescribed_begin,
  /// prescribed_end), all fixed (advance() checks). On several threads, when one slab owns them all and one slab
  /// owns all the walls' candidates, each step ends on those slabs' threads with no serial end and no barrier
  /// after the forces: the walls after that thread's forces, the hooks (and the side task, before its forces) on the
  /// other's, which then sees current only these grains (advance_slabs()). There the hooks of step k run before
  /// step k's overlap check, step count and fixed grains' impulse, which come after step k + 1's barrier: a
  /// call that stops on an overlap (OverlapExploded, which reports step k exactly) has run them and drifted
  /// the grains on, and the scene is to be discarded. Empty (the default): any fixed grain, a serial end.
  std::uint32_t prescribed_begin = 0, prescribed_end = 0;
};

/// What changes each step: everything a bitwise restart needs.
struct DemState {
  Grains grains;
  NeighborList neighbors;
  std::vector<PlaneWall> walls;
  std::vector<SegmentWall> segments;  // walls of finite height (segment_wall.hpp)
  std::uint64_t step = 0;
  bool forces_current = false;  // grains.fx/fz/torque hold the forces of the current positions
  Eigen::Vector2d fixed_impulse = Eigen::Vector2d::Zero();  // N s, time integral of the force on fixed grains

  double time(double dt) const { return static_cast<double>(step) * dt; }
  bool operator==(const DemState&) const = default;
};

/// Per-pair results of a force evaluation (scratch), recorded only on the last step of each advance() call
/// that asks for them (and at construction).
struct PairForces {
  std::vector<double> fx, fz;           // force on the pair's second grain, N
  std::vector<double> branch_x, branch_z;  // centre of second minus centre of first (minimum image), m
  std::vector<std::uint8_t> touching;
};

/// Two grains overlap beyond max_overlap_ratio (r_a + r_b): the step is unstable or something forces grains
/// into each other. Carries the pair so a scene can tell which grains they were.
class OverlapExploded : public std::runtime_error {
 public:
  OverlapExploded(const std::string& what, std::size_t a, std::size_t b) : std::runtime_error(what), a(a), b(b) {}
  std::size_t a, b;
};

/// A listed pair's overlap ratio, (r_a + r_b - distance) / (r_a + r_b), with what an overlap report names of it.
struct DeepestPair {
  static constexpr std::uint64_t kNone = ~std::uint64_t{0};
  double ratio = 0.0;
  std::uint64_t pair = kNone;  // its index in the list
  std::uint32_t a = 0, b = 0;
  double x[2] = {}, z[2] = {}, vx[2] = {}, vz[2] = {};
};

class DemEngine {
 public:
  /// Validates dt against the stability limit and evaluates the initial forces if needed.
  DemEngine(DemSetup setup, DemState state);

  /// Takes `steps` velocity-Verlet steps; pair_forces() then holds the forces of the last one, unless
  /// `record_pairs` is false (it then keeps what it held: a scene that never reads it saves the stores).
  /// `hooks`: what a scene does at every step of the call (StepHooks).
  void advance(std::uint64_t steps, bool record_pairs = true, const StepHooks& hooks = {});

  /// Each thread's share of the modelled work in the slabs of x (advance_slabs()), from their measured rates;
  /// empty until a call ran on a team. Like the weights, they never decide a number.
  const std::vector<double>& work_shares() const { return slab_share_; }
  /// Steps a team ended on one thread (serial_step_end()), not on the slabs' own threads (a diagnostic).
  std::uint64_t serial_step_ends() const { return serial_step_ends_; }

  const DemSetup& setup() const { return setup_; }
  const DemState& state() const { return state_; }
  /// For scenes that prescribe the motion of some grains (inv_mass = inv_inertia = 0) between steps: their
  /// positions and velocities may be set here; the next step notices moves beyond the skin and rebuilds the
  /// list. Grains may also be added or removed here (grain_exchange.hpp), followed by grains_changed().
  DemState& prescribed_state() { return state_; }
  /// After grains were added, removed or moved in prescribed_state(): checks the state as the constructor does
  /// and evaluates the forces, on the list patched for the added and moved grains (neighbor_list_patch(); a
  /// build where that costs less), keeping the engine's buffers and work shares (a scene that exchanges
  /// grains every few steps would otherwise reallocate them all, and build the list, each time).
  void grains_changed();
  const PairForces& pair_forces() const { return pairs_; }
  double time() const { return state_.time(setup_.time_step); }
  /// Heap bytes held by the state and the per-pair scratch (capacities), with the threaded path's buffers.
  std::size_t memory_bytes() const;
  /// Total force on the fixed grains at the last evaluation, N.
  Eigen::Vector2d fixed_force() const;

 private:
  /// The constructor's checks and set-up of the state, and its forces when they are not current; patch_list:
  /// a stale list is patched where it can be (neighbor_list_patch()) rather than built.
  void prepare_state(bool patch_list);
  enum class ListRefresh { none, build, patch };
  /// The forces of the positions of step `positions_step`, after refreshing the list as asked.
  void compute_forces(double spring_dt, ListRefresh refresh, std::uint64_t positions_step, bool record);
  /// The pair forces on one thread, added to the grains' forces when `scatter`; true when some touching pair
  /// overlaps by more than max_overlap_ratio (r_a + r_b).
  template <bool Record>
  bool pair_loop(double spring_dt, bool scatter, std::uint64_t positions_step);
  /// pairs_ and the pair torques sized to the list, as the kernels' record.
  PairRecord pair_record();
  /// advance() between two renumberings: on one thread, or on a team (advance_parallel()).
  void advance_steps(std::uint64_t steps, bool record_pairs, const StepHooks& hooks);
  /// advance() on one thread.
  void advance_serial(std::uint64_t steps, bool record_pairs, const StepHooks& hooks);
  /// advance() on several threads: each thread a slab of x on private arrays (slab_decomposition.hpp;
  /// dem_engine.cpp explains the order).
  void advance_slabs(std::uint64_t steps, bool record_pairs, const StepHooks& hooks, int team);
  /// The end of a threaded step with walls or hooks (serial: walls, impulses, step count, hooks).
  void serial_step_end(std::uint64_t s, std::uint64_t steps, bool any_deep, const Eigen::Vector2d& fixed_now,
                       Eigen::Vector2d& fixed_before, const StepHooks& hooks, const std::exception_ptr& side_error);
  /// The walls' part of a step's end, once the pair forces are known: the plane walls move, and the impulses
  /// take the old and the new wall forces (trapezoid rule), which act on the candidates in the engine's arrays.
  void walls_step_end(std::uint64_t step);
  /// One slab's forces of the step, as pair_loop() computes them for its grains; Record: into its record.
  template <bool Record>
  bool slab_forces(Slab& slab, std::uint64_t positions_step);
  std::vector<Slab> slabs_;
  SlabCut slab_cut_;
  std::vector<double> slab_share_;    // each thread's share of the modelled work (slab_shares())
  bool slab_share_timed_ = false;     // slab_share_ came from a timing
  std::vector<double> slab_seconds_;  // each thread's seconds on its slab since the cut, kBusyStride apart
  // The slabs hold the cut of list build slab_build_ of the current grains (a call that builds nothing and
  // follows no change of grains refreshes them, slab_refresh(), instead of a new cut).
  bool slabs_current_ = false;
  std::uint64_t slab_build_ = 0;
  std::uint64_t serial_step_ends_ = 0;
  /// The fixed grains' total force of step s, summed as fixed_force() sums it, from the copies a team made.
  Eigen::Vector2d fixed_force_of_step(std::uint64_t s) const;
  /// A team's books of step s once its forces are known: the fixed grains' impulse by the trapezoid rule (from
  /// the previous evaluation's force `fixed_before`, which becomes step s's) and the step count.
  void close_team_step(std::uint64_t s, Eigen::Vector2d& fixed_before);
  /// Renumbers the mobile grains (the fixed ones keep their indices, which scenes rely on) by column, then row,
  /// of a grid of cells 2 r_max wide, carrying everything that is per grain or per pair along.
  void reorder_grains();
  /// The threads a step takes: setup_.threads, fewer for few grains.
  int team_size() const;
  std::uint64_t reordered_at_ = ~std::uint64_t{0};  // the step of the last renumbering
  void record_pair_forces();
  void update_pair_damping();
  /// The serial path's report of a deep overlap: the first of the deepest listed pairs, from the engine's arrays.
  [[noreturn]] void report_overlap() const;
  [[noreturn]] void throw_overlap(const DeepestPair& deepest, std::uint64_t step) const;
  /// A slab's part of that report: the deepest of the pairs it writes (those of its owned first grains).
  DeepestPair slab_deepest_pair(const Slab& slab) const;
  /// step: the step an error names (on a team the step count trails on another thread).
  void compute_wall_forces(double spring_dt, std::uint64_t step);
  void compute_segment_forces(double spring_dt, std::uint64_t step);
  void refresh_wall_candidates();
  /// One grain against a wall (plane or segment): the one contact law with the wall as an infinitely heavy
  /// grain a; adds the force and torque to grain i, updates its spring, returns the force on the grain.
  Eigen::Vector2d wall_contact(std::size_t i, double overlap, double nx, double nz,
                               const Eigen::Vector2d& wall_velocity, double spring_dt, std::uint64_t step,
                               double& spring, ContactForce& force);

  DemSetup setup_;
  DemState state_;
  PairForces pairs_;
  std::vector<double> pair_torque_first_, pair_torque_second_;
  std::vector<std::uint32_t> fixed_grains_;
  std::vector<double> pair_damping_;  // Cn per listed pair, set at each list build
  std::vector<std::uint32_t> contact_pair_;  // serial force pass: the listed pairs that touch (scratch)
  NearPairs near_;  // of the serial force pass (near_pairs.hpp), delta = near_half_reach()
  double near_half_reach() const { return kNearShareOfSkin * state_.neighbors.skin; }
  // Measured from 1/50 to 1/2 of the skin on the benchmark's chutes (docs/dem.md): flat from 1/50 to 1/16.
  static constexpr double kNearShareOfSkin = 0.0625;
  std::vector<double> fixed_force_steps_;  // advance_slabs(): fixed grains' forces of the last two steps
  static constexpr std::size_t kBusyStride = 8;  // one cache line
  NeighborBuildScratch build_scratch_;
  // Per plane wall and segment, the grains that can touch it before the next list build: within r + skin of
  // it where the list was built, since no grain moves more than skin/2 in between (the list's own guarantee).
  // The others are not visited; their springs are zero. A wall moving along its normal visits every grain.
  std::vector<std::vector<std::uint32_t>> plane_candidates_, segment_candidates_;
  std::vector<SegmentWall> candidate_segments_;  // the segments the candidates were found for (geometry only)
  std::uint64_t candidates_of_build_ = 0;        // the list build they were found at (0: none yet)
};

/// Translational plus rotational kinetic energy of the mobile grains, J.
double kinetic_energy(const Grains& grains);
/// Elastic energy stored in normal and tangential springs (pairs and walls), J.
double elastic_energy(const DemEngine& engine);
/// Number of touching pairs plus wall contacts of the last force evaluation.
std::size_t contact_count(const DemEngine& engine);

}  // namespace wallforce::dem
