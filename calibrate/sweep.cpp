#include "calibrate/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "column/scene_file.hpp"
#include "common/errors.hpp"
#include "io/toml_reader.hpp"

namespace regoseis::calibrate {

namespace fs = std::filesystem;

namespace {
std::string label_of(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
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
            c.id = s.packings[pk] + "_s" + std::to_string(c.seed) + "_t" + std::to_string(st) + "_p" +
                   std::to_string(pi) + "_k" + std::to_string(k);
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
  scene.packing.seed = c.seed;
  scene.contact.tensile_strength_pa = s.tensile_strengths_pa[c.strength];
  return scene;
}

Sweep read_sweep(const std::string& path) {
  const io::TomlDocument doc = io::TomlDocument::parse_file(path);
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
    for (const auto& p : s.packings)
      if (p != "rcp" && p != "hcp") throw sw.error("packings", "\"rcp\" and/or \"hcp\"", "\"" + p + "\"");
    io::TomlTable scenes = sw.table("scenes");
    for (const auto& p : s.packings) {
      const std::string rel = scenes.string(p);
      const fs::path scene_path = fs::path(rel).is_absolute() ? fs::path(rel) : folder / rel;
      std::error_code ec;
      if (!fs::exists(scene_path, ec))
        throw scenes.error(p, "a scene file that exists (relative to the sweep's folder)", "\"" + rel + "\"");
      column::ColumnScene scene = column::read_scene(scene_path.string());
      if ((scene.packing.kind == column::PackingKind::rcp) != (p == "rcp"))
        throw scenes.error(p, "a scene of kind " + p, "a scene of the other kind");
      s.scenes.push_back(scene);
    }
    scenes.finish();
    if (sw.has("pressures_pa")) {
      s.pressures_pa = sw.number_array("pressures_pa", io::positive("Pa"));
      sw.allow({"pressure_range_pa"});
    } else {
      io::TomlTable range = sw.table("pressure_range_pa");
      const double lo = range.number("min", io::positive("Pa")), hi = range.number("max", io::positive("Pa"));
      const auto n = range.integer("count", 2, 1000);
      if (!(hi > lo)) throw range.error("max", "a maximum above the minimum " + format_value(lo) + " Pa", format_value(hi));
      range.finish();
      for (std::int64_t k = 0; k < n; ++k)  // log-spaced
        s.pressures_pa.push_back(lo * std::pow(hi / lo, static_cast<double>(k) / static_cast<double>(n - 1)));
      sw.allow({"pressures_pa"});
    }
    std::sort(s.pressures_pa.begin(), s.pressures_pa.end());
    if (std::adjacent_find(s.pressures_pa.begin(), s.pressures_pa.end()) != s.pressures_pa.end())
      throw sw.error("pressures_pa", "distinct pressures", "a pressure listed twice");
    for (double v : sw.number_array("kick_speeds_m_s", io::positive("m/s"))) s.kicks.push_back(Kick{v, label_of(v)});
    s.tensile_strengths_pa = sw.number_array("tensile_strengths_pa", io::closed(0, 1000, "Pa"));
    for (std::int64_t seed : sw.integer_array("seeds", 0, INT64_MAX)) s.seeds.push_back(static_cast<std::uint64_t>(seed));
    s.settle = sw.choice_or("settle", "pressure_path", {"pressure_path", "fresh"}) == "fresh" ? SettleMode::fresh
                                                                                              : SettleMode::pressure_path;
    // Overrides applied to every scene of the sweep.
    if (auto ov = root.optional_table("protocol")) {
      for (auto& scene : s.scenes) {
        column::ProtocolSpec& pr = scene.protocol;
        pr.wait_s = ov->number_or("wait_s", pr.wait_s, io::non_negative("s"));
        pr.record_s = ov->number_or("record_s", pr.record_s, io::positive("s"));
        pr.relax_max_s = ov->number_or("relax_max_s", pr.relax_max_s, io::positive("s"));
        pr.settle_time_s = ov->number_or("settle_time_s", pr.settle_time_s, io::non_negative("s"));
      }
      ov->finish();
    }
    sw.finish();
    root.finish();
    for (const Case& c : [&] {
           std::vector<Case> all;
           for (const auto& g : plan(s)) all.insert(all.end(), g.cases.begin(), g.cases.end());
           return all;
         }())
      scene_for(s, c).validate();
  } catch (const ConfigError& e) {
    throw doc.locate(e);
  }
  return s;
}

}  // namespace regoseis::calibrate
