// The TOML reader's promises that scenario and scene files rely on: every error
// carries file:line:column, unknown keys get a "did you mean", types and bounds
// are checked where the value is written.
#include "io/toml_reader.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace regoseis::io {
namespace {

ConfigError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError";
  return ConfigError("", "", "");
}

void expect_at(const ConfigError& e, int line, int column) {
  ASSERT_TRUE(e.where().has_value()) << e.what();
  EXPECT_EQ(e.where()->line, line) << e.what();
  EXPECT_EQ(e.where()->column, column) << e.what();
  const std::string prefix = e.where()->file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
}

TEST(TomlReader, SyntaxErrorNamesFileLineAndColumn) {
  const ConfigError e = error_of([] { (void)TomlDocument::parse_string("a = 1\nb = = 2\n", "s.toml"); });
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->file, "s.toml");
  EXPECT_EQ(e.where()->line, 2);
  EXPECT_GT(e.where()->column, 0);
}

TEST(TomlReader, UnknownKeyGetsADidYouMeanAtTheKey) {
  const auto doc = TomlDocument::parse_string("[event]\nmass_kg = 1.0\nsped_m_s = 2.0\nspeed_m_s = 3.0\n", "s.toml");
  TomlTable t = doc.root().table("event");
  (void)t.number("mass_kg", positive("kg"));
  (void)t.number("speed_m_s", positive("m/s"));
  const ConfigError e = error_of([&] { t.finish(); });
  expect_at(e, 3, 1);
  EXPECT_EQ(e.key(), "event.sped_m_s");
  EXPECT_NE(std::string(e.what()).find("did you mean 'speed_m_s'?"), std::string::npos) << e.what();
}

TEST(TomlReader, UnknownKeyFarFromAnyKnownOneGetsNoSuggestion) {
  const auto doc = TomlDocument::parse_string("mass_kg = 1.0\nzzzzzzzzzzzz = 2\n", "s.toml");
  TomlTable t = doc.root();
  (void)t.number("mass_kg", positive("kg"));
  const ConfigError e = error_of([&] { t.finish(); });
  EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
}

TEST(TomlReader, MissingRequiredKeyPointsAtItsTable) {
  const auto doc = TomlDocument::parse_string("name = \"x\"\n\n[body]\nradius_m = 3.0\n", "s.toml");
  TomlTable b = doc.root().table("body");
  const ConfigError e = error_of([&] { (void)b.number("mass_kg", positive("kg")); });
  expect_at(e, 3, 1);
  EXPECT_NE(std::string(e.what()).find("required"), std::string::npos);
}

TEST(TomlReader, MisspeltRequiredKeyPointsAtTheMisspelling) {
  const auto doc = TomlDocument::parse_string("[body]\nradius_m = 3.0\n  mas_kg = 1.0\n", "s.toml");
  TomlTable b = doc.root().table("body");
  const ConfigError e = error_of([&] { (void)b.number("mass_kg", positive("kg")); });
  expect_at(e, 3, 3);
  EXPECT_NE(std::string(e.what()).find("'mas_kg' a misspelling"), std::string::npos) << e.what();
}

TEST(TomlReader, WrongTypeSaysWhatWasFoundAtTheValue) {
  const auto doc = TomlDocument::parse_string("mass_kg = \"heavy\"\n", "s.toml");
  TomlTable t = doc.root();
  const ConfigError e = error_of([&] { (void)t.number("mass_kg", positive("kg")); });
  expect_at(e, 1, 11);
  EXPECT_NE(std::string(e.what()).find("a string \"heavy\""), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("a number > 0 [kg]"), std::string::npos) << e.what();
}

TEST(TomlReader, OutOfBoundsNumberIsRejectedAtTheValue) {
  const auto doc = TomlDocument::parse_string("speed_m_s = -5.0\nlist = [1.0, 2.0, -3.0]\n", "s.toml");
  TomlTable t = doc.root();
  expect_at(error_of([&] { (void)t.number("speed_m_s", positive("m/s")); }), 1, 13);
  expect_at(error_of([&] { (void)t.number_array("list", positive("m")); }), 2, 19);
}

TEST(TomlReader, NanAndInfinityAreNotNumbersHere) {
  const auto doc = TomlDocument::parse_string("a = nan\nb = inf\n", "s.toml");
  TomlTable t = doc.root();
  EXPECT_THROW((void)t.number("a", any_number("-")), ConfigError);
  EXPECT_THROW((void)t.number("b", any_number("-")), ConfigError);
}

TEST(TomlReader, ChoiceSuggestsTheNearestOption) {
  const auto doc = TomlDocument::parse_string("model = \"spher\"\n", "s.toml");
  TomlTable t = doc.root();
  const ConfigError e = error_of([&] { (void)t.choice("model", {"near_surface", "sphere"}); });
  EXPECT_NE(std::string(e.what()).find("did you mean \"sphere\"?"), std::string::npos) << e.what();
}

TEST(TomlReader, LaterErrorsAreLocatedByTheirDottedKey) {
  const auto doc = TomlDocument::parse_string("[body]\nmass_kg = 1.0\nbulk_density_kg_m3 = 9.0\n", "s.toml");
  const ConfigError e = doc.locate(ConfigError("body.bulk_density_kg_m3", "consistency", "9"));
  expect_at(e, 3, 22);
  // A key never written points at the file itself.
  const ConfigError f = doc.locate(ConfigError("body.nothing", "x", "y"));
  expect_at(f, 1, 1);
}

TEST(Suggestions, NearestAcceptsTyposAndUnitSuffixSlips) {
  EXPECT_EQ(nearest("pressure", {"pressure_pa", "depth_m"}), std::optional<std::string>("pressure_pa"));
  EXPECT_EQ(nearest("radus_m", {"radius_m", "mass_kg"}), std::optional<std::string>("radius_m"));
  EXPECT_EQ(nearest("colour", {"mass_kg"}), std::nullopt);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

}  // namespace
}  // namespace regoseis::io
