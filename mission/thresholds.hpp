// Where the shaking stops mattering: the distance at which the ground speed falls
// below a physical threshold (escape speed, a one-grain hop, a user's figure),
// whether the wave still exceeds them at the body's far side, and the verdict.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mission/propagation.hpp"

namespace regoseis::mission {

struct Threshold {
  enum class Kind { EscapeSpeed, GrainHop, Acceleration, BoulderLift, BoulderSlide, Displacement, User };
  Kind kind = Kind::User;
  double speed_m_s = 0;  // [m/s] > 0
  std::string label;     // "the escape speed", "the one-grain hop speed (25 mm grains)", "1 mm/s"
  double size_m = 0;     // the grain, boulder or displacement it is about [m]; 0 for none
  std::string why;       // the criterion in words, with its figures
};

/// "escape_speed", "grain_hop", "acceleration", "boulder_lift", "boulder_slide",
/// "displacement", "user": the JSON key of a kind and the scenario's name for it.
const char* threshold_kind_name(Threshold::Kind k);

/// The peak acceleration of a Gaussian velocity pulse of peak v whose energy
/// flux lasts tau (full width at half maximum) is k v / tau, k = 2 sqrt(ln 2)
/// e^(-1/2) (docs/method.md eq. 17).
inline constexpr double kPeakAccelerationFactor = 1.0099397951045468;

/// What the thresholds of a scenario are made from (mission/scenario.cpp).
/// Which thresholds a scenario asks for (its [thresholds] table).
struct ThresholdSpec {
  bool escape_speed = true;                  // the body's escape speed
  std::optional<double> grain_diameter_m;    // one-grain hop sqrt(2 g_eff d) [m]
  bool acceleration = true;                  // peak ground acceleration against g_eff
  std::vector<double> boulder_sizes_m;       // boulders lifted or slid by their own size [m] > 0
  double friction_coefficient = 0.6;         // boulder on regolith [-]
  std::optional<double> displacement_m;      // a slide one would see [m] > 0
  std::vector<double> user_speeds_m_s;       // [m/s] > 0
};

/// The site the thresholds are set for: the body, the spin and the source.
struct ThresholdSite {
  double escape_speed_m_s = 0;         // the body's (no spin) [m/s]
  double effective_gravity_m_s2 = 0;   // g_eff at the site [m/s^2]
  double pulse_duration_s = 0;         // tau of the source's pulse [s]; NaN: no acceleration criteria
};

/// The thresholds, fastest first:
///  - the escape speed;
///  - a grain of diameter d hops by its own size: sqrt(2 g_eff d);
///  - the ground's peak acceleration k v / tau reaches g_eff (loose material
///    leaves the ground): v = g_eff tau / k;
///  - a boulder of size D is thrown up by its own height: the acceleration
///    exceeds g_eff and v^2 / (2 g_eff) >= D, v = max(sqrt(2 g_eff D), g_eff tau / k);
///  - it slides by its own length against friction mu: v = max(sqrt(2 mu g_eff D), mu g_eff tau / k);
///  - it slides by the stated displacement: the same with D = displacement_m;
///  - the user's speeds.
/// A non-positive g_eff (the spin outruns gravity) gives no gravity-based threshold.
std::vector<Threshold> build_thresholds(const ThresholdSpec& spec, const ThresholdSite& site);

/// The crossing of one threshold, for the central curve and both band edges.
struct ThresholdResult {
  Threshold threshold;
  std::array<Propagation::CrossingResult, 3> crossing;  // by Band (low, central, high)
  const Propagation::CrossingResult& central() const { return crossing[1]; }
};

/// Finds the crossing of `t` on all three curves (TOMS 748 root finding, see
/// Propagation::falls_below).
ThresholdResult evaluate_threshold(const Propagation& p, const Threshold& t);

/// The ground speed at the far side and which thresholds it still exceeds.
struct FarSideResult {
  double distance_m = 0;                    // [m]
  std::array<double, 3> ground_speed_m_s{};  // by Band [m/s]; 0 where it underflows
  std::array<double, 3> ln_ground_speed{};   // by Band, ln(v / 1 m/s): never underflows
  std::vector<bool> exceeds;                 // per threshold, central curve
};
FarSideResult evaluate_far_side(const Propagation& p, double distance_m,
                                const std::vector<Threshold>& thresholds);

/// "2.74 mm/s", "0.366 m/s", "4.1e-74 m/s": speeds for sentences.
std::string speed_words(double v_m_s);
/// "9.79 m": metres throughout (no km), 3 significant figures.
std::string distance_words(double r_m);
/// ln x written as "1.23e-612" even where x underflows a double.
std::string scientific_from_ln(double ln_x, int digits = 3);

/// The verdict in plain words: one clause per threshold (crossing distance,
/// "inside the source radius", or "still above at the far end"), then the
/// far side when asked for.
std::string verdict_text(const std::string& event_name, const Propagation& p,
                         const std::vector<ThresholdResult>& results,
                         const std::optional<FarSideResult>& far_side,
                         const std::vector<Threshold>& thresholds);

}  // namespace regoseis::mission
