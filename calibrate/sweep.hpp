// A calibration sweep: which column experiments to run (packings, overburden
// pressures, kick speeds, tensile strengths, seeds, the scene each starts from)
// and how packings are shared. Parsed from TOML at the edge; typed from there on.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "column/scene.hpp"
#include "io/toml_reader.hpp"

namespace regoseis::calibrate {

enum class SettleMode {
  fresh,          // every (packing, seed, strength, pressure) settles from scratch
  pressure_path,  // settle once at the highest pressure, then step the piston down
};

struct Kick {
  double speed_m_s = 0;
  std::string label;  // as written in the sweep file ("0.01"), the report's key
};

struct Sweep {
  std::string name;
  std::string source_file, source_text;
  std::vector<std::string> packings;              // "rcp", "hcp"
  std::vector<column::ColumnScene> scenes;        // one per packing, the base each case starts from
  std::vector<double> pressures_pa;               // ascending
  std::vector<Kick> kicks;
  std::vector<double> tensile_strengths_pa;
  std::vector<std::uint64_t> seeds;               // random packings; crystals use the first only
  SettleMode settle = SettleMode::pressure_path;
};

/// One column experiment of the sweep.
struct Case {
  std::size_t packing = 0;    // index into Sweep::packings / scenes
  std::size_t pressure = 0;   // index into pressures_pa
  std::size_t kick = 0;       // index into kicks
  std::size_t strength = 0;   // index into tensile_strengths_pa
  std::uint64_t seed = 0;
  std::string id;             // stable name: "rcp_s1_t0_p3_k2"
};

/// Cases that share a settled packing (same packing, seed and strength; with
/// fresh settling, also the same pressure): they run in order, one settle (or
/// one pressure path) for all.
struct CaseGroup {
  std::vector<Case> cases;  // pressures descending, then kicks in order
};

/// The sweep's cases in groups; stable order (the same sweep gives the same ids).
std::vector<CaseGroup> plan(const Sweep& s);

/// The scene of a case: its packing's scene with the case's P, kick, seed and strength.
column::ColumnScene scene_for(const Sweep& s, const Case& c);

/// Parses and validates a sweep file; scene paths are relative to the sweep's
/// folder. ConfigError with file:line:column.
Sweep read_sweep(const std::string& path);
/// The same from a parsed document; scene paths are relative to the folder of
/// doc.path() (which need not exist as a file, e.g. for text from a fuzzer).
Sweep parse_sweep(const io::TomlDocument& doc);

}  // namespace regoseis::calibrate
