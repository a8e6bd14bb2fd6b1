// Composition of the contact law from its effects, at compile time: Hertz
// normal + Tsuji damping always; a tangential law (none, linear, Mindlin);
// cohesion on or off; the energy ledger on or off. A run picks one of the
// twelve instantiations once (select_kernel); effects it leaves out are removed
// with `if constexpr` and cost nothing in the contact loop.
#pragma once

#include <string>
#include <variant>

#include "dem_core/contact_model.hpp"
#include "dem_core/laws/cohesion.hpp"
#include "dem_core/laws/hertz_normal.hpp"
#include "dem_core/laws/restitution_damping.hpp"
#include "dem_core/laws/tangential_spring.hpp"
#include "dem_core/neighbor_list.hpp"

namespace regoseis::dem {

template <class TangentialLaw, class CohesionLaw, bool Ledger>
struct ContactKernel {
  using Tangential = TangentialLaw;
  using Cohesion = CohesionLaw;
  static constexpr bool kFriction = Tangential::enabled;
  static constexpr bool kCohesion = Cohesion::enabled;
  static constexpr bool kLedger = Ledger;

  double e_star = 0;  // E* [Pa], for wall contacts (pairs carry k_n)
  TsujiDamping damping;
  Tangential tangential;
  Cohesion cohesion;
};

template <class T, class C>
using KernelPair = std::variant<ContactKernel<T, C, false>, ContactKernel<T, C, true>>;

using AnyKernel = std::variant<
    ContactKernel<NoFriction, NoCohesion, false>, ContactKernel<NoFriction, NoCohesion, true>,
    ContactKernel<NoFriction, RumpfCohesion, false>, ContactKernel<NoFriction, RumpfCohesion, true>,
    ContactKernel<LinearTangentialSpring, NoCohesion, false>,
    ContactKernel<LinearTangentialSpring, NoCohesion, true>,
    ContactKernel<LinearTangentialSpring, RumpfCohesion, false>,
    ContactKernel<LinearTangentialSpring, RumpfCohesion, true>,
    ContactKernel<MindlinTangentialSpring, NoCohesion, false>,
    ContactKernel<MindlinTangentialSpring, NoCohesion, true>,
    ContactKernel<MindlinTangentialSpring, RumpfCohesion, false>,
    ContactKernel<MindlinTangentialSpring, RumpfCohesion, true>>;

/// The kernel for a contact model (validated first). The Tsuji alpha is derived
/// here from the restitution.
AnyKernel select_kernel(const ContactModel& model);

/// Name of the effects a kernel composes, for logs ("hertz+tsuji+mindlin+ledger").
std::string kernel_name(const AnyKernel& k);

/// Fills the per-pair constants of `nl` (k_n, sqrt(m* k_n), cohesion) from the
/// grains' radii and masses.
void fill_pair_constants(const ParticleStore& p, const ContactModel& model, NeighborList& nl);

}  // namespace regoseis::dem
