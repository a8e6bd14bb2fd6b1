// Output files appear whole or not at all: written under a temporary name in the
// target's folder, flushed to disk, then renamed over the target.
#pragma once

#include <string>

namespace regoseis::io {

class AtomicFile {
 public:
  /// Prepares to write `path`. Throws IoError when the folder is missing or not
  /// writable, or when `path` exists and `overwrite` is false.
  AtomicFile(std::string path, bool overwrite);
  ~AtomicFile();  // removes the temporary file unless commit() ran
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Where to write the contents.
  const std::string& temp_path() const { return temp_; }
  const std::string& path() const { return path_; }

  /// fsync the temporary file, rename it into place, fsync the folder.
  void commit();

 private:
  std::string path_, temp_;
  bool committed_ = false;
};

/// Writes `text` to `path` atomically.
void write_text_atomically(const std::string& path, const std::string& text, bool overwrite);

/// Reads a whole file; IoError when it cannot.
std::string read_text(const std::string& path);

}  // namespace regoseis::io
