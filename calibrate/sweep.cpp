#include "calibrate/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "column/scene_reader.hpp"
#include "common/errors.hpp"
#include "common/format.hpp"
#include "common/physical_ranges.hpp"
#include "io/file_kind.hpp"
#include "io/toml_reader.hpp"

namespace regoseis::calibrate {

namespace fs = std::filesystem;

namespace {

constexpr double kMaxCases = 1e5;
// Pressures a column scene admits (column/scene.cpp): rejected at the sweep's key.
const io::Bounds kPressures = io::within(physical::kOverburden);
// Scene keys whose values come from the sweep's lists.
const std::pair<const char*, const char*> kSweptKeys[] = {
    {"protocol.overburden_pa", "sweep.pressures_pa"},
    {"protocol.kick_speed_m_s", "sweep.kick_speeds_m_s"},
    {"contact.tensile_strength_pa", "sweep.tensile_strengths_pa"}};

// A value that occurs more than once, if any (sorted copy: O(n log n) for long lists).
template <class T>
std::optional<T> repeated(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  const auto it = std::adjacent_find(v.begin(), v.end());
  if (it == v.end()) return std::nullopt;
  return *it;
}

std::string label_of(double v) { return text::general(v, 10); }

/// "rcp_s1_t0_p3_k2": a case's stable name.
std::string case_id(const Sweep& s, const Case& c) {
  return s.packings[c.packing] + "_s" + std::to_string(c.seed) + "_t" + std::to_string(c.strength) + "_p" +
         std::to_string(c.pressure) + "_k" + std::to_string(c.kick);
}
}  // namespace

std::vector<CaseGroup> plan(const Sweep& s) {
  std::vector<CaseGroup> groups;
  for (std::size_t pk = 0; pk < s.packings.size(); ++pk) {
    const bool random = s.scenes[pk].packing.kind == column::PackingKind::rcp;
    const std::size_t nseeds = random ? s.seeds.size() : 1;
    for (std::size_t sd = 0; sd < nseeds; ++sd)
      for (std::size_t st = 0; st < s.tensile_strengths_pa.size(); ++st) {
        CaseGroup path;
        // Highest pressure first: the path steps the piston down.
        for (std::size_t pi = s.pressures_pa.size(); pi-- > 0;) {
          CaseGroup single;
          for (std::size_t k = 0; k < s.kicks.size(); ++k) {
            Case c{pk, pi, k, st, s.seeds[sd], ""};
            c.id = case_id(s, c);
            (s.settle == SettleMode::fresh ? single : path).cases.push_back(c);
          }
          if (s.settle == SettleMode::fresh) groups.push_back(single);
        }
        if (s.settle == SettleMode::pressure_path) groups.push_back(path);
      }
  }
  return groups;
}

column::ColumnScene scene_for(const Sweep& s, const Case& c) {
  column::ColumnScene scene = s.scenes[c.packing];
  scene.protocol.overburden_pa = s.pressures_pa[c.pressure];
  scene.protocol.kick_speed_m_s = s.kicks[c.kick].speed_m_s;
  // The packing at a pressure serves every kick: it must be quiet against
  // the slowest one (and then does not depend on which case settled it).
  if (scene.protocol.steady_kick_speed_m_s == 0 && !s.kicks.empty()) {
    double slowest = s.kicks.front().speed_m_s;
    for (const Kick& k : s.kicks) slowest = std::min(slowest, k.speed_m_s);
    scene.protocol.steady_kick_speed_m_s = slowest;
  }
  scene.packing.seed = c.seed;
  scene.contact.tensile_strength_pa = s.tensile_strengths_pa[c.strength];
  return scene;
}

Sweep read_sweep(const std::string& path) { return parse_sweep(io::TomlDocument::parse_file(path)); }

Sweep parse_sweep(const io::TomlDocument& doc) {
  const std::string& path = doc.path();
  Sweep s;
  s.source_file = path;
  s.source_text = doc.text();
  s.name = fs::path(path).stem().string();
  const fs::path folder = fs::path(path).parent_path();
  try {
    io::TomlTable root = doc.root();
    s.name = root.string_or("name", s.name);
    io::TomlTable sw = root.table("sweep");
    s.packings = sw.string_array("packings");
    for (std::size_t k = 0; k < s.packings.size(); ++k) {
      const std::string& p = s.packings[k];
      if (p != "rcp" && p != "hcp") throw sw.error("packings", "\"rcp\" and/or \"hcp\"", "\"" + p + "\"");
      if (std::find(s.packings.begin(), s.packings.begin() + static_cast<std::ptrdiff_t>(k), p) !=
          s.packings.begin() + static_cast<std::ptrdiff_t>(k))
        throw sw.error("packings", "each packing once", "\"" + p + "\" listed twice");
    }
    io::TomlTable scenes = sw.table("scenes");
    for (const auto& p : s.packings) {
      const std::string rel = scenes.string(p);
      const fs::path scene_path = fs::path(rel).is_absolute() ? fs::path(rel) : folder / rel;
      std::error_code ec;
      if (!fs::exists(scene_path, ec))
        throw scenes.error(p, "a scene file that exists (relative to the sweep's folder)", "\"" + rel + "\"");
      // A regular file only (io/file_kind.hpp): a folder or a device
      // (/dev/stdin, /dev/zero) would block the read for ever or fail later.
      io::require_input_file(scene_path.string(), "'" + scenes.dotted(p) + "' at " + scenes.location(p).to_string());
      column::ColumnScene scene = column::read_scene(scene_path.string());
      if (scene.packing.kind == column::PackingKind::file)
        throw scenes.error(p, "a scene that builds and settles its packing (kind rcp or hcp)",
                           "a given packing (packing.kind = \"file\"), which a sweep cannot settle at its pressures");
      if ((scene.packing.kind == column::PackingKind::rcp) != (p == "rcp"))
        throw scenes.error(p, "a scene of kind " + p, "a scene of the other kind");
      s.scenes.push_back(scene);
    }
    scenes.finish();
    if (sw.has("pressures_pa")) {
      s.pressures_pa = sw.number_array("pressures_pa", kPressures);
      sw.allow({"pressure_range_pa"});
    } else {
      io::TomlTable range = sw.table("pressure_range_pa");
      const double lo = range.number("min", kPressures), hi = range.number("max", kPressures);
      const auto n = range.integer("count", 2, 1000);
      if (!(hi > lo)) throw range.error("max", "a maximum above the minimum " + format_value(lo) + " Pa", format_value(hi));
      range.finish();
      // Log-spaced; in logarithms when hi / lo overflows (1e8 / 1e-301), so that
      // no pressure is inf. (The usual formula is kept otherwise: cached cases
      // are keyed by their pressures' bits.)
      const double ratio = hi / lo, l0 = std::log(lo), l1 = std::log(hi);
      for (std::int64_t k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) / static_cast<double>(n - 1);
        double p = lo * std::pow(ratio, t);
        if (!std::isfinite(ratio)) p = k == 0 ? lo : k == n - 1 ? hi : std::exp(l0 + (l1 - l0) * t);
        s.pressures_pa.push_back(p);
      }
      sw.allow({"pressures_pa"});
    }
    std::sort(s.pressures_pa.begin(), s.pressures_pa.end());
    if (std::adjacent_find(s.pressures_pa.begin(), s.pressures_pa.end()) != s.pressures_pa.end())
      throw sw.error("pressures_pa", "distinct pressures", "a pressure listed twice");
    // Each list names distinct values: a kick's label is the report's key, and
    // a repeated seed or strength would run the same cases twice.
    std::vector<std::string> labels;
    for (double v : sw.number_array("kick_speeds_m_s", io::within(physical::kKickSpeed))) {
      s.kicks.push_back(Kick{v, label_of(v)});
      labels.push_back(s.kicks.back().label);
    }
    if (auto twice = repeated(labels)) throw sw.error("kick_speeds_m_s", "distinct kick speeds", *twice + " twice");
    s.tensile_strengths_pa = sw.number_array("tensile_strengths_pa", io::closed(0, 1000, "Pa"));
    if (auto twice = repeated(s.tensile_strengths_pa))
      throw sw.error("tensile_strengths_pa", "distinct tensile strengths", format_value(*twice) + " twice");
    for (std::int64_t seed : sw.integer_array("seeds", 0, INT64_MAX)) s.seeds.push_back(static_cast<std::uint64_t>(seed));
    if (auto twice = repeated(s.seeds)) throw sw.error("seeds", "distinct seeds", std::to_string(*twice) + " twice");
    // Every case is validated below and planned in memory: bound their number
    // before that (a hostile file of a few lines could ask for 1e12).
    double cases = 0;
    for (const auto& scene : s.scenes)
      cases += static_cast<double>(scene.packing.kind == column::PackingKind::rcp ? s.seeds.size() : 1) *
               static_cast<double>(s.tensile_strengths_pa.size()) * static_cast<double>(s.pressures_pa.size()) *
               static_cast<double>(s.kicks.size());
    if (cases > kMaxCases)
      throw sw.error("kick_speeds_m_s", "at most 100000 cases (packings x seeds x strengths x pressures x kicks)",
                     format_value(cases) + " cases");
    s.settle = sw.choice_or("settle", "pressure_path", {"pressure_path", "fresh"}) == "fresh" ? SettleMode::fresh
                                                                                              : SettleMode::pressure_path;
    // Overrides applied to every scene of the sweep.
    if (auto ov = root.optional_table("protocol")) column::read_protocol_lengths(*ov, s.scenes);
    sw.finish();
    root.finish();
    // Every case's scene is checked through the values the sweep sets in it.
    // ColumnScene::validate checks a pressure, a kick, a strength and a seed
    // each on its own (no check ties two of them), so the cases on the axes
    // through the first of each stand for all: P + K + S + seeds validations
    // instead of P x K x S x seeds, and no plan of every case (a sweep at the
    // case cap took a second, over 30 s under the sanitizers, which the
    // fuzzer took for a hang). A check that ties two of them together would
    // need every case again.
    for (std::size_t pk = 0; pk < s.packings.size(); ++pk) {
      const auto check = [&](std::size_t pi, std::size_t k, std::size_t st, std::uint64_t seed) {
        const Case c{pk, pi, k, st, seed, ""};
        try {
          scene_for(s, c).validate();
        } catch (const ConfigError& e) {
          // A value the sweep set for this case: point at the sweep's key (the
          // overrides in [protocol] have the scene's key and are found as they are).
          for (auto [scene_key, sweep_key] : kSweptKeys)
            if (e.key() == scene_key) {
              if (e.key() == "protocol.overburden_pa" && !sw.has("pressures_pa")) sweep_key = "sweep.pressure_range_pa";
              throw ConfigError(sweep_key, e.expected(), e.found() + " (case " + case_id(s, c) + ")");
            }
          throw;
        }
      };
      const std::uint64_t seed = s.seeds.front();
      for (std::size_t pi = 0; pi < s.pressures_pa.size(); ++pi) check(pi, 0, 0, seed);
      for (std::size_t k = 1; k < s.kicks.size(); ++k) check(0, k, 0, seed);
      for (std::size_t st = 1; st < s.tensile_strengths_pa.size(); ++st) check(0, 0, st, seed);
      if (s.scenes[pk].packing.kind == column::PackingKind::rcp)
        for (std::size_t sd = 1; sd < s.seeds.size(); ++sd) check(0, 0, 0, s.seeds[sd]);
    }
  } catch (const ConfigError& e) {
    throw doc.locate(e);
  }
  return s;
}

}  // namespace regoseis::calibrate
