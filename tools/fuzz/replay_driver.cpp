// Replays inputs through one reader's harness, for builds without libFuzzer
// (GCC) and for CI's smoke run: every regular file under the paths given, in
// sorted order. Exit 0: no finding; 1: a finding (named on stderr); 2: usage.
//
//   regoseis_fuzz_replay READER PATH...     READER: scene, scenario, sweep, study, lammps, calibration
//   regoseis_fuzz_replay --make-seeds DIR   the binary readers' seeds, made from the shipped files
//                                           (DIR/lammps/, DIR/calibration/; tools/fuzz/corpus was started so)
//
// A crash or a sanitizer report ends the process: the file in flight is named
// on stderr first (a signal handler, the sanitizers' death callback).
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "calibrate/calibration_file.hpp"
#include "calibrate/fits.hpp"
#include "calibrate/laws/laws_group.hpp"
#include "column/lammps_data.hpp"
#include "column/protocol.hpp"
#include "common/provenance.hpp"
#include "io/file_seal.hpp"
#include "io/hdf5_file.hpp"
#include "io/toml_reader.hpp"
#include "tools/fuzz/parser_harness.hpp"

namespace fs = std::filesystem;

extern "C" __attribute__((weak)) void __sanitizer_set_death_callback(void (*callback)(void));

namespace {

char g_current[4096];  // the file in flight, for the handlers

void name_current() {  // async-signal-safe: write only
  const char head[] = "\nregoseis_fuzz_replay: died on ";
  (void)!::write(2, head, sizeof head - 1);
  (void)!::write(2, g_current, std::strlen(g_current));
  (void)!::write(2, "\n", 1);
}

void on_signal(int sig) {
  name_current();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::vector<fs::path> files_under(const std::vector<std::string>& paths) {
  std::vector<fs::path> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) {
      out.emplace_back(p);
      continue;
    }
    for (const auto& e : fs::recursive_directory_iterator(p, ec))
      if (e.is_regular_file()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// A sealed HDF5 file's body (the harness seals what it is given).
void write_body(const fs::path& sealed, const fs::path& to) {
  std::ifstream in(sealed, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(bytes.size() - regoseis::io::kSealSize);
  std::ofstream(to, std::ios::binary) << bytes;
  fs::remove(sealed);
}

/// Small seeds for the readers of binary or generated files: a crystal of 48
/// grains as a LAMMPS data file; the shipped calibration's laws alone, and a
/// whole calibration of none of its cases.
int make_seeds(const fs::path& dir) {
  using namespace regoseis;
  fs::create_directories(dir / "lammps");
  fs::create_directories(dir / "calibration");
  column::ColumnScene scene = column::study_hcp_scene(100.0, 0.5);
  scene.packing.sites_x = 4, scene.packing.sites_y = 4, scene.packing.layers = 3;
  const column::InitialColumn c = column::build_initial_column(scene);
  column::write_lammps_data((dir / "lammps" / "hcp_48_grains.data").string(), c.grains,
                            column::LammpsBox{0, c.lx, 0, c.ly, 0, c.top_z}, "48 grains of a crystal", true);

  const std::string shipped = std::string(REGOSEIS_SOURCE_DIR) + "/scenarios/calibration/default_calibration.h5";
  const calibrate::CalibrationContents all = calibrate::read_calibration_file(shipped);
  {
    const fs::path tmp = dir / "calibration" / ".laws_only.h5";
    io::H5Output out(tmp.string(), io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion}, true);
    io::H5Group root = out.root();
    laws::write_laws(root, all.laws);
    out.commit();
    write_body(tmp, dir / "calibration" / "laws_only.h5");
  }
  {
    // A whole calibration (sweep, fits, laws) without its cases (each is some
    // 9 kB of time series): what `calibrate --report` reads, at 80 kB.
    const fs::path tmp = dir / "calibration" / ".no_cases.h5";
    const calibrate::Sweep sweep = calibrate::parse_sweep(io::TomlDocument::parse_string(
        all.sweep_text, std::string(REGOSEIS_SOURCE_DIR) + "/scenarios/calibration/study.toml"));
    // Fitted again from every eighth case: fits of a dozen cases, not of 96.
    std::vector<calibrate::CaseResult> few;
    for (std::size_t k = 0; k < all.cases.size(); k += 8) few.push_back(all.cases[k].result);
    const calibrate::FitReport fits = calibrate::fit_cases(few);
    const laws::Calibration laws = calibrate::calibration_from_fits(fits, few, "seed", "seed");
    calibrate::write_calibration_file(tmp.string(), sweep, {}, fits, laws,
                                      calibrate::CalibrationProvenance{build_info().version, build_info().git_commit,
                                                                       "2026-12-18T00:00:00Z", 1, 1, 0},
                                      true);
    write_body(tmp, dir / "calibration" / "no_cases.h5");
  }
  std::printf("seeds written under %s\n", dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace regoseis::fuzz;
  if (argc == 3 && std::string(argv[1]) == "--make-seeds") return make_seeds(argv[2]);
  if (argc < 3 || !reader_named(argv[1])) {
    std::fprintf(stderr, "usage: %s READER PATH...\n  READER:", argv[0]);
    for (Reader r : all_readers()) std::fprintf(stderr, " %s", reader_name(r));
    std::fprintf(stderr, "\n");
    return 2;
  }
  const Reader reader = *reader_named(argv[1]);
  for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(s, on_signal);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(name_current);

  const std::vector<fs::path> files = files_under(std::vector<std::string>(argv + 2, argv + argc));
  long accepted = 0, findings = 0;
  for (const fs::path& f : files) {
    std::snprintf(g_current, sizeof g_current, "%s", f.c_str());
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bool ok = false;
    if (const auto finding = check(reader, bytes, &ok)) {
      std::fprintf(stderr, "finding in %s: %s\n", f.c_str(), finding->c_str());
      ++findings;
    }
    accepted += ok;
  }
  std::printf("regoseis_fuzz_replay %s: %zu inputs, %ld accepted, %ld findings\n", reader_name(reader), files.size(),
              accepted, findings);
  if (files.empty()) {
    std::fprintf(stderr, "no inputs under the paths given\n");
    return 2;
  }
  return findings ? 1 : 0;
}
