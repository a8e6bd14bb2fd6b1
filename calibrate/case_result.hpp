// One finished column run as the fits see it: the case's coordinates in the
// sweep and its observables. The sweep stores these as each case ends; the fits
// read nothing else, so a calibration can be refitted without simulating.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace regoseis::calibrate {

struct CaseResult {
  // Where the case sits in the sweep.
  std::string packing;              // "rcp" or "hcp"
  double overburden_pa = 0;         // P [Pa]
  double kick_speed_m_s = 0;        // v_kick [m/s]; its text as in the sweep file is kick_label
  std::string kick_label;           // e.g. "0.01", "0.5": the JSON key of the report
  double tensile_strength_pa = 0;   // [Pa]
  std::uint64_t seed = 0;
  // Observables (column/observables.hpp).
  bool arrived = false;             // the peak reached the measuring slice in the record
  bool jammed = false;              // the column was jammed at the kick
  std::optional<bool> steady;       // it was at rest at the kick (column/protocol.hpp); unset in
                                    // cases stored before it was recorded
  double wave_speed_m_s = 0;
  double arrival_time_s = 0;
  double travel_distance_m = 0;
  double pressure_before_pa = 0;
  double pressure_rise_pa = 0;      // the wave's own pressure at arrival [Pa]
  double dissipated_fraction = 0;
  double energy_budget_error = 0;
  double kick_energy_j = 0;
  double bulk_density_kg_m3 = 0;    // grain mass / column volume at the kick
  double coordination = 0;
  std::vector<double> slice_depth_m;        // below the kick, per slice (bottom first)
  std::vector<double> slice_peak_energy_j;  // peak kinetic energy per slice (NaN where none)
  double wall_time_s = 0;
};

}  // namespace regoseis::calibrate
