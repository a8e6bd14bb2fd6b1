// What a column run measures (SPEC section 2, step 6), computed from its
// recorded series: peak arrival times per slice located between samples, the
// wave speed over a stated distance, the wave's pressure rise, the energy
// dissipated by the time the pulse reaches the bottom, peak energy against depth.
#pragma once

#include <string>
#include <vector>

#include "column/protocol.hpp"

namespace regoseis::column {

struct Observables {
  // Interpolated time of each slice's kinetic-energy peak after the kick [s],
  // bottom slice first: the direct pulse's, followed down from the top (each
  // slice's maximum after the slice above's, within three times the pulse's
  // pace: a later, larger maximum is a reflection or released energy); NaN
  // for the kicked slice (it peaks at the kick) and for slices below where the
  // pulse was lost.
  std::vector<double> slice_arrival_time_s;
  std::vector<double> slice_peak_energy_j;  // the pulse's interpolated peak values [J]
  std::vector<double> slice_depth_m;        // depth of each slice centre below the kick [m]
  int arrival_slice = 1;                    // the second slice from the bottom
  double arrival_time_s = 0;                // at that slice [s]
  double travel_distance_m = 0;             // kicked grains' mean centre to that slice's centre [m]
  double wave_speed_m_s = 0;                // travel_distance / arrival_time
  double pressure_before_pa = 0;            // container sigma_zz at the kick [Pa]
  double pressure_rise_pa = 0;              // sigma_zz(arrival) - sigma_zz(kick) [Pa]
  double bottom_arrival_time_s = 0;         // peak at the bottom slice [s]
  double dissipated_fraction = 0;           // of the kick energy, at the bottom arrival [-]
  double energy_budget_error = 0;           // largest |residual| / kick energy over the record [-]
  bool arrived = false;                     // the peak reached the measuring slice inside the record
  std::string note;                         // why an observable is missing, in words
};

/// Peak of a sampled series: the sample maximum refined by a parabola through
/// ln(value) at the three samples around it (exact for a Gaussian pulse). Returns
/// {time, value}; time is NaN when the maximum sits on the first or last sample.
std::pair<double, double> interpolated_peak(const std::vector<double>& t, const std::vector<double>& v);

/// How a slice's peak time is located: between samples (the default, above),
/// or at the largest sample (what the accuracy study compares it with).
enum class PeakLocation { interpolated, largest_sample };

Observables compute_observables(const WaveRecord& rec, PeakLocation how = PeakLocation::interpolated);

}  // namespace regoseis::column
