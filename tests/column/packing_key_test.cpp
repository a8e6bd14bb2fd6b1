// The packing cache's key names the code that settles a packing by content: a
// digest of every file of dem_core/ and column/ and of the compiler, computed
// by CMake at build time (cmake/write_provenance.cmake). It began with
// "<commit>-dirty", so every uncommitted tree shared one key and an edit to
// dem_core/ reused packings settled by other code.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "../support/command.hpp"
#include "column/packing_cache.hpp"
#include "column/scene.hpp"
#include "common/provenance.hpp"

namespace regoseis::column {
namespace {

namespace fs = std::filesystem;
using test::quoted;
using test::ScratchDir;

TEST(PackingKey, NamesTheDigestOfThePackingCodeNotTheCommit) {
  const std::string text = packing_key_text(study_hcp_scene(100.0, 0.5));
  EXPECT_EQ(text.rfind("code " + build_info().packing_code + "\n", 0), 0u) << text;
  EXPECT_TRUE(std::regex_match(build_info().packing_code, std::regex("[0-9a-f]{16}"))) << build_info().packing_code;
  EXPECT_EQ(text.find(build_info().git_commit), std::string::npos) << text;
}

/// The digest cmake/write_provenance.cmake computes for the tree at `root`.
std::string digest_of(const fs::path& root, const ScratchDir& dir) {
  const fs::path out = root / "provenance.cpp";
  const auto r = test::run_command(std::string(quoted(REGOSEIS_CMAKE)) + " -DSOURCE_DIR=" + quoted(root.string()) +
                                       " -DOUTPUT=" + quoted(out.string()) + " -DVERSION=0 '-DCOMPILER=GNU 12' -P " +
                                       quoted(test::source_dir() + "/cmake/write_provenance.cmake"),
                                   dir);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string text = test::read_file(out.string());
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, std::regex("packing_code = \"([0-9a-f]{16})\""))) << text;
  return m.size() > 1 ? m[1].str() : "";
}

TEST(PackingKey, AChangedSourceOfTheCoreOrTheColumnGivesANewDigestAndAnEditElsewhereDoesNot) {
  ScratchDir dir;
  const fs::path tree = dir.path() / "tree";
  fs::create_directories(tree);
  for (const char* d : {"dem_core", "column", "mission"})
    fs::copy(fs::path(test::source_dir()) / d, tree / d, fs::copy_options::recursive);
  const std::string original = digest_of(tree, dir);
  ASSERT_EQ(original.size(), 16u);
  EXPECT_EQ(digest_of(tree, dir), original) << "the digest is deterministic";

  const auto append = [](const fs::path& f, const std::string& text) { std::ofstream(f, std::ios::app) << text; };
  const std::string timestep = test::read_file((tree / "dem_core/timestep.cpp").string());
  append(tree / "dem_core/timestep.cpp", "// an edit\n");
  const std::string edited_core = digest_of(tree, dir);
  EXPECT_NE(edited_core, original) << "an edit to dem_core/ kept the key";
  test::write_file((tree / "dem_core/timestep.cpp").string(), timestep);
  EXPECT_EQ(digest_of(tree, dir), original) << "the same code gives the same key again";

  append(tree / "column/protocol.cpp", "// an edit\n");
  EXPECT_NE(digest_of(tree, dir), original) << "an edit to column/ kept the key";
  test::write_file((tree / "column/protocol.cpp").string(),
                   test::read_file(test::source_dir() + "/column/protocol.cpp"));

  test::write_file((tree / "dem_core/new_law.hpp").string(), "#pragma once\n");
  EXPECT_NE(digest_of(tree, dir), original) << "a new file kept the key";
  fs::remove(tree / "dem_core/new_law.hpp");

  append(tree / "mission/report.cpp", "// an edit\n");
  EXPECT_EQ(digest_of(tree, dir), original) << "an edit outside the packing code changed the key";
}

}  // namespace
}  // namespace regoseis::column
