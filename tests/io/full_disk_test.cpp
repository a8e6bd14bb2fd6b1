// Outputs that cannot be written: a disk that fills up mid-write (simulated in a
// forked child with RLIMIT_FSIZE, so that write() fails with EFBIG as it fails
// with ENOSPC on a full disk) and a read-only output folder (a child that runs
// as nobody when the tests run as root, since root ignores permissions). The
// write must fail with an IoError naming the file or folder and saying what to
// do, print nothing of HDF5's own (no error stack on stderr), leave the old file
// at the target intact and no temporary file behind.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "common/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::io {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& tag)
      : dir(fs::temp_directory_path() / ("regoseis_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir, ec);
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// What a write in a child process did.
struct ChildResult {
  enum Outcome { io_error, other_error, no_error, crashed } outcome = crashed;
  std::string message;  // the IoError's what()
  std::string stderr_text;
};

/// Runs `write` in a forked child after `setup` (a resource limit, another user),
/// with its stderr in a file; reports how it ended and what it printed.
ChildResult in_child(const fs::path& scratch, const std::function<void()>& setup,
                     const std::function<void()>& write) {
  const fs::path err = scratch.parent_path() / (scratch.filename().string() + ".stderr");
  const fs::path msg = scratch.parent_path() / (scratch.filename().string() + ".message");
  fs::remove(err);
  fs::remove(msg);
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) return {};
  if (child == 0) {
    // The message file is opened before the limit: a limit on file size does
    // not stop a write below it.
    std::FILE* m = std::fopen(msg.c_str(), "w");
    if (!m || !std::freopen(err.c_str(), "w", stderr)) ::_exit(10);
    setup();
    int code = 2;
    try {
      write();
    } catch (const IoError& e) {
      std::fputs(e.what(), m);
      code = 0;
    } catch (const std::exception& e) {
      std::fputs(e.what(), m);
      code = 1;
    }
    std::fclose(m);
    // A normal exit, as regoseis exits after an IoError: HDF5's own clean-up
    // at exit must not print or crash either.
    std::exit(code);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ChildResult r;
  if (WIFEXITED(status) && WEXITSTATUS(status) <= 2) r.outcome = static_cast<ChildResult::Outcome>(WEXITSTATUS(status));
  r.message = slurp(msg);
  if (r.outcome == ChildResult::crashed)
    r.message += WIFSIGNALED(status) ? "\n(the child was killed by signal " + std::to_string(WTERMSIG(status)) + ")"
                                     : "\n(the child exited with status " + std::to_string(WEXITSTATUS(status)) + ")";
  r.stderr_text = slurp(err);
  fs::remove(err);
  fs::remove(msg);
  return r;
}

/// A file-size limit far below what the writes need, and SIGXFSZ ignored so
/// that write() fails with EFBIG instead of killing the process.
void small_disk() {
  const rlimit lim{64 * 1024, 64 * 1024};
  ::setrlimit(RLIMIT_FSIZE, &lim);
  std::signal(SIGXFSZ, SIG_IGN);
}

std::vector<fs::path> temporaries(const fs::path& dir) {
  std::vector<fs::path> t;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) t.push_back(e.path());
  return t;
}

void write_h5(const std::string& path, double value, std::size_t n) {
  H5Output out(path, Layout{"regoseis-run", 1}, /*overwrite=*/true);
  H5Group root = out.root();
  root.attribute("value", value);
  root.write("small", std::vector<double>(16, value));
  root.group("wave").write("slice_energy_j", std::vector<double>(n, value));
  root.write_text("scene_text", std::string(200, 'x'));
  out.commit();
}

/// The value a complete file holds (every value of it, checked).
double value_of(const std::string& path, std::size_t n = 16) {
  H5Input in(path, Layout{"regoseis-run", 1});
  const H5InGroup root = in.root();
  const std::vector<double> v = root.group("wave").doubles("slice_energy_j");
  EXPECT_EQ(v.size(), n);
  for (double x : v) EXPECT_EQ(x, root.attribute_double("value"));
  return root.attribute_double("value");
}

TEST(FullDisk, HdfFileWriteFailsCleanlyAndKeepsTheOldFile) {
  Scratch s("fulldisk_h5");
  const std::string path = (s.dir / "run.h5").string();
  write_h5(path, 1.0, 16);  // the old file, small
  // The new one: 8 MB of data, far beyond the 64 KiB this child may write.
  const ChildResult r = in_child(s.dir, small_disk, [&] { write_h5(path, 2.0, 1 << 20); });
  ASSERT_EQ(r.outcome, ChildResult::io_error) << r.message << "\nstderr:\n" << r.stderr_text;
  EXPECT_NE(r.message.find(path), std::string::npos) << "names the file: " << r.message;
  EXPECT_NE(r.message.find("File too large"), std::string::npos) << "says why: " << r.message;
  EXPECT_NE(r.message.find("disk"), std::string::npos) << "says what to do: " << r.message;
  EXPECT_EQ(r.stderr_text, "") << "nothing of HDF5's own on stderr";
  EXPECT_EQ(value_of(path), 1.0) << "the old file is intact";
  EXPECT_TRUE(temporaries(s.dir).empty()) << "no temporary left: " << temporaries(s.dir).front();
}

TEST(FullDisk, HdfFileAtLimitsAroundItsSizeIsWholeOrAbsentWithoutATrace) {
  // Limits from below the file's first blocks to above its size (about 14 kB):
  // each write either fails cleanly or leaves the whole new file, and the
  // process exits normally (HDF5 1.10 crashed at exit after a failed close).
  Scratch s("fulldisk_close");
  const std::string path = (s.dir / "cal.h5").string();
  write_h5(path, 1.0, 16);
  int failed = 0, written = 0;
  for (const rlim_t limit : {rlim_t{512}, rlim_t{4096}, rlim_t{8192}, rlim_t{9000}, rlim_t{12000}, rlim_t{65536}}) {
    const ChildResult r = in_child(
        s.dir,
        [limit] {
          const rlimit lim{limit, limit};
          ::setrlimit(RLIMIT_FSIZE, &lim);
          std::signal(SIGXFSZ, SIG_IGN);
        },
        [&] { write_h5(path, 2.0, 1000); });
    ASSERT_NE(r.outcome, ChildResult::crashed) << "limit " << limit << "\nstderr:\n" << r.stderr_text;
    ASSERT_NE(r.outcome, ChildResult::other_error) << r.message;
    if (r.outcome == ChildResult::io_error) {
      ++failed;
      EXPECT_NE(r.message.find(path), std::string::npos) << r.message;
      EXPECT_EQ(value_of(path), 1.0) << "the old file is intact (limit " << limit << ")";
    } else {
      ++written;
      EXPECT_EQ(value_of(path, 1000), 2.0) << "a write that succeeded is complete";
      write_h5(path, 1.0, 16);
    }
    EXPECT_EQ(r.stderr_text, "") << "limit " << limit;
    EXPECT_TRUE(temporaries(s.dir).empty()) << "limit " << limit;
  }
  EXPECT_GE(failed, 3);
  EXPECT_GE(written, 1);
}

TEST(FullDisk, TableWriteFailsCleanlyAndKeepsTheOldFile) {
  Scratch s("fulldisk_csv");
  for (const char* name : {"table.csv", "table.json"}) {
    const std::string path = (s.dir / name).string();
    write_text_atomically(path, "old\n", false);
    std::string big;
    for (int k = 0; k < 20000; ++k) big += "1.0,2.0,3.0,4.0,5.0\n";  // 400 kB
    const ChildResult r = in_child(s.dir, small_disk, [&] { write_text_atomically(path, big, true); });
    ASSERT_EQ(r.outcome, ChildResult::io_error) << r.message;
    EXPECT_NE(r.message.find(path), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("File too large"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("disk"), std::string::npos) << "says what to do: " << r.message;
    EXPECT_EQ(r.stderr_text, "");
    EXPECT_EQ(slurp(path), "old\n") << "the old file is intact";
    EXPECT_TRUE(temporaries(s.dir).empty());
  }
}

/// As root, the child becomes nobody, for whom mode 0555 means read-only.
void unprivileged() {
  if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(11);
}

TEST(ReadOnlyFolder, WritesAreRefusedNamingTheFolderAndWhatToDo) {
  Scratch s("readonly");
  const fs::path ro = s.dir / "out";
  fs::create_directories(ro);
  write_text_atomically((ro / "old.csv").string(), "old\n", false);
  write_h5((ro / "old.h5").string(), 1.0, 16);
  ASSERT_EQ(::chmod(ro.c_str(), 0555), 0);
  // The scratch folder itself must be reachable by nobody.
  ASSERT_EQ(::chmod(s.dir.c_str(), 0755), 0);
  struct Write {
    std::string target;
    std::function<void()> run;
  };
  const std::vector<Write> writes = {
      {(ro / "run.h5").string(), [&] { write_h5((ro / "run.h5").string(), 2.0, 16); }},
      {(ro / "old.h5").string(), [&] { write_h5((ro / "old.h5").string(), 2.0, 16); }},
      {(ro / "table.csv").string(), [&] { write_text_atomically((ro / "table.csv").string(), "new\n", false); }},
      {(ro / "old.csv").string(), [&] { write_text_atomically((ro / "old.csv").string(), "new\n", true); }},
  };
  for (const Write& w : writes) {
    const ChildResult r = in_child(s.dir, unprivileged, w.run);
    ASSERT_EQ(r.outcome, ChildResult::io_error) << w.target << ": " << r.message << r.stderr_text;
    EXPECT_NE(r.message.find(w.target), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("the folder " + ro.string() + " is not writable"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("choose a folder you can write to"), std::string::npos) << r.message;
    EXPECT_EQ(r.stderr_text, "");
  }
  EXPECT_EQ(slurp(ro / "old.csv"), "old\n");
  EXPECT_EQ(value_of((ro / "old.h5").string()), 1.0);
  EXPECT_FALSE(fs::exists(ro / "run.h5"));
  EXPECT_TRUE(temporaries(ro).empty());
}

TEST(ReadOnlyFolder, SimulateRefusesTheRunBeforeSimulatingWithExitStatus3) {
  Scratch s("readonly_cli");
  const fs::path ro = s.dir / "out";
  fs::create_directories(ro);
  ASSERT_EQ(::chmod(ro.c_str(), 0555), 0);
  ASSERT_EQ(::chmod(s.dir.c_str(), 0755), 0);
  const std::string scene = std::string(REGOSEIS_SOURCE_DIR) + "/scenarios/column/hcp_small.toml";
  const fs::path err = s.dir / "stderr.txt";
  std::fflush(nullptr);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (!std::freopen(err.c_str(), "w", stderr) || !std::freopen("/dev/null", "w", stdout)) ::_exit(10);
    ::chmod(err.c_str(), 0666);
    unprivileged();
    const std::string out = (ro / "run.h5").string();
    ::execl(REGOSEIS_BINARY, REGOSEIS_BINARY, "simulate", scene.c_str(), "--out", out.c_str(), "--no-cache",
            static_cast<char*>(nullptr));
    ::_exit(12);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const std::string text = slurp(err);
  EXPECT_EQ(WEXITSTATUS(status), 3) << text;
  EXPECT_NE(text.find("the folder " + ro.string() + " is not writable"), std::string::npos) << text;
  EXPECT_NE(text.find("choose a folder you can write to"), std::string::npos) << text;
}

}  // namespace
}  // namespace regoseis::io
