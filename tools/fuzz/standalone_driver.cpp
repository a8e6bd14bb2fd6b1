// A fuzz driver for compilers without libFuzzer (GCC): replays every file of
// the corpus folders, then runs N deterministic mutations of them (seeded), and
// reports executions and findings. Exit 0: no finding; 1: findings; 2: usage.
// Built only when the harness is not linked with -fsanitize=fuzzer.
//
//   regoseis_fuzz_parsers [--runs N] [--seed S] [--timeout-s T] [--findings DIR]
//                         [--max-len BYTES] [--quiet] PATH...
//
// PATH: a corpus folder (every regular file in it, recursively) or a file.
// A finding's input is written to DIR (default ./fuzz-findings); replay it with
// `regoseis_fuzz_parsers DIR/<file>`. A crash or a sanitizer report ends the
// process: the input is saved first (signal handler, sanitizer death callback);
// an input that runs longer than T seconds (default 10) is saved as a hang.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tools/fuzz/parser_harness.hpp"

namespace fs = std::filesystem;

// The sanitizers' runtime calls this before it ends the process on a report;
// weak, so that a build without sanitizers links too.
extern "C" __attribute__((weak)) void __sanitizer_set_death_callback(void (*callback)(void));

namespace {

// ------------------------------------------------------------ the input in flight
// Kept where a signal handler, the sanitizers' death callback and the watchdog
// can write it out: the process may end in the middle of an execution.
std::mutex g_input_mutex;
std::string g_input;
char g_findings_dir[4096];
char g_crash_path[4096];
std::atomic<std::int64_t> g_started_ns{0};  // 0: no execution running

void save_input_unsafe() {  // async-signal-safe: mkdir, open, write, close only
  ::mkdir(g_findings_dir, 0755);  // made when first needed: a clean run leaves no folder
  const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  const char* p = g_input.data();
  std::size_t left = g_input.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n <= 0) break;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ::close(fd);
  const char msg[] = "\nregoseis_fuzz_parsers: the process is dying; its input was written to ";
  (void)!::write(2, msg, sizeof msg - 1);
  (void)!::write(2, g_crash_path, std::strlen(g_crash_path));
  (void)!::write(2, "\n", 1);
}

void on_deadly_signal(int sig) {
  save_input_unsafe();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// ------------------------------------------------------------ deterministic PRNG
struct SplitMix64 {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
  bool one_in(std::size_t n) { return below(n) == 0; }
};

// ------------------------------------------------------------ mutations
// Numbers a parser must survive and a validator must reject where they make no
// sense: non-finite, overflowing, subnormal, signed zero, integers at and past
// the 32- and 64-bit limits.
const char* const kHostileNumbers[] = {
    "nan", "+nan", "-nan", "inf", "+inf", "-inf", "1e308", "-1e308", "1.7976931348623157e308", "1e309", "-0",
    "-0.0", "0", "0.0", "4.9e-324", "5e-324", "1e-310", "1e-320", "2.2250738585072014e-308", "1e-300", "1e300",
    "9223372036854775807", "-9223372036854775808", "9223372036854775808", "18446744073709551615",
    "99999999999999999999", "2147483647", "2147483648", "-2147483649", "4294967296", "0x7fffffffffffffff",
    "0xffffffffffffffff", "1_000_000_000", "10000000", "1e7", "1e-7", "1", "2", "3", "-1", "0.5", "1e100"};

// Values of other types, and structures the TOML parser must bound.
const char* const kHostileValues[] = {
    "\"\"", "\"x\"", "\"/dev/stdin\"", "\"/dev/zero\"", "\".\"", "\"..\"", "\"/\"", "[]", "{}", "true", "false",
    "[1, \"a\"]", "[nan, inf]", "[1e308, 1e308]", "1979-05-27", "07:32:00", "1979-05-27T07:32:00Z", "[[]]",
    "{ a = 1 }", "\"\\u0000\"", "'''\n'''", "\"\"\"\n\"\"\""};

// Bytes that mean something to TOML.
const char kTomlBytes[] = "[]{}=\"'.,#\n\r\t -+_0123456789eE:\\";

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t nl = s.find('\n', start);
    if (nl == std::string::npos) {
      if (start < s.size()) out.push_back(s.substr(start));
      break;
    }
    out.push_back(s.substr(start, nl - start + 1));
    start = nl + 1;
  }
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& l : v) s += l;
  return s;
}

bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-' || c == '_' ||
         c == 'x' || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

// Starts of number tokens: a digit (or a sign before one) not inside a word.
std::vector<std::size_t> number_starts(const std::string& s) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool digit = c >= '0' && c <= '9';
    const bool sign = (c == '-' || c == '+') && i + 1 < s.size() && s[i + 1] >= '0' && s[i + 1] <= '9';
    if (!digit && !sign) continue;
    const char before = i ? s[i - 1] : ' ';
    if (std::isalnum(static_cast<unsigned char>(before)) || before == '_' || before == '.' || before == '-' ||
        before == '+')
      continue;
    out.push_back(i);
  }
  return out;
}

// Starts of values: just after "= " on a line.
std::vector<std::size_t> value_starts(const std::string& s) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    if (s[i] == '=') {
      std::size_t j = i + 1;
      while (j < s.size() && s[j] == ' ') ++j;
      out.push_back(j);
    }
  return out;
}

void mutate_once(std::string& s, const std::vector<std::string>& corpus, SplitMix64& rng) {
  switch (rng.below(11)) {
    case 0:  // flip a bit
      if (!s.empty()) s[rng.below(s.size())] ^= static_cast<char>(1u << rng.below(8));
      break;
    case 1: {  // insert bytes, mostly TOML's own
      const std::size_t at = rng.below(s.size() + 1), n = 1 + rng.below(4);
      for (std::size_t k = 0; k < n; ++k)
        s.insert(s.begin() + static_cast<std::ptrdiff_t>(at),
                 rng.one_in(4) ? static_cast<char>(rng.below(256)) : kTomlBytes[rng.below(sizeof kTomlBytes - 1)]);
      break;
    }
    case 2:  // delete a range
      if (!s.empty()) {
        const std::size_t at = rng.below(s.size());
        s.erase(at, 1 + rng.below(std::min<std::size_t>(32, s.size() - at)));
      }
      break;
    case 3: {  // splice: the head of this file's lines, the tail of another's
      auto a = lines_of(s);
      const auto b = lines_of(corpus[rng.below(corpus.size())]);
      a.resize(rng.below(a.size() + 1));
      for (std::size_t k = rng.below(b.size() + 1); k < b.size(); ++k) a.push_back(b[k]);
      s = join(a);
      break;
    }
    case 4: {  // a line of another file, inserted
      auto a = lines_of(s);
      const auto b = lines_of(corpus[rng.below(corpus.size())]);
      if (!b.empty()) a.insert(a.begin() + static_cast<std::ptrdiff_t>(rng.below(a.size() + 1)), b[rng.below(b.size())]);
      s = join(a);
      break;
    }
    case 5:
    case 6: {  // a number replaced by a hostile one (twice as likely: the point of the exercise)
      const auto starts = number_starts(s);
      if (starts.empty()) break;
      const std::size_t at = starts[rng.below(starts.size())];
      std::size_t end = at + 1;
      while (end < s.size() && is_number_char(s[end])) ++end;
      s.replace(at, end - at, kHostileNumbers[rng.below(std::size(kHostileNumbers))]);
      break;
    }
    case 7: {  // a value replaced by one of another type
      const auto starts = value_starts(s);
      if (starts.empty()) break;
      const std::size_t at = starts[rng.below(starts.size())];
      std::size_t end = s.find('\n', at);
      if (end == std::string::npos) end = s.size();
      const std::size_t hash = s.find('#', at);
      if (hash < end && !rng.one_in(3)) end = hash;
      s.replace(at, end - at, kHostileValues[rng.below(std::size(kHostileValues))]);
      break;
    }
    case 8: {  // a line duplicated, or dropped
      auto a = lines_of(s);
      if (a.empty()) break;
      const std::size_t k = rng.below(a.size());
      if (rng.one_in(2))
        a.insert(a.begin() + static_cast<std::ptrdiff_t>(k), a[k]);
      else
        a.erase(a.begin() + static_cast<std::ptrdiff_t>(k));
      s = join(a);
      break;
    }
    case 9: {  // deep nesting (arrays or inline tables) at a value
      const auto starts = value_starts(s);
      const std::size_t at = starts.empty() ? rng.below(s.size() + 1) : starts[rng.below(starts.size())];
      const std::size_t depth = 1 + rng.below(rng.one_in(2) ? 16 : 2000);
      const bool table = rng.one_in(2);
      std::string nest;
      for (std::size_t k = 0; k < depth; ++k) nest += table ? "{a=" : "[";
      nest += "1";
      for (std::size_t k = 0; k < depth; ++k) nest += table ? "}" : "]";
      s.insert(at, nest + (starts.empty() ? "" : "\n#"));
      break;
    }
    default:  // truncated
      s.resize(rng.below(s.size() + 1));
      break;
  }
}

// ------------------------------------------------------------ corpus and findings
struct Options {
  long long runs = 1000;
  std::uint64_t seed = 1;
  double timeout_s = 10;
  std::size_t max_len = 1 << 16;
  fs::path findings = "fuzz-findings";
  bool quiet = false;
  std::vector<fs::path> paths;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<fs::path> files_under(const fs::path& p) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) return {p};
  if (!fs::is_directory(p, ec)) {
    std::fprintf(stderr, "regoseis_fuzz_parsers: no such file or folder: %s\n", p.c_str());
    std::exit(2);
  }
  for (const auto& e : fs::recursive_directory_iterator(p))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());  // a stable order: the same seed gives the same mutants
  return out;
}

Options parse_args(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "regoseis_fuzz_parsers: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    try {
      if (a == "--runs") o.runs = std::stoll(value());
      else if (a == "--seed") o.seed = std::stoull(value());
      else if (a == "--timeout-s") o.timeout_s = std::stod(value());
      else if (a == "--max-len") o.max_len = std::stoull(value());
      else if (a == "--findings") o.findings = value();
      else if (a == "--quiet") o.quiet = true;
      else if (a == "--help" || a == "-h") {
        std::printf("usage: regoseis_fuzz_parsers [--runs N] [--seed S] [--timeout-s T] [--findings DIR] "
                    "[--max-len BYTES] [--quiet] PATH...\n");
        std::exit(0);
      } else if (!a.empty() && a[0] == '-') {
        std::fprintf(stderr, "regoseis_fuzz_parsers: unknown option %s\n", a.c_str());
        std::exit(2);
      } else {
        o.paths.emplace_back(a);
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "regoseis_fuzz_parsers: bad value for %s\n", a.c_str());
      std::exit(2);
    }
  }
  if (o.paths.empty() || o.runs < 0 || !(o.timeout_s > 0)) {
    std::fprintf(stderr, "regoseis_fuzz_parsers: give at least one corpus folder or file (--help)\n");
    std::exit(2);
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse_args(argc, argv);
  std::snprintf(g_findings_dir, sizeof g_findings_dir, "%s", o.findings.c_str());
  const std::string crash = (o.findings / "crash-or-sanitizer-input").string();
  std::snprintf(g_crash_path, sizeof g_crash_path, "%s", crash.c_str());
  // Under a sanitizer its own handlers report a crash (and then call ours);
  // without one, ours save the input. An abort (assert, terminate) is ours in both.
  if (__sanitizer_set_death_callback) {
    __sanitizer_set_death_callback(save_input_unsafe);
  } else {
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, on_deadly_signal);
  }
  std::signal(SIGABRT, on_deadly_signal);

  // Inputs longer than any of ours only slow the search down (libFuzzer's -max_len).
  std::vector<std::string> corpus;
  std::vector<std::pair<fs::path, std::string>> replay;
  for (const auto& p : o.paths)
    for (const auto& f : files_under(p)) {
      std::string text = read_file(f);
      if (text.size() > o.max_len) continue;
      corpus.push_back(text);
      replay.emplace_back(f, std::move(text));
    }
  if (corpus.empty()) {
    std::fprintf(stderr, "regoseis_fuzz_parsers: the corpus is empty\n");
    return 2;
  }

  // The watchdog: an execution that takes longer than the limit is a hang.
  std::atomic<bool> done{false};
  std::thread watchdog([&] {
    const auto limit = static_cast<std::int64_t>(o.timeout_s * 1e9);
    while (!done.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const std::int64_t t0 = g_started_ns.load();
      if (t0 != 0 && now_ns() - t0 > limit) {
        const fs::path hang = o.findings / "hang-input";
        std::error_code ec;
        fs::create_directories(o.findings, ec);
        {
          std::lock_guard<std::mutex> lock(g_input_mutex);
          std::ofstream(hang, std::ios::binary) << g_input;
        }
        std::fprintf(stderr, "regoseis_fuzz_parsers: FINDING: an input ran longer than %g s (hang); written to %s\n",
                     o.timeout_s, hang.c_str());
        std::_Exit(1);
      }
    }
  });

  long long executions = 0, findings = 0;
  regoseis::fuzz::Tally tally;
  const auto run = [&](const std::string& input, const std::string& label) {
    {
      std::lock_guard<std::mutex> lock(g_input_mutex);
      g_input = input;
    }
    g_started_ns.store(now_ns());
    const auto finding = regoseis::fuzz::check_parsers(input, &tally);
    g_started_ns.store(0);
    ++executions;
    if (!finding) return;
    ++findings;
    std::error_code ec;
    fs::create_directories(o.findings, ec);
    const fs::path saved = o.findings / ("finding-" + std::to_string(findings));
    std::ofstream(saved, std::ios::binary) << input;
    std::fprintf(stderr, "FINDING (%s): %s\n  input written to %s\n", label.c_str(), finding->c_str(), saved.c_str());
  };

  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& [path, text] : replay) run(text, "corpus file " + path.string());
  SplitMix64 rng{o.seed};
  for (long long k = 0; k < o.runs; ++k) {
    std::string s = corpus[rng.below(corpus.size())];
    const std::size_t n = 1 + rng.below(4);
    for (std::size_t m = 0; m < n; ++m) mutate_once(s, corpus, rng);
    if (s.size() > o.max_len) s.resize(o.max_len);
    run(s, "mutant " + std::to_string(k) + " of seed " + std::to_string(o.seed));
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  done.store(true);
  watchdog.join();

  std::printf("regoseis_fuzz_parsers: %lld executions (%zu corpus files replayed, %lld mutants of seed %llu) "
              "in %.2f s, %.0f exec/s; %lld finding%s\n",
              executions, replay.size(), o.runs, static_cast<unsigned long long>(o.seed), elapsed,
              elapsed > 0 ? static_cast<double>(executions) / elapsed : 0.0, findings, findings == 1 ? "" : "s");
  std::printf("  accepted as valid: %lld by the scene parser, %lld by the sweep parser, %lld by the scenario parser\n",
              tally.accepted[0], tally.accepted[1], tally.accepted[2]);
  if (findings > 0) std::printf("  inputs in %s\n", o.findings.c_str());
  return findings > 0 ? 1 : 0;
}
