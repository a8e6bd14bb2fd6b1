// Helpers shared by the mission tests: scratch folders, files, running the
// regoseis binary and Debian's python3, and a valid scenario to mutate.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace regoseis::test {

/// A fresh folder under the system temp dir, removed on destruction.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("regoseis-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct RunResult {
  int status = -1;  // exit status
  std::string out, err;
};

/// Runs a shell command line, capturing stdout and stderr through files.
inline RunResult run_command(const std::string& command, const ScratchDir& dir) {
  const std::string o = dir.file(".stdout"), e = dir.file(".stderr");
  const std::string line = command + " >" + o + " 2>" + e;
  const int rc = std::system(line.c_str());
  RunResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_file(o);
  r.err = read_file(e);
  std::filesystem::remove(o);
  std::filesystem::remove(e);
  return r;
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

inline std::string regoseis_binary() { return REGOSEIS_BINARY; }
inline std::string source_dir() { return REGOSEIS_SOURCE_DIR; }
/// Debian's interpreter: the one with the distribution's csv, json and h5py.
inline std::string debian_python() { return "/usr/bin/python3"; }

/// A complete, valid scenario; tests replace one line to make it bad.
inline std::string valid_scenario_text() {
  return R"(# a valid scenario for tests
name = "Test event"
calibration = "study"
packing = "rcp"

[event]
description = "test impactor"
mass_kg = 2.0
speed_m_s = 2000.0
source_radius_m = 1.0

[body]
name = "Ryugu"
mass_kg = 4.50e11
radius_m = 448.0
bulk_density_kg_m3 = 1190.0

[pressure]
model = "near_surface"
depth_m = 1.0

[distances]
values_m = [1.0, 2.0, 5.0, 10.0, 20.0]

[thresholds]
escape_speed = true
grain_diameter_m = 0.025
user_speeds_m_s = [0.001]
)";
}

}  // namespace regoseis::test
