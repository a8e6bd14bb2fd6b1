// `regoseis simulate SCENE`: one seismic column experiment from a scene file,
// with a human summary or JSON on stdout, progress on stderr, and an HDF5 run file.
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "cli/progress_line.hpp"
#include "cli/stop_signals.hpp"
#include "column/checkpoint_file.hpp"
#include "column/lammps_data.hpp"
#include "column/experiment.hpp"
#include "column/run_writer.hpp"
#include "column/run_summary.hpp"
#include "column/scene_reader.hpp"
#include "column/snapshots.hpp"
#include "common/errors.hpp"
#include "common/format.hpp"
#include "common/printable.hpp"
#include "common/provenance.hpp"
#include "io/atomic_file.hpp"
#include "io/file_kind.hpp"

namespace regoseis::cli {

namespace {

struct SimulateOptions {
  std::string scene;
  std::optional<double> pressure_pa, kick_m_s;
  std::string out;
  bool overwrite = false;
  std::string format = "text";
  std::string cache_dir;
  bool no_cache = false;
  int threads = 0;
  std::string checkpoint;             // default: beside --out, else in the working folder
  double checkpoint_interval_s = 300;
  bool resume = false;
  std::string export_lammps;          // the packing at the kick, as a LAMMPS data file
};

/// run.h5 -> run.checkpoint.h5; without --out, regoseis.checkpoint.h5 here.
std::string checkpoint_path(const SimulateOptions& o) {
  if (!o.checkpoint.empty()) return o.checkpoint;
  if (o.out.empty()) return "regoseis.checkpoint.h5";
  std::filesystem::path p(o.out);
  return (p.parent_path() / (p.stem().string() + ".checkpoint.h5")).string();
}

/// The command that continues an interrupted run.
std::string resume_command(const SimulateOptions& o, const std::string& checkpoint) {
  std::ostringstream c;
  c << "regoseis simulate " << o.scene;
  if (o.pressure_pa) c << " --pressure-pa " << format_value(*o.pressure_pa);
  if (o.kick_m_s) c << " --kick-m-s " << format_value(*o.kick_m_s);
  if (!o.out.empty()) c << " --out " << o.out;
  if (o.overwrite) c << " --overwrite";
  if (o.threads > 0) c << " --threads " << o.threads;
  if (!o.export_lammps.empty()) c << " --export-lammps " << o.export_lammps;
  c << " --checkpoint " << checkpoint << " --resume";
  return c.str();
}

/// Progress on stderr: a rewritten line with an ETA on a terminal, a plain line
/// every ten seconds otherwise (logs, CI). A phase that ends on a condition
/// (the gravity ramp, the decompression, the relaxation) shows what it waits
/// for and how close each condition is, not an ETA it cannot know.
class ProgressPrinter {
 public:
  ProgressPrinter() : tty_(::isatty(2) != 0) {}
  void operator()(const column::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (p.phase != phase_) {
      phase_ = p.phase;
      phase_start_ = now;
    }
    const std::string line =
        progress_line(p, std::chrono::duration<double>(now - phase_start_).count());
    if (tty_) {
      // Pad over the previous line, however long either is.
      std::fprintf(stderr, "\r%s", text::left(line, std::max<std::size_t>(100, last_width_)).c_str());
      last_width_ = line.size();
      dirty_ = true;
    } else if (now - last_line_ > std::chrono::seconds(10)) {
      std::fprintf(stderr, "%s\n", line.c_str());
      last_line_ = now;
    }
  }
  ~ProgressPrinter() {
    if (dirty_) std::fprintf(stderr, "\r%s\r", std::string(std::max<std::size_t>(100, last_width_), ' ').c_str());
  }

 private:
  bool tty_, dirty_ = false;
  std::size_t last_width_ = 0;
  column::Phase phase_ = column::Phase::done;
  std::chrono::steady_clock::time_point phase_start_{}, last_line_{};
};

/// run.h5 -> run_snapshots.h5 (and run_snapshots.xdmf beside it).
std::string snapshot_path(const std::string& out) {
  std::filesystem::path p(out);
  return (p.parent_path() / (p.stem().string() + "_snapshots.h5")).string();
}

void run_simulate(const SimulateOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  column::ColumnScene scene = column::read_scene(o.scene);
  if (o.pressure_pa) scene.protocol.overburden_pa = *o.pressure_pa;
  if (o.kick_m_s) scene.protocol.kick_speed_m_s = *o.kick_m_s;
  try {
    scene.validate();
  } catch (const ConfigError& e) {
    // Only the command-line values can be wrong here: the file validated.
    throw ConfigError(e.key() == "protocol.overburden_pa" ? "--pressure-pa" : e.key() == "protocol.kick_speed_m_s" ? "--kick-m-s" : e.key(),
                      e.expected(), e.found());
  }
  // Refuse a run whose output cannot be written before spending minutes on it.
  if (!o.out.empty()) io::AtomicFile probe(o.out, o.overwrite);
  if (!o.export_lammps.empty()) io::AtomicFile probe(o.export_lammps, o.overwrite);
  if (scene.probes.snapshots && o.out.empty())
    throw ConfigError("effects.snapshots", "--out FILE when snapshots are on (they go beside it)", "no --out");

  // A stop request (SIGINT, SIGTERM) ends the run between two steps with a
  // checkpoint; periodic checkpoints bound what a kill -9 loses.
  const std::string ck_path = checkpoint_path(o);
  std::optional<column::Checkpoint> resume_from;
  if (o.resume) {
    if (!std::filesystem::exists(ck_path))
      throw IoError(ck_path, "there is no checkpoint to resume from", "run without --resume, or name it with --checkpoint");
    resume_from = column::read_checkpoint(ck_path, scene);
  }
  // The checkpoint is replaced at every save: it too must be a regular file or
  // nothing, found out now rather than at the first save, minutes in.
  io::check_output_path(ck_path, true);
  install_stop_signals();
  column::RunControl control;
  control.stop_requested = [] { return stop_requested(); };
  control.checkpoint_interval_s = o.checkpoint_interval_s > 0 ? o.checkpoint_interval_s : 1e300;
  control.save_checkpoint = [&ck_path, &scene](const column::Checkpoint& ck) {
    column::write_checkpoint(ck_path, scene, ck);
  };
  control.resume_hint = "to continue: " + resume_command(o, ck_path);

  // The progress line is cleared (the printer destroyed) before the summary prints.
  auto printer = std::make_unique<ProgressPrinter>();
  const column::Experiment exp(
      {o.cache_dir, !o.no_cache, [line = printer.get()](const column::Progress& p) { (*line)(p); }, control});
  const auto t0 = std::chrono::steady_clock::now();
  const column::Packing packing = exp.settle(scene, resume_from ? &*resume_from : nullptr);
  const column::SettledColumn& settled = packing.column;
  if (!o.export_lammps.empty()) {
    // The settled packing before the kick, so that a peer code (LAMMPS) or a
    // scene with packing.kind = "file" runs the very same grains.
    const dem::SimulationState& st = settled.state;
    const column::LammpsBox box{0, settled.settings.domain.lx, 0, settled.settings.domain.ly,
                                settled.settings.domain.bottom_z, st.top.z};
    column::write_lammps_data(o.export_lammps, st.particles, box,
                              "settled packing of " + o.scene + " before the kick (key " + packing.key + ")",
                              o.overwrite);
  }
  std::unique_ptr<column::SnapshotWriter> snapshots;
  column::SnapshotCallback snap;
  if (scene.probes.snapshots) {
    snapshots = std::make_unique<column::SnapshotWriter>(snapshot_path(o.out), o.overwrite);
    snap = [&snapshots](double t, const dem::ParticleStore& p) { snapshots->write(t, p); };
  }
  const column::WaveRun wave = exp.wave(scene, settled, snap);
  if (snapshots) snapshots->finish();
  printer.reset();

  column::RunSummary run{o.scene, scene, packing, wave};
  run.provenance = {build_info().version, build_info().git_commit, utc_timestamp(), omp_get_max_threads(),
                    packing.from_cache, packing.key};
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.output = o.out;
  run.exported_packing = o.export_lammps;
  if (snapshots) run.snapshots_path = snapshot_path(o.out), run.snapshot_frames = snapshots->frames();
  if (!o.out.empty())
    column::write_run_file(o.out, scene, settled, wave.record, wave.observables, run.provenance, o.overwrite);
  // The run is complete: its checkpoint has served.
  std::error_code ec;
  std::filesystem::remove(ck_path, ec);

  if (o.format == "json")
    std::cout << column::run_summary_json(run).dump() << '\n';
  else
    std::cout << text::printable_lines(column::run_summary_text(run));  // the scene's name and paths, escaped
}

}  // namespace

void add_column_commands(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sim = app.add_subcommand("simulate", "Run one seismic column experiment from a scene file");
  sim->add_option("scene", o->scene, "Scene file (scenarios/column/hcp.toml, rcp.toml)")->required();
  sim->add_option("--pressure-pa", o->pressure_pa, "Overburden pressure [Pa] (overrides the scene)");
  sim->add_option("--kick-m-s", o->kick_m_s, "Kick speed [m/s] (overrides the scene)");
  sim->add_option("--out", o->out, "Write the run to this HDF5 file (atomically)");
  sim->add_flag("--overwrite", o->overwrite, "Replace --out if it exists");
  sim->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  sim->add_option("--cache-dir", o->cache_dir, "Settled-packing cache folder (default ~/.cache/regoseis/packings)");
  sim->add_flag("--no-cache", o->no_cache, "Settle anew and store nothing");
  sim->add_option("--threads", o->threads, "OpenMP threads (default: all)")->check(CLI::Range(1, 1024));
  sim->add_option("--checkpoint", o->checkpoint,
                  "Checkpoint file (default: beside --out as NAME.checkpoint.h5, else ./regoseis.checkpoint.h5)");
  sim->add_option("--checkpoint-interval-s", o->checkpoint_interval_s,
                  "Wall seconds between periodic checkpoints (default 300; 0: only when stopped)")
      ->check(number_in(0, 1e7, "interval", "s", "0: only when stopped; at most about four months"));
  sim->add_option("--export-lammps", o->export_lammps,
                  "Also write the packing at the kick (settled, before the kick) as a LAMMPS data file "
                  "(atom_style sphere), for LAMMPS or a scene with packing.kind = \"file\"");
  sim->add_flag("--resume", o->resume,
                "Continue from the checkpoint of an interrupted run (SIGINT/SIGTERM write one and exit with 75)");
  sim->callback([o] { run_simulate(*o); });
}

}  // namespace regoseis::cli
