// HDF5 outputs are never seen half-written, and damaged or foreign inputs are
// clear errors: a writer killed at random moments leaves the old file intact or
// the new one complete; a truncated file, a file that is not HDF5, another
// layout or another layout version are IoErrors naming the file.
#include "io/hdf5_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "common/errors.hpp"

namespace regoseis::io {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("regoseis_h5_" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
};

constexpr std::size_t kValues = 1 << 21;  // 16 MB: long enough to be killed mid-write

/// One generation of the file: every value equals the generation number.
void write_generation(const std::string& path, int generation) {
  H5Output out(path, Layout{"regoseis-test", 1}, true);
  H5Group root = out.root();
  root.attribute("generation", static_cast<std::int64_t>(generation));
  root.write("values", std::vector<double>(kValues, static_cast<double>(generation)));
  H5Group more = root.group("more");
  more.write("values", std::vector<double>(kValues / 4, static_cast<double>(generation)));
  out.commit();
}

/// The generation a complete file holds; fails the test on a partial one.
int complete_generation(const std::string& path) {
  H5Input in(path, Layout{"regoseis-test", 1});
  const H5InGroup root = in.root();
  const int g = static_cast<int>(root.attribute_int("generation"));
  const std::vector<double> v = root.doubles("values"), w = root.group("more").doubles("values");
  EXPECT_EQ(v.size(), kValues);
  EXPECT_EQ(w.size(), kValues / 4);
  for (double x : v)
    if (x != g) {
      ADD_FAILURE() << "a value of another generation in a file of generation " << g;
      break;
    }
  return g;
}

TEST(Hdf5File, WriterKilledAtRandomMomentsLeavesTheOldFileOrACompleteNewOne) {
  Scratch s;
  const std::string path = (s.dir / "out.h5").string();
  write_generation(path, 0);
  // How long one writer takes here, from fork to exit: the kills fall inside it.
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t timed = ::fork();
  ASSERT_GE(timed, 0);
  if (timed == 0) {
    write_generation(path, 0);
    ::_exit(0);
  }
  ::waitpid(timed, nullptr, 0);
  const auto write_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0);
  std::mt19937 rng(7);
  int newest = 0, killed_mid_write = 0;
  for (int attempt = 1; attempt <= 16; ++attempt) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      write_generation(path, attempt);
      ::_exit(0);
    }
    const int upto = static_cast<int>(0.9 * static_cast<double>(write_us.count()));
    std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(0, upto)(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    const bool finished = WIFEXITED(status);
    killed_mid_write += !finished;
    const int g = complete_generation(path);
    // Either the new file is in place whole, or the previous one is untouched.
    if (finished) EXPECT_EQ(g, attempt);
    else EXPECT_TRUE(g == attempt || g == newest) << "generation " << g << " after killing writer " << attempt;
    newest = g;
  }
  EXPECT_GE(killed_mid_write, 8) << "the test must actually interrupt writers (one write takes "
                                  << write_us.count() << " us)";
}

TEST(Hdf5File, TruncatedFileIsAnIoErrorNamingIt) {
  Scratch s;
  const std::string path = (s.dir / "cut.h5").string();
  write_generation(path, 1);
  fs::resize_file(path, fs::file_size(path) / 2);
  try {
    H5Input in(path, Layout{"regoseis-test", 1});
    (void)in.root().doubles("values");
    FAIL() << "a truncated file was read";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Hdf5File, TextFileIsAnIoErrorNotALibraryTrace) {
  Scratch s;
  const std::string path = (s.dir / "text.h5").string();
  std::ofstream(path) << "this is not HDF5\n";
  try {
    H5Input in(path, Layout{"regoseis-test", 1});
    FAIL() << "a text file was opened as HDF5";
  } catch (const IoError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_EQ(m.find("H5F"), std::string::npos) << "no HDF5 internals in the message: " << m;
  }
}

TEST(Hdf5File, OtherLayoutOrLayoutVersionIsRefusedWithWhatToDo) {
  Scratch s;
  const std::string path = (s.dir / "v1.h5").string();
  write_generation(path, 1);
  EXPECT_THROW(H5Input(path, Layout{"regoseis-test", 2}), IoError) << "a newer reader refuses an older layout";
  EXPECT_THROW(H5Input(path, Layout{"regoseis-calibration", 1}), IoError) << "another kind of file";
}

}  // namespace
}  // namespace regoseis::io
