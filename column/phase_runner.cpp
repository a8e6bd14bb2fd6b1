#include "column/phase_runner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/errors.hpp"
#include "dem_core/laws/hertz_normal.hpp"
#include "dem_core/timestep.hpp"

namespace regoseis::column::detail {

using namespace dem;

double mean_grain_diameter(const ParticleStore& p) {
  double r = 0;
  for (double ri : p.radius) r += ri;
  return 2 * r / static_cast<double>(p.size());
}

double total_mass(const ParticleStore& p) {
  double m = 0;
  for (double v : p.mass) m += v;
  return m;
}

QuietStepper::QuietStepper(const ColumnScene& scene, const ParticleStore& p) : scene_(scene) {
  r_min_ = *std::min_element(p.radius.begin(), p.radius.end());
  m_min_ = sphere_mass(r_min_, scene.material.density_kg_m3);
  kn_min_ = HertzNormal::stiffness(scene.material.effective_modulus_pa(), 0.5 * r_min_);
  floor_ = automatic_time_step(p, scene.material, 10.0, scene.numerics.time_step_fraction).time_step_s;
  ceiling_ = 10 * rayleigh_time(r_min_, scene.material);
}

double QuietStepper::choose(const Simulation& sim, double previous) const {
  // The fastest approach that can happen before the next check: relative
  // speeds of listed pairs (touching or within the skin) and of wall
  // candidates against their wall. A column falling as a block moves fast
  // but collides slowly.
  const ParticleStore& p = sim.particles();
  const NeighborList& nl = sim.neighbors();
  double v2 = 0;
  for (std::size_t q = 0; q < nl.pairs(); ++q) {
    const std::size_t i = nl.row[q], j = nl.partner[q];
    const double dx = p.vx[i] - p.vx[j], dy = p.vy[i] - p.vy[j], dz = p.vz[i] - p.vz[j];
    v2 = std::max(v2, dx * dx + dy * dy + dz * dz);
  }
  for (std::int32_t i : nl.bottom_candidates) v2 = std::max(v2, p.vz[i] * p.vz[i]);
  for (std::int32_t i : nl.top_candidates) v2 = std::max(v2, (p.vz[i] - sim.top_wall().v) * (p.vz[i] - sim.top_wall().v));
  double xi = 0;
  for (double o : sim.forces().overlap) xi = std::max(xi, o);
  for (const auto& w : sim.forces().walls)
    for (double o : w.overlap) xi = std::max(xi, o);
  const double v = std::max({std::sqrt(v2), speed_for_overlap(0.5 * m_min_, kn_min_, xi), 1e-9});
  double dt = scene_.numerics.quiet_time_step_fraction *
              hertz_collision_time(0.5 * m_min_, 0.5 * r_min_, scene_.material.effective_modulus_pa(), v);
  dt = std::clamp(dt, floor_, ceiling_);
  if (previous > 0) dt = std::min(dt, 1.25 * previous);
  return dt;
}

void Steering::poll(const Simulation& sim, ProtocolCursor& cur) {
  const bool stop = stop_requested();
  if (!stop && !(c_.save_checkpoint && seconds_since(last_save_) > c_.checkpoint_interval_s)) return;
  if (c_.save_checkpoint) {
    save(sim, cur);
    last_save_ = Clock::now();
  }
  if (stop) interrupt(sim.step_count(), cur.phase, c_.save_checkpoint != nullptr);
}

void Steering::save(const Simulation& sim, const ProtocolCursor& cur) const {
  Checkpoint ck{cur, sim.settings(), sim.state()};
  ck.cursor.wall_before_s = cur.wall_before_s + seconds_since(start_);
  c_.save_checkpoint(ck);
}

void Steering::interrupt(std::int64_t step, Phase phase, bool saved) const {
  std::string msg =
      std::string("stopped on request in phase ") + phase_name(phase) + " after step " + std::to_string(step);
  msg += saved ? "; checkpoint written" : "; nothing of this run was kept";
  if (!c_.resume_hint.empty()) msg += "; " + c_.resume_hint;
  throw Interrupted(msg);
}

void PhaseRunner::report(Phase phase, double t0, double duration) const {
  Progress p = waiting;
  p.phase = phase, p.phase_time_s = sim.time() - t0, p.phase_length_s = duration < 1e8 ? duration : 0.0;
  p.steps = sim.step_count(), p.time_step_s = sim.settings().time_step_s;
  p.wall_time_s = cur.wall_before_s + seconds_since(start);
  progress(p);
}

PhaseLog::PhaseLog(const Simulation& sim, const ColumnScene& scene, ProtocolCursor& cur, bool fresh)
    : sim_(sim), scene_(scene), cur_(cur) {
  if (fresh) mark();
  w_ = Clock::now();
}

void PhaseLog::done(Phase ph, Phase next) {
  const PackingReport r = report_packing(sim_, scene_);
  cur_.phases.push_back(PhaseStats{ph, sim_.time() - cur_.log_time_s, sim_.step_count() - cur_.log_step,
                                   seconds_since(w_), r.kinetic_energy_j, r.coordination, r.top_pressure_pa,
                                   r.bottom_pressure_pa});
  mark();
  w_ = Clock::now();
  cur_.phase = next;
  cur_.entered = false;
}

void PhaseLog::mark() {
  cur_.log_time_s = sim_.time();
  cur_.log_step = sim_.step_count();
}

}  // namespace regoseis::column::detail
