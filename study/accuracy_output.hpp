// What the accuracy study writes: a table for the terminal, CSV (one row per
// run, for tools/plot_accuracy.py), JSON and an HDF5 file with the study's text
// and provenance. Files are written atomically.
#pragma once

#include <string>
#include <vector>

#include "study/accuracy_study.hpp"

namespace regoseis::study {

inline constexpr const char* kAccuracyLayout = "regoseis-accuracy-study";
inline constexpr int kAccuracyLayoutVersion = 1;

struct StudyProvenance {
  std::string version, git_commit, date;
  int threads = 1;
  double wall_time_s = 0;
  std::string line() const;  // one line for headers and comments
};

/// Aligned text: per case, per knob, the settings with wave speed, deviation,
/// energy-budget error and wall time; then what the defaults buy.
std::string accuracy_table_text(const AccuracyStudy& s, const std::vector<AccuracyRow>& rows,
                                const StudyProvenance& prov);
/// CSV with a header row; provenance in leading '#' lines.
std::string accuracy_csv(const AccuracyStudy& s, const std::vector<AccuracyRow>& rows, const StudyProvenance& prov);
std::string accuracy_json(const AccuracyStudy& s, const std::vector<AccuracyRow>& rows, const StudyProvenance& prov);

void write_accuracy_h5(const std::string& path, const AccuracyStudy& s, const std::vector<AccuracyRow>& rows,
                       const StudyProvenance& prov, bool overwrite);

}  // namespace regoseis::study
