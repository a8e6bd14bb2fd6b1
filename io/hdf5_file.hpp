// Thin, checked access to the HDF5 files regoseis writes (runs, packings,
// calibrations, checkpoints). Files carry a layout name and version that readers
// check; HDF5's own errors become IoError naming the file, never a library trace.
// Writing goes through HDF5's C interface, whose objects are closed once and
// quietly: the C++ wrappers print to stderr when a close fails (a full disk).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"

namespace H5 {
class H5File;
class Group;
}  // namespace H5

namespace regoseis::io {

namespace detail {
struct H5Handle;  // an open HDF5 object of the writer, closed once (hdf5_file.cpp)
}  // namespace detail

/// Which kind of file and which version of its layout (docs/file_formats.md).
struct Layout {
  std::string name;  // "regoseis-run", "regoseis-calibration", ...
  int version = 1;
};

class H5Group {
 public:
  H5Group(std::shared_ptr<detail::H5Handle> g, std::string file, std::string path);
  H5Group group(const std::string& name);  // creates

  void write(const std::string& name, const std::vector<double>& values);
  void write(const std::string& name, const std::vector<std::int64_t>& values);
  /// Row-major matrix (rows x cols).
  void write_matrix(const std::string& name, std::size_t rows, std::size_t cols,
                    const std::vector<double>& values);
  void write_text(const std::string& name, const std::string& text);  // long strings as datasets
  void attribute(const std::string& name, double v);
  void attribute(const std::string& name, std::int64_t v);
  void attribute(const std::string& name, const std::string& v);
  void attribute(const std::string& name, const char* v) { attribute(name, std::string(v)); }

  const std::string& path() const { return path_; }

 private:
  std::shared_ptr<detail::H5Handle> g_;
  std::string file_, path_;
};

/// How an output is put together before it is renamed into place.
enum class H5Storage {
  /// In memory (HDF5's core driver), then written with plain write() calls at
  /// commit(): HDF5 itself never meets a full disk, and the system's reason
  /// reaches the IoError. The default: runs, packings, checkpoints, cases and
  /// calibrations are of the size of the state they are made from.
  in_memory,
  /// Straight to the temporary file as it is written (snapshots, whose frames
  /// may add up to more than memory).
  streaming,
};

/// The "provenance" group every result file carries: the build's version and
/// commit, the date and the thread count; callers add what is theirs.
H5Group write_provenance(H5Group parent, const std::string& version, const std::string& git_commit,
                         const std::string& date, int threads);

/// An HDF5 file written atomically (temporary name, then rename on commit()).
class H5Output {
 public:
  H5Output(const std::string& path, const Layout& layout, bool overwrite, H5Storage storage = H5Storage::in_memory);
  ~H5Output();
  H5Group root();
  /// Closes the file and renames it into place. A write that fails (a full
  /// disk, a file-size limit) is an IoError naming the file, the system's
  /// reason and what to do; the temporary file is removed and the old target,
  /// if any, is left as it was.
  void commit();

 private:
  AtomicFile atomic_;
  std::shared_ptr<detail::H5Handle> file_;
};

class H5InGroup {
 public:
  H5InGroup(std::shared_ptr<H5::Group> g, std::string file, std::string path);
  bool has(const std::string& name) const;
  std::vector<std::string> children() const;
  H5InGroup group(const std::string& name) const;
  std::vector<double> doubles(const std::string& name) const;
  std::vector<std::int64_t> integers(const std::string& name) const;
  /// Row-major matrix with its shape.
  std::vector<double> matrix(const std::string& name, std::size_t& rows, std::size_t& cols) const;
  std::string text(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  double attribute_double(const std::string& name) const;
  std::int64_t attribute_int(const std::string& name) const;
  std::string attribute_string(const std::string& name) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  std::shared_ptr<H5::Group> g_;
  std::string file_, path_;
};

/// Opens a regoseis HDF5 file and checks its layout name and version.
class H5Input {
 public:
  H5Input(const std::string& path, const Layout& expected);
  ~H5Input();
  H5InGroup root() const;
  int layout_version() const { return version_; }

 private:
  std::unique_ptr<H5::H5File> file_;
  std::string path_;
  int version_ = 0;
};

}  // namespace regoseis::io
