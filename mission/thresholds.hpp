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
  enum class Kind { EscapeSpeed, GrainHop, User };
  Kind kind = Kind::User;
  double speed_m_s = 0;  // [m/s] > 0
  std::string label;     // "the escape speed", "the one-grain hop speed (25 mm grains)", "1 mm/s"
};

/// The crossing of one threshold, for the central curve and both band edges.
struct ThresholdResult {
  Threshold threshold;
  std::array<Propagation::CrossingResult, 3> crossing;  // by Band (low, central, high)
  const Propagation::CrossingResult& central() const { return crossing[1]; }
};

/// Finds the crossing of `t` on all three curves (Brent's method, see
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
