#include "dem_core/laws/restitution_damping.hpp"

#include <algorithm>
#include <map>
#include <mutex>

#include "common/errors.hpp"

namespace regoseis::dem {

namespace {

struct Outcome {
  double restitution;
  double duration;
};

// Integrates the dimensionless collision (header) with classical RK4. The
// s^(1/4) term is not smooth at s = 0, so the step is small (h = 2e-5 of a
// contact time ~3.2) and the first step starts from the exact small-time
// solution s = tau, s' = 1 (valid while the force ~ tau^(3/2) is negligible).
Outcome collide(double alpha) {
  const double h = 2.0e-5;
  auto accel = [alpha](double s, double v) {
    if (s <= 0) return 0.0;
    const double f = s * std::sqrt(s) + alpha * std::sqrt(std::sqrt(s)) * v;
    return f > 0 ? -f : 0.0;
  };
  double s = h, v = 1.0, t = h;
  for (int k = 0; k < 10'000'000; ++k) {
    const double k1s = v, k1v = accel(s, v);
    const double k2s = v + 0.5 * h * k1v, k2v = accel(s + 0.5 * h * k1s, v + 0.5 * h * k1v);
    const double k3s = v + 0.5 * h * k2v, k3v = accel(s + 0.5 * h * k2s, v + 0.5 * h * k2v);
    const double k4s = v + h * k3v, k4v = accel(s + h * k3s, v + h * k3v);
    const double s_new = s + h / 6 * (k1s + 2 * k2s + 2 * k3s + k4s);
    const double v_new = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (s_new <= 0) {
      // Separation inside this step: interpolate the crossing linearly.
      const double frac = s / (s - s_new);
      return {-(v + frac * (v_new - v)), t + frac * h};
    }
    if (v_new < 0 && accel(s_new, v_new) == 0.0) {
      // Clamp reached: no force until s = 0, so the exit speed is final.
      return {-v_new, t + h + s_new / -v_new};
    }
    if (v_new >= 0 && v_new < 1e-12 && accel(s_new, v_new) == 0.0) {
      return {0.0, t};  // fully absorbed (only for absurd alpha)
    }
    s = s_new;
    v = v_new;
    t += h;
  }
  return {0.0, t};
}

}  // namespace

double tsuji_restitution(double alpha) { return collide(alpha).restitution; }
double tsuji_contact_duration(double alpha) { return collide(alpha).duration; }

TsujiDamping TsujiDamping::from_restitution(double e) {
  if (!(e > 0.0 && e <= 1.0))
    throw ConfigError("restitution", "a coefficient of restitution in (0, 1] [-]", format_value(e));
  if (e == 1.0) return TsujiDamping{0.0};
  // Runs switch restitution often (settle at 0.1, waves at 0.5) and sweeps hold
  // many runs: remember each inversion (about 50 ms of RK4).
  static std::mutex mutex;
  static std::map<double, double> known;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = known.find(e); it != known.end()) return TsujiDamping{it->second};
  }
  // e(alpha) falls monotonically from 1; bracket, then bisect to 1e-10.
  double lo = 0.0, hi = 1.0;
  while (tsuji_restitution(hi) > e) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e6)
      throw ConfigError("restitution", "a restitution the Tsuji model can reach", format_value(e));
  }
  for (int it = 0; it < 60 && hi - lo > 1e-10 * std::max(1.0, hi); ++it) {
    const double mid = 0.5 * (lo + hi);
    (tsuji_restitution(mid) > e ? lo : hi) = mid;
  }
  const double alpha = 0.5 * (lo + hi);
  std::lock_guard<std::mutex> lock(mutex);
  known[e] = alpha;
  return TsujiDamping{alpha};
}

}  // namespace regoseis::dem
