// The /fits group of a calibration HDF5 file: every fit behind the laws, with
// its coefficients, covariance and goodness of fit, so that `regoseis calibrate
// --report` and tools/plot_calibration.py need no refit (docs/file_formats.md,
// section "Calibration file: /fits").
#pragma once

#include "calibrate/fits.hpp"

namespace regoseis::io {
class H5Group;
class H5InGroup;
}  // namespace regoseis::io

namespace regoseis::calibrate {

/// Writes `fits` as group `fits` under `root` (an open calibration file's root).
/// ConfigError for a packing or kick label that cannot be a group name
/// (empty, ".", or holding '/').
void write_fits(io::H5Group& root, const FitReport& fits);

/// Reads the group `fits` under `root`: IoError naming the file and dataset if
/// it is missing or of the wrong shape.
FitReport read_fits(const io::H5InGroup& root);

}  // namespace regoseis::calibrate
