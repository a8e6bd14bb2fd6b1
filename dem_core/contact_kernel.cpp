#include "dem_core/parallel.hpp"
#include "dem_core/contact_kernel.hpp"

#include <cmath>

namespace regoseis::dem {

namespace {
template <class T, class C>
AnyKernel with_ledger(const ContactKernel<T, C, false>& k, bool ledger) {
  if (!ledger) return k;
  ContactKernel<T, C, true> l;
  l.e_star = k.e_star;
  l.damping = k.damping;
  l.tangential = k.tangential;
  l.cohesion = k.cohesion;
  return l;
}

template <class T>
AnyKernel with_cohesion(const ContactModel& m, double e_star, const TsujiDamping& damping, const T& t) {
  if (m.cohesive()) {
    ContactKernel<T, RumpfCohesion, false> k;
    k.e_star = e_star;
    k.damping = damping;
    k.tangential = t;
    k.cohesion.tensile_strength_pa = m.tensile_strength_pa;
    return with_ledger(k, m.energy_ledger);
  }
  ContactKernel<T, NoCohesion, false> k;
  k.e_star = e_star;
  k.damping = damping;
  k.tangential = t;
  return with_ledger(k, m.energy_ledger);
}
}  // namespace

AnyKernel select_kernel(const ContactModel& model) {
  model.validate();
  const Material& mat = model.material;
  const double e_star = mat.effective_modulus_pa();
  const TsujiDamping damping = TsujiDamping::from_restitution(model.restitution);
  if (!model.frictional()) return with_cohesion(model, e_star, damping, NoFriction{});
  if (model.tangential == TangentialModel::linear) {
    LinearTangentialSpring t{model.linear_stiffness_n_m, mat.friction_coefficient, model.tangential_damping_ratio};
    return with_cohesion(model, e_star, damping, t);
  }
  MindlinTangentialSpring t{6.0 * mat.effective_shear_modulus_pa() / e_star, mat.friction_coefficient,
                            model.tangential_damping_ratio};
  return with_cohesion(model, e_star, damping, t);
}

std::string kernel_name(const AnyKernel& any) {
  return std::visit(
      [](const auto& k) {
        using K = std::decay_t<decltype(k)>;
        std::string s = "hertz+tsuji";
        if constexpr (std::is_same_v<typename K::Tangential, LinearTangentialSpring>) s += "+linear-spring";
        if constexpr (std::is_same_v<typename K::Tangential, MindlinTangentialSpring>) s += "+mindlin";
        if constexpr (K::kCohesion) s += "+rumpf-cohesion";
        if constexpr (K::kLedger) s += "+ledger";
        return s;
      },
      any);
}

void fill_pair_constants(const ParticleStore& p, const ContactModel& model, NeighborList& nl) {
  const double e_star = model.material.effective_modulus_pa();
  const std::size_t np = nl.pairs();
  nl.k_n.resize(np);
  nl.damp_base.resize(np);
  const bool coh = model.cohesive();
  nl.coh_plateau.resize(coh ? np : 0);
  nl.coh_inv_width.resize(coh ? np : 0);
  RumpfCohesion rumpf;
  rumpf.tensile_strength_pa = model.tensile_strength_pa;
  const auto n = static_cast<std::int32_t>(p.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelItems)
  for (std::int32_t i = 0; i < n; ++i) {
    for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q) {
      const std::int32_t j = nl.partner[q];
      const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      const double m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      const double k = HertzNormal::stiffness(e_star, r_eff);
      nl.k_n[q] = k;
      nl.damp_base[q] = std::sqrt(m_eff * k);
      if (coh) {
        const double plateau = rumpf.plateau_force(r_eff);
        nl.coh_plateau[q] = plateau;
        nl.coh_inv_width[q] = 1.0 / rumpf.ramp_width(plateau, k);
      }
    }
  }
}

}  // namespace regoseis::dem
