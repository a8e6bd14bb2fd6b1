// Reading and writing the /laws group of a calibration HDF5 file: the part of a
// calibration that mission/ loads (layout in docs/file_formats.md).
#pragma once

#include <string>

#include "calibrate/laws/laws.hpp"

namespace regoseis::io {
class H5Group;
}

namespace regoseis::laws {

/// Layout name and version of calibration files.
inline constexpr const char* kCalibrationLayout = "regoseis-calibration";
inline constexpr int kCalibrationLayoutVersion = 2;

/// Writes `c` under group `laws` of an open calibration file.
void write_laws(io::H5Group& root, const Calibration& c);

/// Reads the laws of a calibration file; IoError if missing, damaged or of
/// another layout version.
Calibration read_calibration(const std::string& path);

}  // namespace regoseis::laws
