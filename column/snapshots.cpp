#include "column/snapshots.hpp"

#include <filesystem>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::column {

SnapshotWriter::SnapshotWriter(std::string h5_path, bool overwrite)
    : path_(std::move(h5_path)), overwrite_(overwrite) {
  // Streamed to disk: the frames may add up to more than memory.
  out_ = std::make_unique<io::H5Output>(path_, io::Layout{"regoseis-snapshots", 1}, overwrite, io::H5Storage::streaming);
  io::AtomicFile check(xdmf_path_for(path_), overwrite);  // fail now, not after the run
}

SnapshotWriter::~SnapshotWriter() = default;

std::string SnapshotWriter::xdmf_path_for(const std::string& h5_path) {
  return (std::filesystem::path(h5_path).replace_extension(".xdmf")).string();
}

void SnapshotWriter::write(double time_s, const dem::ParticleStore& p) {
  // In id order, so that a grain keeps its row from frame to frame.
  const auto idx = p.index_of_ids();
  const std::size_t n = p.size();
  std::vector<double> pos(3 * n), vel(3 * n), rad(n);
  std::vector<std::int64_t> id(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = idx[k];
    pos[3 * k] = p.x[i], pos[3 * k + 1] = p.y[i], pos[3 * k + 2] = p.z[i];
    vel[3 * k] = p.vx[i], vel[3 * k + 1] = p.vy[i], vel[3 * k + 2] = p.vz[i];
    rad[k] = p.radius[i];
    id[k] = p.id[i];
  }
  io::H5Group g = out_->root().group("frame_" + std::to_string(times_.size()));
  g.attribute("time_s", time_s);
  g.write_matrix("position_m", n, 3, pos);
  g.write_matrix("velocity_m_s", n, 3, vel);
  g.write("radius_m", rad);
  g.write("id", id);
  std::vector<double> vz(n);
  for (std::size_t k = 0; k < n; ++k) vz[k] = vel[3 * k + 2];
  g.write("vertical_velocity_m_s", vz);
  times_.push_back(time_s);
  counts_.push_back(n);
}

void SnapshotWriter::finish() {
  out_->commit();
  const std::string file = std::filesystem::path(path_).filename().string();
  std::ostringstream x;
  x.precision(10);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"grains\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t f = 0; f < times_.size(); ++f) {
    const std::size_t n = counts_[f];
    const std::string g = file + ":/frame_" + std::to_string(f);
    x << "   <Grid Name=\"frame_" << f << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << times_[f] << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
      << "    <Geometry GeometryType=\"XYZ\">\n"
      << "     <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"" << n << " 3\">" << g
      << "/position_m</DataItem>\n    </Geometry>\n";
    for (const char* a : {"radius_m", "vertical_velocity_m_s"})
      x << "    <Attribute Name=\"" << a << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "     <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"" << n << "\">" << g << "/"
        << a << "</DataItem>\n    </Attribute>\n";
    x << "    <Attribute Name=\"velocity_m_s\" AttributeType=\"Vector\" Center=\"Node\">\n"
      << "     <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"" << n << " 3\">" << g
      << "/velocity_m_s</DataItem>\n    </Attribute>\n   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  io::write_text_atomically(xdmf_path_for(path_), x.str(), overwrite_);
}

}  // namespace regoseis::column
