// Finished cases on disk, one small HDF5 file each, written atomically the moment
// a case ends: a killed sweep loses only the cases in progress, `--resume` runs
// only what is missing, `--refit` fits from these alone.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calibrate/case_result.hpp"

namespace regoseis::calibrate {

inline constexpr const char* kCaseLayout = "regoseis-case";
inline constexpr int kCaseLayoutVersion = 1;

/// A stored case: its result and the series Figure 3 needs.
struct StoredCase {
  std::string id;
  CaseResult result;
  std::vector<double> time_s;                      // after the kick
  std::vector<double> container_vertical_stress_pa;  // sigma_zz of the container
};

class CaseStore {
 public:
  explicit CaseStore(std::string dir);  // creates the folder; IoError if it cannot
  const std::string& dir() const { return dir_; }
  std::string path_for(const std::string& id) const;
  bool has(const std::string& id) const;  // a complete, readable file exists
  void put(const StoredCase& c) const;
  StoredCase get(const std::string& id) const;  // IoError when missing or damaged

 private:
  std::string dir_;
};

}  // namespace regoseis::calibrate
