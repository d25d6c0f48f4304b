#pragma once
// Spatial decomposition of one engine's grains between the threads of a team (issue 17): each thread owns the
// grains of a slab of x (a run of columns of the periodic domain) and steps them on private arrays, beside
// copies of the other slabs' grains its pairs reach (its ghosts). A ghost's kinematics are refreshed every
// step from its owner's export buffer; nothing else is shared between steps, so a step needs one barrier, no
// thread reads arrays another writes, and the pair loop is the serial one (a ghost's own sums are computed
// and never read).
//
// Bitwise the serial path: a slab lists every listed pair with an owned grain, in the global list's order and
// orientation (first < second by global index), so each owned grain receives its pair forces in the order one
// thread adds them (increasing pair index), from the same springs and damping. A pair between two slabs is
// computed on both, from the same values, so its two springs stay equal; the slab of its first grain writes
// it back. The local numbering (owned grains first, then ghosts) changes no number.
//
// The slabs change only at a list build, between steps: the grains and springs go back to the engine's arrays
// (slab_gather()), the list is built, and the slabs are cut again (slab_partition(), slab_extract()).
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#include "dem/grains.hpp"
#include "dem/near_pairs.hpp"
#include "dem/neighbor_list.hpp"

namespace wallforce::dem {

/// Storage on 64-byte boundaries: the kick-drift's vector loads and stores then never straddle a cache line.
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{64})); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t{64}); }
  bool operator==(const CacheLineAllocator&) const { return true; }
};
template <class T>
using AlignedVector = std::vector<T, CacheLineAllocator<T>>;

struct alignas(64) Slab {  // a cache line apart: each thread writes its own
  std::vector<std::uint32_t> global;  // local -> global grain: owned [0, owned), then the ghosts
  std::size_t owned = 0;
  AlignedVector<double> x, z, vx, vz, omega, fx, fz, torque;
  AlignedVector<double> radius, inv_mass, inv_inertia, weight_x, weight_z;  // weight: m g, zero for fixed grains
  AlignedVector<double> x_at_build, z_at_build;                             // of the owned grains
  // The pairs with an owned grain, in the global list's order, by local index.
  std::vector<std::uint32_t> first, second, global_pair;
  std::vector<std::uint8_t> writes_spring;  // the pair's first grain is owned: this slab writes its spring back
  std::vector<double> spring, damping;
  std::vector<std::uint32_t> touching;  // scratch of the pair loop
  // The record of the last step of a call, by local pair (PairForces' fields and the pair torques).
  std::vector<double> rec_fx, rec_fz, rec_torque_a, rec_torque_b, rec_branch_x, rec_branch_z;
  std::vector<std::uint8_t> rec_touching;
  std::vector<std::uint32_t> exported;                  // owned local indices that are ghosts of other slabs
  std::vector<double> export_buffer[2];                 // per step parity: x, z, vx, vz, omega of each
  std::vector<std::uint32_t> ghost_slab, ghost_slot;    // per ghost: its owner and its place in their exports
  std::vector<std::uint32_t> fixed_local, fixed_rank;   // owned fixed grains: local index, rank among fixed
  // Owned mobile grains that a step's serial work reads and writes in the engine's arrays: the walls'
  // candidates (slab_list_synced()); the fixed grains (fixed_local) are synced too, as hooks may prescribe
  // their motion.
  std::vector<std::uint32_t> synced;
  std::vector<std::uint32_t> prescribed;  // owned grains the step hooks prescribe (StepHooks::prescribed_begin)
  double work = 0.0;                                    // modelled work at the cut (slab_partition())
  NearPairs near;  // by local pair, from the owned grains' positions; not valid after each extraction
};

/// What the cut keeps between builds: each grain's slab and the scratch of the extraction.
struct SlabCut {
  std::vector<std::uint32_t> owner;          // slab of each grain
  std::vector<std::uint32_t> export_slot;    // per grain: its place in its owner's exports (ghosts only)
  std::vector<std::vector<std::uint32_t>> local_of;  // per slab: global -> local (kNone outside)
  std::vector<std::uint32_t> column;  // column of each grain
  std::vector<double> column_work;
  // pairs_of[t][u]: the pairs of slab u among thread t's run of the list (slab_sort_pairs()), increasing.
  std::vector<std::vector<std::vector<std::uint32_t>>> pairs_of;
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
};

/// Each grain's slab: the domain's columns (about 2 r_max wide) cut into len(share) runs along x, run t holding
/// the fraction share[t] of the modelled work (a kick-drift and a share of each listed pair per grain). The
/// shares come from the threads' measured rates (slab_shares()); any cut gives the same numbers.
void slab_partition(const Grains& grains, const NeighborList& list, double length_x, const std::vector<double>& share,
                    SlabCut& cut, std::vector<Slab>& slabs);

/// Thread t's run of the list (the t-th of `team` equal runs) sorted into the pairs of each slab, those of a pair's
/// two grains: each pair read once by the team, not once by each slab. After slab_partition(); every thread's
/// slab_sort_pairs() must be done before any slab_extract() (a barrier between).
void slab_sort_pairs(std::size_t t, std::size_t team, const NeighborList& list, SlabCut& cut);
/// Thread t's part of the extraction: its grains, pairs (from every thread's slab_sort_pairs(), in the list's
/// order), exports and fixed grains, from the engine's arrays. Every slab's slab_extract() must be done before
/// any slab_link_ghosts() (a barrier between).
void slab_extract(std::size_t t, const Grains& grains, const NeighborList& list, const std::vector<double>& damping,
                  const std::vector<std::uint32_t>& fixed_grains, double gravity_x, double gravity_z, SlabCut& cut,
                  Slab& slab);
void slab_link_ghosts(const SlabCut& cut, Slab& slab);
/// The owned grains' kinematics and forces, and the slab's springs, again from the engine's arrays, for a slab
/// extracted from the same list and grains (a new call with no list build or change of grains since): what a
/// scene may have set between calls, without a new cut.
void slab_refresh(const Grains& grains, const NeighborList& list, Slab& slab);

/// Slab t's synced grains (Slab::synced): its grains among the walls' candidate lists (global indices), each
/// once, or every_mobile: all its mobile grains; and its prescribed grains among [prescribed_begin,
/// prescribed_end) (Slab::prescribed). After slab_extract().
void slab_list_synced(std::size_t t, const SlabCut& cut, const std::vector<std::vector<std::uint32_t>>& plane_candidates,
                      const std::vector<std::vector<std::uint32_t>>& segment_candidates, bool every_mobile,
                      std::uint32_t prescribed_begin, std::uint32_t prescribed_end, Slab& slab);
/// Into the engine's arrays, the synced grains' kinematics and forces (what the walls read); back, the forces
/// the walls added.
void slab_put_synced(const Slab& slab, Grains& grains);
void slab_take_synced(Slab& slab, const Grains& grains);
/// Into the engine's arrays, the positions of the owned grains `local` (fixed grains, which the hooks read);
/// back, their positions and velocities (which the hooks may have set).
void slab_put_positions(const Slab& slab, const std::vector<std::uint32_t>& local, Grains& grains);
void slab_take_motion(Slab& slab, const std::vector<std::uint32_t>& local, const Grains& grains);

/// The owned grains' kinematics into the export buffer of step parity `parity`.
void slab_export(Slab& slab, int parity);
/// The ghosts' kinematics from their owners' export buffers of step parity `parity`.
void slab_import_ghosts(Slab& slab, const std::vector<Slab>& slabs, int parity);

/// The owned grains' kinematics and forces, and the springs the slab writes, back into the engine's arrays.
void slab_gather(const Slab& slab, Grains& grains, NeighborList& list);

/// New shares from the seconds each thread worked on its slab's modelled work: the fraction `move` of the way to
/// the shares of equal time (all of it at the first timing; halfway after, so that timing noise is damped).
/// Returns false, keeping the shares, when some thread has no timing or no work.
bool slab_shares(const std::vector<Slab>& slabs, const std::vector<double>& seconds, double move,
                 std::vector<double>& share);

}  // namespace wallforce::dem
