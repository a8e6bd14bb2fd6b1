// `regoseis study accuracy STUDY`: what accuracy costs. For reference column
// cases, one numerical knob at a time; a table on stdout (or JSON), CSV and
// HDF5 files for the plot (tools/plot_accuracy.py), progress on stderr.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/stop_signals.hpp"
#include "common/errors.hpp"
#include "common/format.hpp"
#include "common/printable.hpp"
#include "common/provenance.hpp"
#include "io/atomic_file.hpp"
#include "study/accuracy_output.hpp"
#include "study/accuracy_study.hpp"

namespace regoseis::cli {

namespace {

struct AccuracyOptions {
  std::string study;
  std::string out, csv;
  std::string format = "text";
  std::vector<std::string> knobs;  // only these
  bool overwrite = false, no_cache = false;
  std::string cache_dir;
  int threads = 0;
};

void run_accuracy(const AccuracyOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  study::AccuracyStudy s = study::read_accuracy_study(o.study);
  if (!o.knobs.empty()) {
    std::erase_if(s.knobs, [&](const study::KnobSweep& k) {
      return std::find(o.knobs.begin(), o.knobs.end(), study::knob_name(k.knob)) == o.knobs.end();
    });
    if (s.knobs.empty())
      throw ConfigError("--knob", "knobs the study file lists (time_step_fraction, skin_m, sample_interval_s, "
                                  "cells_across, settle_tolerance_factor)", o.knobs.front());
  }
  // Refuse outputs that exist or cannot be written before the runs, not after.
  for (const std::string& f : {o.out, o.csv})
    if (!f.empty()) io::AtomicFile probe(f, o.overwrite);

  study::StudyOptions so;
  so.cache_dir = o.cache_dir;
  so.use_cache = !o.no_cache;
  const bool tty = ::isatty(2) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  so.progress = [tty, last, t0](const study::StudyProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (!tty && now - *last < std::chrono::seconds(10)) return;
    *last = now;
    const double wall = std::chrono::duration<double>(now - t0).count();
    std::fprintf(stderr, "%s[study] run %zu of %zu, %s s: %-60s%s", tty ? "\r" : "", p.done + 1, p.total,
                 text::fixed(wall, 0).c_str(), text::printable(p.current).c_str(), tty ? "" : "\n");
  };
  install_stop_signals();
  so.control.stop_requested = [] { return stop_requested(); };
  so.control.resume_hint = "the settled packings are kept in the packing cache; the same command runs the study "
                           "again without settling them";
  const std::vector<study::AccuracyRow> rows = study::run_accuracy_study(s, so);
  if (tty) std::fprintf(stderr, "\n");

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const study::StudyProvenance prov{build_info().version, build_info().git_commit, utc_timestamp(),
                                    omp_get_max_threads(), wall};
  if (!o.csv.empty()) io::write_text_atomically(o.csv, study::accuracy_csv(s, rows, prov), o.overwrite);
  if (!o.out.empty()) study::write_accuracy_h5(o.out, s, rows, prov, o.overwrite);
  std::cout << (o.format == "json" ? study::accuracy_json(s, rows, prov) : study::accuracy_table_text(s, rows, prov));
}

}  // namespace

void add_study_commands(CLI::App& app) {
  CLI::App* st = app.add_subcommand("study", "Studies of the simulation itself");
  st->require_subcommand(1);
  auto o = std::make_shared<AccuracyOptions>();
  CLI::App* a = st->add_subcommand(
      "accuracy", "Accuracy against cost: vary one numerical knob at a time on reference column cases");
  a->add_option("study", o->study, "Study file (scenarios/study/accuracy.toml, accuracy_small.toml)")->required();
  a->add_option("--out", o->out, "HDF5 file of the rows, the study file and provenance");
  a->add_option("--csv", o->csv, "CSV file of the rows (for tools/plot_accuracy.py)");
  a->add_option("--format", o->format, "text or json on stdout")->check(CLI::IsMember({"text", "json"}));
  a->add_option("--knob", o->knobs, "Run only this knob of the study file (repeatable)");
  a->add_flag("--overwrite", o->overwrite, "Replace existing output files");
  a->add_option("--cache-dir", o->cache_dir, "Settled-packing cache folder (default ~/.cache/regoseis/packings)");
  a->add_flag("--no-cache", o->no_cache, "Settle every packing anew and store none");
  a->add_option("--threads", o->threads, "OpenMP threads (default: all)")->check(CLI::Range(1, 1024));
  a->callback([o] { run_accuracy(*o); });
}

}  // namespace regoseis::cli
