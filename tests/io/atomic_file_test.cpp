// Output files appear whole or not at all (io/atomic_file.hpp): no partial file,
// no temporary left behind, no silent overwrite.
#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "../mission/test_support.hpp"
#include "common/errors.hpp"

namespace regoseis::io {
namespace {

using test::ScratchDir;

std::size_t files_in(const ScratchDir& d) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(d.path())) n += e.is_regular_file();
  return n;
}

TEST(AtomicFile, WritesTheWholeTextAndLeavesNoTemporary) {
  ScratchDir dir;
  const std::string text(1 << 20, 'x');
  write_text_atomically(dir.file("out.txt"), text, false);
  EXPECT_EQ(read_text(dir.file("out.txt")), text);
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(AtomicFile, RefusesToReplaceAFileWithoutOverwriteAndKeepsIt) {
  ScratchDir dir;
  test::write_file(dir.file("out.txt"), "old");
  try {
    write_text_atomically(dir.file("out.txt"), "new", false);
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("--overwrite"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text(dir.file("out.txt")), "old");
  write_text_atomically(dir.file("out.txt"), "new", true);
  EXPECT_EQ(read_text(dir.file("out.txt")), "new");
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(AtomicFile, MissingFolderIsAnIoErrorAndNothingIsWritten) {
  ScratchDir dir;
  EXPECT_THROW(write_text_atomically(dir.file("no/such/folder/out.txt"), "x", false), IoError);
  EXPECT_EQ(files_in(dir), 0u);
}

TEST(AtomicFile, AnAbandonedWriteLeavesNeitherTargetNorTemporary) {
  ScratchDir dir;
  {
    AtomicFile f(dir.file("out.h5"), false);
    test::write_file(f.temp_path(), "half a file");
    EXPECT_TRUE(std::filesystem::exists(f.temp_path()));
    // destroyed without commit(): as if the writer failed half-way
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.h5")));
  EXPECT_EQ(files_in(dir), 0u);
}

TEST(AtomicFile, ReadingAMissingFileIsAnIoErrorNamingIt) {
  ScratchDir dir;
  try {
    (void)read_text(dir.file("absent.txt"));
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), dir.file("absent.txt"));
  }
}

}  // namespace
}  // namespace regoseis::io
