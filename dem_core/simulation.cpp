#include "dem_core/parallel.hpp"
#include "dem_core/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <variant>

#include "common/errors.hpp"
#include "dem_core/force_loop.hpp"

namespace regoseis::dem {

void SimulationSettings::validate() const {
  contact.validate();
  domain.validate();
  if (!(std::isfinite(neighbors.skin_m) && neighbors.skin_m > 0))
    throw ConfigError("neighbors.skin_m", "a Verlet skin > 0 [m]", format_value(neighbors.skin_m));
  if (!(std::isfinite(gravity.x) && std::isfinite(gravity.y) && std::isfinite(gravity.z)))
    throw ConfigError("gravity_m_s2", "a finite gravity [m/s^2]", "a non-finite component");
  if (!(std::isfinite(background_damping) && background_damping >= 0))
    throw ConfigError("background_damping_per_s", "a drag rate >= 0 [1/s]", format_value(background_damping));
  if (!(std::isfinite(time_step_s) && time_step_s > 0))
    throw ConfigError("time_step_s", "a time step > 0 [s]", format_value(time_step_s));
  if (!(std::isfinite(overlap_limit) && overlap_limit > 0 && overlap_limit < 1))
    throw ConfigError("overlap_limit", "a fraction of a radius in (0, 1) [-]", format_value(overlap_limit));
}

namespace {
void validate_grains(const ParticleStore& p) {
  if (p.size() == 0) throw ConfigError("grains", "at least one grain", "none");
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(std::isfinite(p.radius[i]) && p.radius[i] > 0))
      throw ConfigError("grains.radius_m", "a radius > 0 [m] for every grain",
                        format_value(p.radius[i]) + " for grain id " + std::to_string(p.id[i]));
    if (!(std::isfinite(p.mass[i]) && p.mass[i] > 0))
      throw ConfigError("grains.mass_kg", "a mass > 0 [kg] for every grain",
                        format_value(p.mass[i]) + " for grain id " + std::to_string(p.id[i]));
    const double v[] = {p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i]};
    for (double c : v)
      if (!std::isfinite(c))
        throw ConfigError("grains", "finite positions and velocities",
                          "a non-finite value for grain id " + std::to_string(p.id[i]));
  }
}
}  // namespace

Simulation::Simulation(SimulationSettings settings, ParticleStore grains) : s_(std::move(settings)) {
  s_.validate();
  validate_grains(grains);
  st_.particles = std::move(grains);
  st_.top = s_.domain.top;
  domain_ = s_.domain;
  kernel_ = select_kernel(s_.contact);
  r_min_ = *std::min_element(st_.particles.radius.begin(), st_.particles.radius.end());
  const std::size_t n = st_.particles.size();
  st_.ledger.normal_damping_work.assign(n, 0.0);
  st_.ledger.tangential_work.assign(n, 0.0);
  st_.ledger.background_work.assign(n, 0.0);
  st_.ledger.for_each_memory_array([&](std::vector<double>& a) { a.assign(s_.contact.energy_ledger ? n : 0, 0.0); });
  rebuild();
  predict_current_velocities();
  evaluate_forces(0.0, 0.0);
}

Simulation::Simulation(SimulationSettings settings, SimulationState state)
    : s_(std::move(settings)), st_(std::move(state)) {
  s_.validate();
  domain_ = s_.domain;
  domain_.top = st_.top;
  kernel_ = select_kernel(s_.contact);
  r_min_ = *std::min_element(st_.particles.radius.begin(), st_.particles.radius.end());
  // A state saved under other settings (the ledger or friction switched on)
  // gets the memory these settings need; a state saved under the same
  // settings is left exactly as it was.
  const bool ledger_had_memory = st_.ledger.normal_damping_power.size() == st_.particles.size();
  fit_memory_to_settings(ledger_had_memory);
}

void Simulation::fit_memory_to_settings(bool ledger_had_memory) {
  resize_memory();
  const std::size_t n = st_.particles.size();
  for (auto* a : {&st_.ledger.normal_damping_work, &st_.ledger.tangential_work, &st_.ledger.background_work})
    a->resize(n, 0.0);
  const std::size_t nm = s_.contact.energy_ledger ? n : 0;
  st_.ledger.for_each_memory_array([nm](std::vector<double>& a) { a.resize(nm, 0.0); });
  // A ledger switched on needs the contacts' power now for its first
  // trapezoid: evaluate it, without advancing the springs (dt = 0).
  if (s_.contact.energy_ledger && !ledger_had_memory) {
    predict_current_velocities();
    evaluate_forces(0.0, 0.0);
  }
}

std::string Simulation::kernel_name() const { return dem::kernel_name(kernel_); }

void Simulation::resize_memory() {
  // Springs sized for the grains (walls) and the pairs, none without friction;
  // resizing keeps what exists (a model change keeps persisting contacts'
  // springs).
  const bool friction = s_.contact.frictional();
  const auto fit = [friction](ContactMemory& m, std::size_t size) {
    for (PairArray* a : {&m.sx, &m.sy, &m.sz}) a->resize(friction ? size : 0, 0.0);
  };
  for (ContactMemory& w : st_.history.walls) fit(w, st_.particles.size());
  fit(st_.history.pairs, st_.neighbors.pairs());
}

void Simulation::rebuild() { rebuild_at(st_.step); }

void Simulation::set_skin(double skin_m) {
  SimulationSettings s = s_;
  s.neighbors.skin_m = skin_m;
  s.validate();
  s_ = s;
  // No reference positions: step() rebuilds before it evaluates forces.
  st_.neighbors.ref_x.clear();
  st_.neighbors.ref_y.clear();
  st_.neighbors.ref_z.clear();
}

void Simulation::rebuild_at(std::int64_t step) {
  check_grains(step);
  ParticleStore& p = st_.particles;
  const std::vector<std::int64_t> old_ids = p.id;
  const std::vector<std::int32_t> order = sort_by_cell(p, domain_, s_.neighbors);
  st_.history.permute_grains(order);
  // The ledger's per-grain split follows the grains; its totals are what a
  // budget reads (a pair may change rows at a rebuild, which moves half a
  // step's work of it from one grain's entry to the other's).
  auto permute = [&order](std::vector<double>& a) {
    if (a.size() != order.size()) return;
    const auto copy = a;
    for (std::size_t k = 0; k < order.size(); ++k) a[k] = copy[order[k]];
  };
  for (auto* a : {&st_.ledger.normal_damping_work, &st_.ledger.tangential_work, &st_.ledger.background_work})
    permute(*a);
  st_.ledger.for_each_memory_array(permute);
  NeighborList old_list = std::move(st_.neighbors);
  ContactMemory old_memory = std::move(st_.history.pairs);
  st_.neighbors = NeighborList{};
  st_.neighbors.builds = old_list.builds;
  build_pairs(p, domain_, s_.neighbors, st_.neighbors);
  fill_pair_constants(kernel_, p, st_.neighbors);
  transfer_pair_memory(old_ids, old_list, old_memory, p, st_.neighbors, st_.history.pairs,
                       s_.contact.frictional());
  resize_memory();
}

void Simulation::predict_current_velocities() {
  st_.top.v_predicted = st_.top.v;
  workspace_.packed = false;  // evaluate_forces(0) packs u = v
}

ForceSummary compute_forces(const AnyKernel& kernel, ParticleStore& p, const NeighborList& nl, ContactHistory& h,
                            ContactForces& out, EnergyLedger& ledger, Domain& d, const ForceInputs& in,
                            ForceWorkspace& ws) {
  return std::visit([&](const auto& k) { return compute_forces(k, p, nl, h, out, ledger, d, in, ws); }, kernel);
}

double compute_pair_forces(const AnyKernel& kernel, const ParticleStore& p, const NeighborList& nl,
                           ContactHistory& h, ContactForces& out, const Domain& d, const ForceInputs& in,
                           ForceWorkspace& ws) {
  if (ws.kin.size() != p.size()) pack_kinematics(p, in.dt, ws);
  return std::visit([&](const auto& k) { return pair_forces(k, nl, h, out, d, in.dt, ws.kin.data()); }, kernel);
}

double Simulation::evaluate_forces(double dt, double kick) {
  ForceInputs in{dt, s_.gravity, s_.background_damping, kick};
  domain_.top = st_.top;
  const ForceSummary sum =
      compute_forces(kernel_, st_.particles, st_.neighbors, st_.history, st_.forces, st_.ledger, domain_, in, workspace_);
  st_.top.grain_force_n = domain_.top.grain_force_n;
  return sum.max_overlap;
}

namespace {
/// The opening half kick and the drift of block `b`, the displacement since
/// the last build checked against half the skin, and the force loop's hot copy
/// packed in the same pass (one sweep over memory). Returns 1 when a grain of
/// the block has moved too far (or has no finite position), 0 otherwise.
int kick_drift_pack(ParticleStore& p, const NeighborList& nl, double skin_m, double dt, GrainKinematics* kin,
                    Block b) {
  double* __restrict x = p.x.data();
  double* __restrict y = p.y.data();
  double* __restrict z = p.z.data();
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict vz = p.vz.data();
  double* __restrict wx = p.wx.data();
  double* __restrict wy = p.wy.data();
  double* __restrict wz = p.wz.data();
  const double* __restrict fx = p.fx.data();
  const double* __restrict fy = p.fy.data();
  const double* __restrict fz = p.fz.data();
  const double* __restrict tx = p.tx.data();
  const double* __restrict ty = p.ty.data();
  const double* __restrict tz = p.tz.data();
  const double* __restrict im = p.inv_mass.data();
  const double* __restrict ii = p.inv_inertia.data();
  const double* __restrict rx = nl.ref_x.data();
  const double* __restrict ry = nl.ref_y.data();
  const double* __restrict rz = nl.ref_z.data();
  GrainKinematics* __restrict out = kin;
  const bool have_refs = nl.ref_x.size() == p.size();
  const double limit2 = 0.25 * skin_m * skin_m, h = 0.5 * dt;
  int moved = 0;
  for (std::int32_t i = b.begin; i < b.end; ++i) {
    vx[i] += h * fx[i] * im[i];
    vy[i] += h * fy[i] * im[i];
    vz[i] += h * fz[i] * im[i];
    wx[i] += h * tx[i] * ii[i];
    wy[i] += h * ty[i] * ii[i];
    wz[i] += h * tz[i] * ii[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    z[i] += dt * vz[i];
    if (have_refs) {
      const double ex = x[i] - rx[i], ey = y[i] - ry[i], ez = z[i] - rz[i];
      moved |= !(ex * ex + ey * ey + ez * ez <= limit2);  // also true for NaN
    }
    out[i] = kinematics_of(p, static_cast<std::size_t>(i), dt);
  }
  return moved;
}
}  // namespace

void Simulation::step() {
  const double dt = s_.time_step_s;
  ParticleStore& p = st_.particles;
  const auto n = static_cast<std::int32_t>(p.size());
  const double h = 0.5 * dt;

  // The top wall's drift: it depends on no grain, so the team below knows
  // before the grains move whether the wall has gone past its skin.
  TopWall& top = st_.top;
  const double g_before = top.grain_force_n;
  if (top.mode == TopWallMode::piston) {
    top.v += h * top.accel;
    top.z += dt * top.v;
    top.v_predicted = top.v + h * top.accel;
  } else if (top.mode == TopWallMode::path) {
    top.v = top.path.velocity(st_.time_s + h);
    top.z = top.path.position(st_.time_s + dt);
    top.v_predicted = top.v;
  }
  domain_.top = top;
  const bool wall_moved =
      domain_.has_top() && !(std::fabs(top.z - st_.neighbors.ref_top_z) <= 0.5 * s_.neighbors.skin_m);

  // One team for the step (force_phases): each thread kicks and drifts its
  // block of grains, checks their displacement since the last build and packs
  // the force loop's hot copy in the same pass (one sweep over memory); after a
  // barrier, the forces and the closing half kick, unless a grain has moved
  // past the skin and the list must be rebuilt first (serially, below).
  workspace_.kin.resize(p.size());
  GrainKinematics* kin = workspace_.kin.data();
  const bool have_refs = st_.neighbors.ref_x.size() == p.size();
  const bool list_holds = have_refs && !wall_moved;  // so far: the grains' drift may still break it
  int moved = 0;
  OverlapMaxima maxima;
  const ForceInputs in{dt, s_.gravity, s_.background_damping, h};
  std::visit(
      [&](const auto& k) {
        using K = std::decay_t<decltype(k)>;
        if (list_holds) size_outputs<K>(st_.neighbors, st_.forces);
#pragma omp parallel if (worth_a_team(st_.neighbors.pairs()))
        {
          const int moved_here = kick_drift_pack(p, st_.neighbors, s_.neighbors.skin_m, dt, kin, block_of(n));
          if (moved_here) {
#pragma omp atomic update
            moved |= moved_here;
          }
#pragma omp barrier
          if (list_holds && !moved)
            force_phases(k, p, st_.neighbors, st_.history, st_.forces, st_.ledger, domain_, in, kin, maxima);
        }
      },
      kernel_);
  double max_overlap = maxima.largest();
  if (list_holds && !moved) {
    domain_.top.grain_force_n = domain_.has_top() ? detail::top_wall_grain_force(st_.forces) : 0.0;
    st_.top.grain_force_n = domain_.top.grain_force_n;
    workspace_.packed = false;  // used: the next step's motion invalidates it
  } else {
    rebuild_at(st_.step + 1);  // positions of the step being taken: errors name it
    pack_kinematics(p, dt, workspace_);  // the rebuild re-sorted the grains
    // Forces, then the closing half kick of the grains (fused in the force loop).
    max_overlap = evaluate_forces(dt, h);
  }

  // The top wall's closing half kick.
  if (top.mode == TopWallMode::piston) {
    const Piston& pp = top.piston;
    const double damping = pp.damping_n_s_m * top.v;
    if (s_.contact.energy_ledger) st_.ledger.piston_damping_work -= damping * top.v * dt;
    const double weight = pp.feels_gravity ? pp.mass_kg * s_.gravity.z : 0.0;
    top.accel = (top.grain_force_n - pp.pressure_pa * domain_.area() - damping + weight) / pp.mass_kg;
    top.v += h * top.accel;
  } else if (top.mode == TopWallMode::path && s_.contact.energy_ledger) {
    // The wall pushes the grains with -G while moving at v: work -G v dt (trapezoid in G).
    st_.ledger.external_work -= 0.5 * (g_before + top.grain_force_n) * top.v * dt;
  }
  st_.time_s += dt;
  ++st_.step;
  if (max_overlap > s_.overlap_limit * r_min_) check_overlaps(max_overlap);
}

void Simulation::run(std::int64_t steps) {
  for (std::int64_t k = 0; k < steps; ++k) step();
}

void Simulation::check_overlaps(double max_overlap) const {
  // The cheap test in the loop compares with the smallest radius; here each
  // offending contact is checked against its own smaller radius.
  const ParticleStore& p = st_.particles;
  const NeighborList& nl = st_.neighbors;
  std::vector<std::int64_t> ids;
  double worst = 0;
  for (std::size_t i = 0; i + 1 < nl.offsets.size(); ++i)
    for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q) {
      const double ratio = st_.forces.overlap[q] / std::min(p.radius[i], p.radius[nl.partner[q]]);
      if (ratio > s_.overlap_limit) {
        if (ids.size() < 16) {
          ids.push_back(p.id[i]);
          ids.push_back(p.id[nl.partner[q]]);
        }
        worst = std::max(worst, ratio);
      }
    }
  for (int w = 0; w < 2; ++w) {
    const auto& cand = w == kBottom ? nl.bottom_candidates : nl.top_candidates;
    const auto& ov = st_.forces.walls[w].overlap;
    for (std::size_t c = 0; c < ov.size(); ++c) {
      const double ratio = ov[c] / p.radius[cand[c]];
      if (ratio > s_.overlap_limit) {
        if (ids.size() < 16) ids.push_back(p.id[cand[c]]);
        worst = std::max(worst, ratio);
      }
    }
  }
  if (ids.empty()) return;
  (void)max_overlap;
  std::ostringstream problem, advice;
  problem << "overlap of " << format_value(100 * worst) << "% of a radius (limit "
          << format_value(100 * s_.overlap_limit) << "%)";
  advice << "Hertz's law holds for small overlaps only. Reduce the time step (now "
         << format_value(s_.time_step_s) << " s) or raise the expected speed it is chosen from, "
         << "or lower the kick speed or the pressure";
  throw SimulationError(problem.str(), st_.step, ids, advice.str());
}

void Simulation::check_grains(std::int64_t step) const {
  const ParticleStore& p = st_.particles;
  std::vector<std::int64_t> nan_ids, below, above;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v[] = {p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i]};
    bool finite = true;
    for (double c : v) finite = finite && std::isfinite(c);
    if (!finite) {
      nan_ids.push_back(p.id[i]);
      continue;
    }
    if (p.z[i] < domain_.bottom_z - p.radius[i]) below.push_back(p.id[i]);
    if (domain_.has_top() && p.z[i] > st_.top.z + p.radius[i]) above.push_back(p.id[i]);
  }
  if (!nan_ids.empty())
    throw SimulationError("positions or velocities are NaN or infinite", step, nan_ids,
                          "Usually the time step is too large for the contact stiffness; reduce it (now " +
                              format_value(s_.time_step_s) + " s)");
  if (!below.empty())
    throw SimulationError("grains passed through the bottom wall", step, below,
                          "Reduce the time step or the kick speed; a grain must not cross the wall in one step");
  if (!above.empty())
    throw SimulationError("grains left the column upward past the top wall", step, above,
                          "The piston moved away faster than the grains followed, or grains were launched: "
                          "check the piston mass and damping, and the kick");
}

void Simulation::set_background_damping(double rate) {
  if (!(std::isfinite(rate) && rate >= 0))
    throw ConfigError("background_damping_per_s", "a drag rate >= 0 [1/s]", format_value(rate));
  s_.background_damping = rate;
}

void Simulation::set_time_step(double dt) {
  if (!(std::isfinite(dt) && dt > 0)) throw ConfigError("time_step_s", "a time step > 0 [s]", format_value(dt));
  s_.time_step_s = dt;
}

void Simulation::set_top_wall(const TopWall& top) {
  Domain d = s_.domain;
  d.top = top;
  d.validate();
  st_.top = top;
  domain_.top = top;
  s_.domain.top = top;
  rebuild();  // wall candidates depend on the wall
}

void Simulation::set_piston(const Piston& piston) {
  if (st_.top.mode != TopWallMode::piston)
    throw ConfigError("top_wall.mode", "a piston top wall to set piston parameters on", "another mode");
  TopWall top = st_.top;
  top.piston = piston;
  Domain d = s_.domain;
  d.top = top;
  d.validate();
  st_.top.piston = piston;
  domain_.top.piston = piston;
  s_.domain.top.piston = piston;
}

void Simulation::set_contact_model(const ContactModel& model) {
  const bool ledger_was_on = s_.contact.energy_ledger;
  kernel_ = select_kernel(model);
  s_.contact = model;
  fill_pair_constants(kernel_, st_.particles, st_.neighbors);
  fit_memory_to_settings(ledger_was_on);
}

void Simulation::add_velocity(const std::vector<std::int32_t>& grains, Vec3 dv) {
  ParticleStore& p = st_.particles;
  double added = 0;
  for (std::int32_t i : grains) {
    const Vec3 v0 = p.velocity(i), v1 = v0 + dv;
    added += 0.5 * p.mass[i] * (norm2(v1) - norm2(v0));
    p.set_velocity(i, v1);
  }
  st_.ledger.external_work += added;
}

}  // namespace regoseis::dem
