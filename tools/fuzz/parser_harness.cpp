// The fuzz harness (parser_harness.hpp). Text documents are named as if they
// lay beside the shipped files, so that a sweep's or a study's relative scene
// paths resolve to the real scenes and a mutated one reaches the scene parser
// and the per-case validation behind it.
#include "tools/fuzz/parser_harness.hpp"

#include <unistd.h>

#include <cstdio>
#include <exception>
#include <fstream>
#include <typeinfo>

#include "calibrate/calibration_file.hpp"
#include "calibrate/laws/laws_group.hpp"
#include "calibrate/sweep.hpp"
#include "column/lammps_data.hpp"
#include "column/scene.hpp"
#include "column/scene_reader.hpp"
#include "common/errors.hpp"
#include "io/file_seal.hpp"
#include "io/toml_reader.hpp"
#include "mission/scenario.hpp"
#include "study/accuracy_study.hpp"

namespace regoseis::fuzz {

namespace {

const std::string kSource = REGOSEIS_SOURCE_DIR;

template <class Parse>
std::optional<std::string> outcome(Reader r, bool* accepted, Parse&& parse) {
  if (accepted) *accepted = false;
  try {
    parse();
    if (accepted) *accepted = true;
    return std::nullopt;
  } catch (const ConfigError&) {
    return std::nullopt;  // the expected answer to a bad file
  } catch (const IoError&) {
    return std::nullopt;  // a file it names cannot be read, or an HDF5 file is refused
  } catch (const Error& e) {
    // SimulationError, Interrupted: not what a reader should say about a file.
    return std::string(reader_name(r)) + ": regoseis::Error that is neither ConfigError nor IoError: " + e.what();
  } catch (const std::exception& e) {
    return std::string(reader_name(r)) + ": " + typeid(e).name() + ": " + e.what();
  } catch (...) {
    return std::string(reader_name(r)) + ": an exception of unknown type";
  }
}

io::TomlDocument document(std::string_view bytes, const char* folder) {
  return io::TomlDocument::parse_string(std::string(bytes), kSource + "/scenarios/" + folder + "/fuzz_input.toml");
}

/// A data file's grains as a scene's given packing, validated as a scene would
/// validate them (walls, densities, the periodic cell).
void check_as_packing(const column::LammpsData& data) {
  column::ColumnScene s = column::study_hcp_scene(100.0, 0.5);
  s.packing.kind = column::PackingKind::file;
  s.packing.file = "fuzz_input.data";
  s.packing.data = std::make_shared<const column::LammpsData>(data);
  s.packing.bottom_wall_z_m = data.box.zlo;
  s.packing.top_wall_z_m = data.box.zhi;
  s.protocol.wait_s = 0;
  s.validate();
}

/// The sealed image in a file of this process's own (the readers take paths).
std::string calibration_file(std::string_view body) {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/regoseis_fuzz_calibration_" + std::to_string(::getpid()) + ".h5";
  }();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(body.data(), static_cast<std::streamsize>(body.size()));
  const std::string seal = io::seal_of(body.data(), body.size());
  out.write(seal.data(), static_cast<std::streamsize>(seal.size()));
  return path;
}

}  // namespace

const std::vector<Reader>& all_readers() {
  static const std::vector<Reader> all = {Reader::scene,  Reader::scenario, Reader::sweep,
                                          Reader::study,  Reader::lammps,   Reader::calibration};
  return all;
}

const char* reader_name(Reader r) {
  switch (r) {
    case Reader::scene: return "scene";
    case Reader::scenario: return "scenario";
    case Reader::sweep: return "sweep";
    case Reader::study: return "study";
    case Reader::lammps: return "lammps";
    case Reader::calibration: return "calibration";
  }
  return "?";
}

std::optional<Reader> reader_named(std::string_view name) {
  for (Reader r : all_readers())
    if (name == reader_name(r)) return r;
  return std::nullopt;
}

std::optional<std::string> check(Reader r, std::string_view bytes, bool* accepted) {
  switch (r) {
    case Reader::scene:
      return outcome(r, accepted, [&] { column::parse_scene(document(bytes, "column")); });
    case Reader::scenario:
      return outcome(r, accepted, [&] { mission::parse_scenario(document(bytes, "mission")); });
    case Reader::sweep:
      return outcome(r, accepted, [&] { calibrate::parse_sweep(document(bytes, "calibration")); });
    case Reader::study:
      return outcome(r, accepted, [&] { study::parse_accuracy_study(document(bytes, "study")); });
    case Reader::lammps:
      return outcome(r, accepted, [&] {
        check_as_packing(column::parse_lammps_data(std::string(bytes), "fuzz_input.data"));
      });
    case Reader::calibration:
      return outcome(r, accepted, [&] {
        const std::string path = calibration_file(bytes);
        // What `calibrate --report` reads (all of it, the laws last); where
        // it refuses the file, what `mission` reads (the laws alone), which a
        // file without cases or fits still gives.
        try {
          calibrate::read_calibration_file(path);
        } catch (const IoError&) {
          laws::read_calibration(path);
        }
      });
  }
  return std::nullopt;
}

}  // namespace regoseis::fuzz
