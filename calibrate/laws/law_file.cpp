#include "calibrate/laws/law_file.hpp"

#include "common/errors.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::laws {

void write_laws(io::H5Group&, const Calibration&) {
  throw std::logic_error("write_laws: not implemented yet");
}

Calibration read_calibration(const std::string& path) {
  throw IoError(path, "reading calibrations is not implemented yet", "");
}

}  // namespace regoseis::laws
