// From the fits to the laws mission/ applies: one PackingLaws per packing, the
// failed laws left out and named.
#include <cmath>

#include "calibrate/fits.hpp"
#include "common/errors.hpp"

namespace regoseis::calibrate {

namespace {

laws::FitQuality quality_of(const LinearFit& f) {
  laws::FitQuality q;
  q.r2 = f.r2;
  q.reduced_chi2 = f.reduced_chi2();
  q.points = f.points;
  return q;
}

/// A law in logs of the kick speed and the overburden, valid over the ranges
/// of the cases it was fitted to.
template <class Law>
Law log_law(const LinearFit& f, const laws::Interval& kick_speed_m_s, const laws::Interval& pressure_pa) {
  Law law;
  for (std::size_t k = 0; k < 3; ++k) law.coefficients[k] = f.coefficients[k];
  // A NaN covariance (no scatter to judge by) stays NaN: zero would claim an exact law.
  for (std::size_t k = 0; k < 9; ++k) law.covariance[k] = f.covariance[k];
  law.kick_speed_m_s = kick_speed_m_s;
  law.pressure_pa = pressure_pa;
  law.quality = quality_of(f);
  return law;
}

bool usable(const LinearFit& f) { return f.solved && f.coefficients.size() == 3; }

}  // namespace

laws::Calibration calibration_from_fits(const FitReport& fits, const std::vector<CaseResult>& cases,
                                        const std::string& source, const std::string& provenance) {
  laws::Calibration cal;
  cal.source = source;
  cal.provenance = provenance;
  cal.round_law = false;
  for (const PackingFits& pf : fits.packings) {
    for (int i : pf.case_index)
      if (i < 0 || static_cast<std::size_t>(i) >= cases.size() ||
          cases[static_cast<std::size_t>(i)].packing != pf.packing)
        throw ConfigError("calibrate.cases", "the cases the fits were made from",
                          std::to_string(cases.size()) + " cases that do not match packing " + pf.packing +
                              "'s case index " + std::to_string(i));
    laws::PackingLaws pl;
    pl.packing = pf.packing;
    for (const auto& [law, why] : pf.failed_laws) pl.failed_laws.push_back(law + ": " + why);
    if (!usable(pf.attenuation_law) || pf.failed_laws.count("attenuation")) {
      const auto it = pf.failed_laws.find("attenuation");
      cal.notes.push_back("packing " + pf.packing + " left out: its attenuation law failed (" +
                          (it != pf.failed_laws.end() ? it->second : std::string("not fitted")) + ")");
      continue;
    }
    pl.attenuation =
        log_law<laws::AttenuationLaw>(pf.attenuation_law, pf.attenuation_kick_speed_m_s, pf.attenuation_pressure_pa);
    if (usable(pf.peak_attenuation_law))
      pl.peak_attenuation = log_law<laws::AttenuationLaw>(pf.peak_attenuation_law, pf.peak_attenuation_kick_speed_m_s,
                                                          pf.peak_attenuation_pressure_pa);
    if (usable(pf.quality_factor_law) && !pf.failed_laws.count("quality_factor")) {
      pl.quality_factor = log_law<laws::QualityFactorLaw>(pf.quality_factor_law, pf.quality_factor_kick_speed_m_s,
                                                          pf.quality_factor_pressure_pa);
      std::vector<laws::Estimate> lengths;
      for (const auto& [label, l] : pf.pulse_length_by_kick) lengths.push_back(l);
      pl.quality_factor->column_pulse_length_m = weighted_mean(lengths);
    }
    const SquaredSpeedFit& best = pf.squared_speed.empty()
                                      ? SquaredSpeedFit{}
                                      : pf.squared_speed[static_cast<std::size_t>(pf.best_power_index)];
    if (best.fit.solved && !pf.failed_laws.count("wave_speed")) {
      laws::WaveSpeedLaw w;
      w.power = best.power;
      w.intercept_m2_s2 = {best.fit.coefficients[0], best.fit.uncertainty(0)};
      w.slope = {best.fit.coefficients[1], best.fit.uncertainty(1)};
      // dP = r0 v^r1 with r0 = exp(beta0); no rise law: no rise (r0 = 0).
      const LinearFit& rl = pf.pressure_rise_law;
      w.rise_coefficient_pa = rl.solved ? std::exp(rl.coefficients[0]) : 0.0;
      w.rise_exponent = rl.solved ? rl.coefficients[1] : 1.0;
      w.pressure_pa = pf.wave_speed_pressure_pa;
      w.kick_speed_m_s = pf.wave_speed_kick_speed_m_s;
      // The reader refuses such a law (calibrate/laws/laws_group.cpp): never
      // write one that mission cannot read; name it failed instead.
      if (const std::string why = w.imaginary_speed_in_range(); !why.empty()) {
        pl.failed_laws.push_back("wave_speed: " + why);
      } else {
        pl.wave_speed = w;
        pl.wave_speed_quality = quality_of(best.fit);
      }
    }
    pl.bulk_modulus_pa = pf.bulk_modulus_pa;
    pl.vp_floor_m_s = pf.vp_floor_m_s;
    pl.bulk_density_kg_m3 = pf.bulk_density_kg_m3;
    cal.packings.push_back(pl);
  }
  if (cal.packings.empty())
    throw ConfigError("sweep.packings", "at least one packing with a fitted attenuation law (three gated cases)",
                      cal.notes.empty() ? std::string("no packing") : cal.notes.front());
  return cal;
}

}  // namespace regoseis::calibrate
