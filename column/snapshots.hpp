// Snapshots of the grains during a wave run: positions, radii, velocities and
// ids to HDF5 on the scene's snapshot clock, with an XDMF index so that ParaView
// opens them as a time series (the study's Figure 1: grains coloured by vertical
// speed). Both files are written under temporary names and renamed at the end.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dem_core/particles.hpp"

namespace regoseis::io {
class H5Output;
}

namespace regoseis::column {

class SnapshotWriter {
 public:
  /// `h5_path` holds the data; the XDMF index goes beside it (.xdmf).
  SnapshotWriter(std::string h5_path, bool overwrite);
  ~SnapshotWriter();
  void write(double time_s, const dem::ParticleStore& p);
  /// Commits the HDF5 file, then writes the XDMF index.
  void finish();
  std::size_t frames() const { return times_.size(); }
  static std::string xdmf_path_for(const std::string& h5_path);

 private:
  std::string path_;
  bool overwrite_;
  std::unique_ptr<io::H5Output> out_;
  std::vector<double> times_;
  std::vector<std::size_t> counts_;
};

}  // namespace regoseis::column
