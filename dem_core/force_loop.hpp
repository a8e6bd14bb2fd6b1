// The force evaluation, written once and instantiated per contact kernel:
// (1) per pair: the law's force, stored for the partner and summed for the row
// grain (pair_loop.hpp); per wall candidate: the wall contacts
// (wall_loop.hpp); (2) per grain: the partner contributions gathered, body
// forces added (grain_sum.hpp). No sums across threads (the one reduction is
// a maximum, exact in any order), so results do not depend on the number of
// threads.
#pragma once

#include <algorithm>
#include <cstdint>

#include "dem_core/box.hpp"
#include "dem_core/contact_forces.hpp"
#include "dem_core/contact_history.hpp"
#include "dem_core/contact_kernel.hpp"
#include "dem_core/grain_kinematics.hpp"
#include "dem_core/grain_sum.hpp"
#include "dem_core/neighbor_list.hpp"
#include "dem_core/pair_loop.hpp"
#include "dem_core/parallel.hpp"
#include "dem_core/particles.hpp"
#include "dem_core/wall_loop.hpp"

namespace regoseis::dem {

/// Outcome a caller checks: the largest overlap seen [m].
struct ForceSummary {
  double max_overlap = 0;
};

/// The largest overlaps [m] a force evaluation saw, one slot per writer so
/// that no two threads write one: the pairs' (the team's reduction), each
/// wall's (the one thread that takes it).
struct OverlapMaxima {
  double pairs = 0;
  double walls[2] = {0, 0};
  double largest() const { return std::max({pairs, walls[kBottom], walls[kTop]}); }
};

/// Sizes the per-pair results for `nl`, before a team shares them out.
template <class K>
void size_outputs(const NeighborList& nl, ContactForces& out) {
  const std::size_t np = nl.pairs();
  for (auto* v : {&out.fx, &out.fy, &out.fz, &out.overlap}) v->resize(np);
  if constexpr (K::kFriction)
    for (auto* v : {&out.tix, &out.tiy, &out.tiz, &out.tjx, &out.tjy, &out.tjz}) v->resize(np);
  if constexpr (K::kLedger)
    for (auto* v : {&out.damping_power, &out.tangential_power}) v->resize(np);
}

/// The force evaluation as each thread of a team runs it (or one thread
/// alone): (1) its share of the pairs, and the bottom wall on the first
/// thread, the top wall on the last (they hold those grains); a barrier; (2)
/// its block of grains (detail::sum_and_kick). One team for both phases, and
/// for the step's drift before them (Simulation::step): a parallel region
/// costs some microseconds to open and close, a barrier inside one less
/// (docs/performance.md). Contract: `nl` was built for the current order of
/// `p`; memory arrays are sized for `nl` and `p`, `out` by size_outputs; `kin`
/// holds every grain's kinematics (written before a barrier of the team).
/// `maxima` is shared by the team and read after it; the top wall's grain
/// force is the caller's (detail::top_wall_grain_force).
template <class K>
void force_phases(const K& k, ParticleStore& p, const NeighborList& nl, ContactHistory& h, ContactForces& out,
                  EnergyLedger& ledger, const Domain& d, const ForceInputs& in, const GrainKinematics* kin,
                  OverlapMaxima& maxima) {
  const detail::PairStreams s = detail::pair_streams(nl, h, out, kin);
  detail::pair_loop(k, s, d.lx, d.ly, in.dt, static_cast<std::int32_t>(nl.pairs()), maxima.pairs);
  if (first_thread())
    maxima.walls[kBottom] = detail::wall_contacts(k, p, kin, nl.bottom_candidates, h.walls[kBottom],
                                                  out.walls[kBottom], d.bottom_z, 0.0, 1.0, in.dt);
  if (last_thread())
    maxima.walls[kTop] = d.has_top() ? detail::wall_contacts(k, p, kin, nl.top_candidates, h.walls[kTop],
                                                             out.walls[kTop], d.top.z, d.top.v_predicted, -1.0, in.dt)
                                     : detail::wall_contacts(k, p, kin, {}, h.walls[kTop], out.walls[kTop], 0.0, 0.0,
                                                             -1.0, in.dt);
#pragma omp barrier
  detail::sum_and_kick<K>(p, nl, out, ledger, in, d.has_top(), block_of(static_cast<std::int32_t>(p.size())));
}

/// The pair phase alone: every listed pair's contact, stored per pair in `out`
/// (sized here); springs advanced by `dt`. `kin` holds the grains' packed
/// kinematics (pack_kinematics). Returns the largest overlap [m].
template <class K>
double pair_forces(const K& k, const NeighborList& nl, ContactHistory& h, ContactForces& out, const Domain& d,
                   double dt, const GrainKinematics* __restrict kin) {
  size_outputs<K>(nl, out);
  const detail::PairStreams s = detail::pair_streams(nl, h, out, kin);
  const auto np = static_cast<std::int32_t>(nl.pairs());
  double max_xi = 0;
#pragma omp parallel if (worth_a_team(nl.pairs()))
  detail::pair_loop(k, s, d.lx, d.ly, dt, np, max_xi);
  return max_xi;
}

/// Evaluates all forces and torques for the current positions and predicted
/// velocities (above), advancing the contact memory by one step `in.dt`, in a
/// team of its own (force_phases); also updates the top wall's grain force.
template <class K>
ForceSummary compute_forces(const K& k, ParticleStore& p, const NeighborList& nl, ContactHistory& h,
                            ContactForces& out, EnergyLedger& ledger, Domain& d, const ForceInputs& in,
                            ForceWorkspace& ws) {
  if (!ws.packed) pack_kinematics(p, in.dt, ws);
  ws.packed = false;  // a new step's motion invalidates it
  size_outputs<K>(nl, out);
  OverlapMaxima maxima;
  const GrainKinematics* kin = ws.kin.data();
#pragma omp parallel if (worth_a_team(nl.pairs()))
  force_phases(k, p, nl, h, out, ledger, d, in, kin, maxima);
  d.top.grain_force_n = d.has_top() ? detail::top_wall_grain_force(out) : 0.0;
  return ForceSummary{maxima.largest()};
}

/// compute_forces with the kernel a contact model selected (select_kernel).
/// Compiled once, in simulation.cpp, for every kernel: callers outside the
/// step (the microbenchmarks) time the library's own code and do not compile
/// the kernels again.
ForceSummary compute_forces(const AnyKernel& kernel, ParticleStore& p, const NeighborList& nl, ContactHistory& h,
                            ContactForces& out, EnergyLedger& ledger, Domain& d, const ForceInputs& in,
                            ForceWorkspace& ws);

/// The pair phase alone (pair_forces) with the kernel a contact model selected,
/// on the kinematics packed in `ws` (packed here when there are none): what
/// the roofline's pair row times (bench/roofline.cpp). Compiled once, in
/// simulation.cpp.
double compute_pair_forces(const AnyKernel& kernel, const ParticleStore& p, const NeighborList& nl,
                           ContactHistory& h, ContactForces& out, const Domain& d, const ForceInputs& in,
                           ForceWorkspace& ws);

}  // namespace regoseis::dem
