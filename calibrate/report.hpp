// What `regoseis calibrate --report` prints: the fitted laws of a calibration
// per packing and kick speed, as JSON for scripts (keys fixed, every figure
// {"value", "stderr"}) or as text with units for people.
#pragma once

#include <string>
#include <vector>

#include "calibrate/case_result.hpp"
#include "calibrate/fits.hpp"
#include "calibrate/laws/laws.hpp"
#include "common/json.hpp"

namespace regoseis::calibrate {

/// The report as JSON. Keys users' scripts read (keep them): "provenance";
/// per packing ("rcp", "hcp") "bulk_modulus_pa", "vp_floor_m_s",
/// "best_pressure_power" and "kicks", keyed by the kick label as written in the
/// sweep ("0.01", "0.5"), each with "pressure_rise_pa", "attenuation_a_per_m",
/// "dissipated_fraction". Every figure is {"value": x, "stderr": s}, null where
/// unknown (a choice such as the best power has stderr null). `cases` must be
/// the vector the fits were made from (per-case rows are matched by index);
/// `calibration` supplies the laws' ranges (a packing it lacks is reported
/// without its law block).
json::Value report_json(const FitReport& fits, const laws::Calibration& calibration,
                        const std::vector<CaseResult>& cases, const std::string& provenance);

/// The same content as readable text with units, one block per packing.
std::string report_text(const FitReport& fits, const laws::Calibration& calibration,
                        const std::vector<CaseResult>& cases, const std::string& provenance);

}  // namespace regoseis::calibrate
