// The machinery every quiet phase of the protocol shares: the adaptive quiet
// time step, the caller's steering (stop requests, checkpoints), the loop that
// advances a phase in quiet steps with its counters in the cursor, and the
// phase log. The phases themselves are in column/phases/.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>

#include "column/cursor.hpp"
#include "column/protocol.hpp"
#include "dem_core/simulation.hpp"

namespace regoseis::column::detail {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The mean diameter of the grains as they are [m].
double mean_grain_diameter(const dem::ParticleStore& p);
/// The grains' total mass [kg], summed in the store's order.
double total_mass(const dem::ParticleStore& p);

/// The time step in quiet phases, from the state: a fraction of the collision
/// time of the two smallest grains at the larger of the fastest relative speed
/// of listed pairs and wall contacts, and the speed whose collision would reach
/// the largest overlap present (timestep.hpp). Changes are bounded: at most
/// x1.25 up per update, any amount down.
class QuietStepper {
 public:
  QuietStepper(const ColumnScene& scene, const dem::ParticleStore& p);
  double choose(const dem::Simulation& sim, double previous) const;

 private:
  const ColumnScene& scene_;
  double r_min_ = 0, m_min_ = 0, kn_min_ = 0, floor_ = 0, ceiling_ = 0;
};

/// Polls the caller's stop request after every step, saves periodic
/// checkpoints, and on a stop saves one and throws Interrupted. The protocol
/// calls poll() only where the cursor describes the state exactly (between
/// steps, after the phase's own check).
class Steering {
 public:
  Steering(const RunControl& control, Clock::time_point start) : c_(control), start_(start), last_save_(start) {}
  void poll(const dem::Simulation& sim, ProtocolCursor& cur);
  void save(const dem::Simulation& sim, const ProtocolCursor& cur) const;
  [[noreturn]] void interrupt(std::int64_t step, Phase phase, bool saved) const;
  bool stop_requested() const { return c_.stop_requested && c_.stop_requested(); }
  bool saves() const { return c_.save_checkpoint != nullptr; }

 private:
  const RunControl& c_;
  Clock::time_point start_, last_save_;
};

/// Advances a phase in quiet steps (run), reporting progress and polling the
/// steering; `waiting` says what the running phase waits for.
struct PhaseRunner {
  dem::Simulation& sim;
  const ColumnScene& scene;
  const ProgressCallback& progress;
  Clock::time_point start;
  QuietStepper stepper;
  ProtocolCursor& cur;
  Steering& steering;
  Progress waiting{};  // what the running phase waits for (progress lines only)

  /// Advances `duration` of simulated time in quiet steps, calling `each` (with
  /// the phase time) every `check_every` steps; stops early when it returns true.
  /// The loop's counters live in the cursor, so a resumed loop goes on exactly.
  template <class Each>
  double run(Phase phase, double duration, Each&& each, int check_every = 50) {
    if (!cur.loop_active) {
      cur.loop_active = true;
      cur.loop_start_s = sim.time();
      cur.loop_dt_s = sim.settings().time_step_s;
      cur.loop_count = 0;
    }
    const double t0 = cur.loop_start_s;
    auto last_report = Clock::now();
    while (sim.time() - t0 < duration) {
      if (cur.loop_count % 20 == 0 && scene.numerics.adaptive_quiet_steps) {
        cur.loop_dt_s = stepper.choose(sim, cur.loop_dt_s);
        sim.set_time_step(std::min(cur.loop_dt_s, std::max(duration - (sim.time() - t0), 1e-12)));
      }
      sim.step();
      ++cur.loop_count;
      if (cur.loop_count % check_every == 0 && each(sim.time() - t0)) break;
      steering.poll(sim, cur);
      if (progress && Clock::now() - last_report > std::chrono::milliseconds(200)) {
        report(phase, t0, duration);
        last_report = Clock::now();
      }
    }
    cur.loop_active = false;
    waiting = Progress{};
    return sim.time() - t0;
  }

 private:
  void report(Phase phase, double t0, double duration) const;
};

/// The phases of one settling, with what they took (kept in the cursor; the
/// wall time of a resumed phase counts from the resume).
class PhaseLog {
 public:
  PhaseLog(const dem::Simulation& sim, const ColumnScene& scene, ProtocolCursor& cur, bool fresh);
  /// Ends phase `ph` and moves the cursor to `next`.
  void done(Phase ph, Phase next);

 private:
  void mark();
  const dem::Simulation& sim_;
  const ColumnScene& scene_;
  ProtocolCursor& cur_;
  Clock::time_point w_;
};

}  // namespace regoseis::column::detail
