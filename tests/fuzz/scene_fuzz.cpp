// liftplan_fuzz: a deterministic mutation fuzzer over the scene reader, the compiler and --set.
//
// Seeds are the shipped scenes (scenes/*.yaml) and the include fixture
// tests/data/doc/doc_scene.yaml with the files it includes. Each case takes one seed, applies a few
// mutations at the byte level (flip, insert, delete, duplicate, splice from another seed) and at
// the YAML level (extreme numbers, huge strings, anchors and aliases, deep nesting, duplicate keys,
// document markers, includes of devices and folders), adds random --set PATH=VALUE overrides drawn
// from the seeds' paths, and runs what `liftplan check` runs: LoadDocumentFromString or
// LoadDocument, then CompileDocument and, for a scene that compiles, the check summaries.
//
// A finding is a crash (an ASan or UBSan abort, a signal), a case over the time budget, a
// failure without a diagnostic, a diagnostic without a line and column, a NaN or infinity in the
// check output, or a scene that compiles to different output twice. The case is then left in
// OUT/finding-SEED-CASE/ (its scene files, set.txt with one override a line, reason.txt) and the
// fuzzer exits 1. The same --seed gives the same cases; --case I runs case I alone.
#include <pthread.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "engine/compile/compiler.h"
#include "engine/compile/document.h"
#include "planner/output/summary.h"

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#endif

namespace liftplan {
namespace {

namespace fs = std::filesystem;

// splitmix64: the same numbers on every platform, unlike the <random> distributions.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // In [0, n); 0 for n == 0.
  std::size_t Below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(Next() % n); }
  bool OneIn(std::size_t n) { return Below(n) == 0; }
  template <typename T>
  const T& Pick(const std::vector<T>& v) {
    return v[Below(v.size())];
  }

 private:
  std::uint64_t state_;
};

struct File {
  std::string name;  // relative to the seed's folder
  std::string text;
};

// One seed: a scene and the files it includes, as they lie in `dir`.
struct Seed {
  fs::path dir;
  std::vector<File> files;  // files[0] is the scene
  bool includes = false;    // read from disk (LoadDocument) so that its includes resolve
};

struct Case {
  std::size_t seed = 0;
  std::vector<File> files;
  std::vector<std::string> sets;
};

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::vector<std::string> kExtremeValues = {"1e308",
                                                 "-1e308",
                                                 "1e309",
                                                 "-1e309",
                                                 "-0",
                                                 "0",
                                                 "nan",
                                                 ".nan",
                                                 "NaN",
                                                 "inf",
                                                 "-inf",
                                                 ".inf",
                                                 "-.inf",
                                                 "1e-320",
                                                 "4.9e-324",
                                                 "-1",
                                                 "1",
                                                 "999999999999",
                                                 "2147483648",
                                                 "-2147483649",
                                                 "9223372036854775808",
                                                 "0x10",
                                                 "1_000",
                                                 "~",
                                                 "null",
                                                 "true",
                                                 "''",
                                                 "\"\"",
                                                 "1e308 t",
                                                 "nan deg",
                                                 "inf m",
                                                 "-0 kg",
                                                 "1e-308 m/s",
                                                 "-1e308 N",
                                                 "5e8 N",
                                                 "45 deg",
                                                 "3 furlongs",
                                                 "1 m m",
                                                 "[]",
                                                 "{}",
                                                 "[1, 2]",
                                                 "[nan, inf, -inf]",
                                                 "[1e308, 1e308, 1e308]",
                                                 "{a: 1}",
                                                 "*a",
                                                 "&a x",
                                                 "!!str 5",
                                                 "!!binary AAAA",
                                                 "\"\\u0000\"",
                                                 "'\xff\xfe'",
                                                 "|\n  text",
                                                 ">-",
                                                 "? x",
                                                 "- 1",
                                                 "a: b: c",
                                                 "[[[[1]]]]",
                                                 "{include: /dev/zero}",
                                                 "{include: .}",
                                                 "{include: no_such_file.yaml}",
                                                 "{<<: *a}",
                                                 "'a\nb'"};

const std::string kSpecialBytes = ":[]{}-&*#\n \t\"'!|>%@`,?\\.0~";

std::string DeepNesting(Rng& rng) {
  static const std::vector<std::size_t> depths = {50, 99, 100, 101, 1000, 100000};
  const std::size_t d = rng.Pick(depths);
  if (rng.OneIn(2)) return std::string(d, '[') + "1" + std::string(d, ']');
  std::string s;
  for (std::size_t k = 0; k < d; ++k) s += "{a: ";
  return s + "1" + std::string(d, '}');
}

std::string HugeString(Rng& rng) {
  static const std::vector<std::size_t> sizes = {1000, 100000, 1000000};
  const std::string s(rng.Pick(sizes), "xy.:é"[rng.Below(5)]);
  return rng.OneIn(2) ? s : "\"" + s + "\"";
}

std::string ExtremeValue(Rng& rng) {
  switch (rng.Below(10)) {
    case 0:
      return DeepNesting(rng);
    case 1:
      return HugeString(rng);
    default:
      return rng.Pick(kExtremeValues);
  }
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// Lines that hold `key: value` (or `key:`), by index.
std::vector<std::size_t> KeyLines(const std::vector<std::string>& lines) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::size_t start = lines[i].find_first_not_of(" -");
    if (start == std::string::npos || lines[i][start] == '#') continue;
    const std::size_t colon = lines[i].find(':', start);
    if (colon != std::string::npos) out.push_back(i);
  }
  return out;
}

void SetValue(std::string& line, const std::string& value) {
  const std::size_t colon = line.find(':', line.find_first_not_of(" -"));
  line = line.substr(0, colon + 1) + " " + value;
}

// A mutation of the YAML structure, on lines.
void MutateYaml(std::string& text, Rng& rng) {
  std::vector<std::string> lines = Lines(text);
  if (lines.empty()) lines.push_back("");
  const std::vector<std::size_t> keys = KeyLines(lines);
  const auto any_key = [&]() -> std::size_t { return keys.empty() ? 0 : rng.Pick(keys); };
  switch (rng.Below(11)) {
    case 0:
    case 1:
    case 2:  // an extreme value
      SetValue(lines[any_key()], ExtremeValue(rng));
      break;
    case 3: {  // a number replaced where it stands (inside lists too)
      std::vector<std::size_t> digits;
      for (std::size_t i = 0; i < text.size(); ++i) {
        if (std::isdigit(static_cast<unsigned char>(text[i])) &&
            (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1])))) {
          digits.push_back(i);
        }
      }
      if (digits.empty()) break;
      const std::size_t at = rng.Pick(digits);
      std::size_t end = at;
      while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) ||
                                   text[end] == '.' || text[end] == 'e' || text[end] == '-')) {
        ++end;
      }
      text = text.substr(0, at) + rng.Pick(kExtremeValues) + text.substr(end);
      return;
    }
    case 4: {  // an anchor on one value, an alias of it on another (maybe inside itself)
      const std::size_t a = any_key(), b = any_key();
      std::string& la = lines[a];
      const std::size_t colon = la.find(':', la.find_first_not_of(" -"));
      la.insert(std::min(colon + 1, la.size()), " &a");
      SetValue(lines[b], rng.OneIn(3) ? "[*a]" : "*a");
      break;
    }
    case 5: {  // a duplicate key
      const std::size_t i = any_key();
      lines.insert(lines.begin() + static_cast<long>(i) + 1, lines[i]);
      break;
    }
    case 6: {  // a document marker
      static const std::vector<std::string> markers = {"---", "...", "--- x", "%YAML 1.2", "... #"};
      lines.insert(lines.begin() + static_cast<long>(rng.Below(lines.size() + 1)),
                   rng.Pick(markers));
      break;
    }
    case 7: {  // indentation moved by one or two, or a tab
      std::string& l = lines[rng.Below(lines.size())];
      switch (rng.Below(3)) {
        case 0:
          l.insert(0, rng.OneIn(2) ? " " : "  ");
          break;
        case 1:
          if (!l.empty() && l[0] == ' ') l.erase(0, 1);
          break;
        default:
          l.insert(0, "\t");
      }
      break;
    }
    case 8: {  // a merge key of an anchor, or of nothing
      const std::size_t i = any_key();
      const std::size_t indent = lines[i].find_first_not_of(' ');
      lines.insert(lines.begin() + static_cast<long>(i),
                   std::string(indent == std::string::npos ? 0 : indent, ' ') + "<<: *a");
      break;
    }
    case 9: {  // a block of lines duplicated, deleted or moved
      const std::size_t from = rng.Below(lines.size());
      const std::size_t n = std::min(lines.size() - from, 1 + rng.Below(8));
      std::vector<std::string> block(lines.begin() + static_cast<long>(from),
                                     lines.begin() + static_cast<long>(from + n));
      if (rng.OneIn(2))
        lines.erase(lines.begin() + static_cast<long>(from),
                    lines.begin() + static_cast<long>(from + n));
      const std::size_t to = rng.Below(lines.size() + 1);
      if (rng.OneIn(3) && !lines.empty()) break;
      lines.insert(lines.begin() + static_cast<long>(to), block.begin(), block.end());
      break;
    }
    default: {  // an include of something that is not a scene file, or of the scene itself
      static const std::vector<std::string> targets = {"/dev/zero",
                                                       "/dev/null",
                                                       ".",
                                                       "..",
                                                       "no_such.yaml",
                                                       "doc_crane.yaml",
                                                       "doc_scene.yaml",
                                                       "[doc_crane.yaml, doc_crane.yaml]",
                                                       "''",
                                                       "[]",
                                                       "{}"};
      const std::size_t i = any_key();
      const std::size_t indent = lines[i].find_first_not_of(' ');
      lines.insert(lines.begin() + static_cast<long>(i),
                   std::string(indent == std::string::npos ? 0 : indent, ' ') +
                       "include: " + rng.Pick(targets));
      break;
    }
  }
  text = Join(lines);
}

// A mutation of bytes; `other` is a random seed text to splice from.
void MutateBytes(std::string& text, const std::string& other, Rng& rng) {
  const std::size_t n = text.size();
  switch (rng.Below(5)) {
    case 0:  // flip a bit
      if (n > 0) text[rng.Below(n)] ^= static_cast<char>(1u << rng.Below(8));
      break;
    case 1: {  // insert special or random bytes
      std::string ins;
      for (std::size_t k = 1 + rng.Below(4); k > 0; --k) {
        ins += rng.OneIn(4) ? static_cast<char>(rng.Below(256))
                            : kSpecialBytes[rng.Below(kSpecialBytes.size())];
      }
      text.insert(rng.Below(n + 1), ins);
      break;
    }
    case 2: {  // delete a range
      if (n == 0) break;
      const std::size_t at = rng.Below(n);
      text.erase(at, 1 + rng.Below(std::min<std::size_t>(n - at, 64)));
      break;
    }
    case 3: {  // duplicate a range
      if (n == 0) break;
      const std::size_t at = rng.Below(n);
      const std::string range = text.substr(at, 1 + rng.Below(256));
      text.insert(rng.Below(n + 1), range);
      break;
    }
    default: {  // splice a range of another seed over a range of this one
      if (other.empty()) break;
      const std::size_t from = rng.Below(other.size());
      const std::string range = other.substr(from, 1 + rng.Below(512));
      const std::size_t at = rng.Below(n + 1);
      text.replace(at, std::min(n - at, rng.Below(512)), range);
      break;
    }
  }
}

// Every dotted path into a document, as --set takes it.
void CollectPaths(const DocNode& node, const std::string& prefix, std::vector<std::string>& out) {
  if (!prefix.empty()) out.push_back(prefix);
  const std::string dot = prefix.empty() ? "" : prefix + ".";
  for (std::size_t i = 0; i < node.items.size(); ++i) {
    CollectPaths(node.items[i], dot + std::to_string(i), out);
  }
  for (const DocNode::Entry& e : node.entries) CollectPaths(e.value, dot + e.key, out);
}

class Fuzzer {
 public:
  Fuzzer(std::vector<Seed> seeds, std::vector<std::string> paths, std::uint64_t seed, fs::path out)
      : seeds_(std::move(seeds)), paths_(std::move(paths)), seed_(seed), out_(std::move(out)) {}

  Case Make(std::size_t index) const {
    Rng rng(seed_ * 0x100000001B3ULL + index);
    Case c;
    c.seed = rng.Below(seeds_.size());
    c.files = seeds_[c.seed].files;
    const std::size_t mutations = rng.Below(5);  // none at times: the seed itself must pass
    for (std::size_t m = 0; m < mutations; ++m) {
      std::string& text = c.files[rng.Below(c.files.size())].text;
      const Seed& other = rng.Pick(seeds_);
      if (rng.OneIn(2)) {
        MutateYaml(text, rng);
      } else {
        MutateBytes(text, rng.Pick(other.files).text, rng);
      }
    }
    if (rng.OneIn(3)) {
      for (std::size_t k = 1 + rng.Below(3); k > 0; --k) {
        std::string path = rng.Pick(paths_);
        switch (rng.Below(6)) {
          case 0:
            path += ".x";
            break;
          case 1:
            path = path.substr(0, path.rfind('.') == std::string::npos ? 0 : path.rfind('.'));
            break;
          case 2:
            path += ".99";
            break;
          default:
            break;
        }
        std::string value = rng.OneIn(2) ? ExtremeValue(rng) : rng.Pick(paths_);
        std::replace(value.begin(), value.end(), '\n', ' ');
        c.sets.push_back(rng.OneIn(20) ? value : path + "=" + value);
      }
    }
    return c;
  }

  // Writes the case to OUT/current, the folder a finding is moved from.
  void Write(const Case& c) const {
    const fs::path dir = out_ / "current";
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir);
    for (const File& f : c.files) std::ofstream(dir / f.name, std::ios::binary) << f.text;
    std::ofstream sets(dir / "set.txt");
    for (const std::string& s : c.sets) sets << s << "\n";
  }

  // Runs one case: an empty string, or what is wrong.
  std::string Run(const Case& c, bool& compiled) const {
    const Seed& seed = seeds_[c.seed];
    std::vector<Override> overrides;
    for (const std::string& s : c.sets) overrides.push_back(Override{s});
    std::string first_json;
    for (int pass = 0; pass < 2; ++pass) {
      Diagnostics diag;
      std::optional<DocNode> doc =
          seed.includes
              ? LoadDocument((out_ / "current" / c.files[0].name).string(), overrides, diag)
              : LoadDocumentFromString(c.files[0].text, (seed.dir / c.files[0].name).string(),
                                       overrides, diag);
      std::optional<SceneModel> model;
      if (doc) model = CompileDocument(*doc, diag);
      if (!model) {
        compiled = false;
        if (diag.errors().empty()) return "the scene was refused without a diagnostic";
        for (const Diagnostic& d : diag.errors()) {
          if (d.loc.line <= 0 || d.loc.column <= 0) {
            return "a diagnostic without line and column: " + FormatDiagnostic(d);
          }
        }
        return "";
      }
      compiled = true;
      if (diag.HasErrors()) return "compiled, with diagnostics: " + diag.Format();
      const std::string text = CheckSummaryText(*model);
      const std::string json = CheckSummaryJson(*model);
      const std::string bad = NonFinite(json);
      if (!bad.empty()) return "check --json prints '" + bad + "'";
      if (pass == 0) {
        first_json = json;
      } else if (json != first_json) {
        return "the same scene compiled twice gives different check output";
      }
    }
    return "";
  }

  // Moves OUT/current to OUT/finding-SEED-CASE and notes why.
  fs::path Keep(std::size_t index, const std::string& reason) const {
    const fs::path to = out_ / ("finding-" + std::to_string(seed_) + "-" + std::to_string(index));
    std::error_code ec;
    fs::remove_all(to, ec);
    fs::rename(out_ / "current", to, ec);
    std::ofstream(to / "reason.txt") << reason << "\n";
    return to;
  }

  const fs::path& out() const { return out_; }
  std::uint64_t seed() const { return seed_; }

 private:
  // A bare nan or inf outside the JSON's strings, if any.
  static std::string NonFinite(const std::string& json) {
    bool in_string = false;
    for (std::size_t i = 0; i < json.size(); ++i) {
      const char ch = json[i];
      if (in_string) {
        if (ch == '\\') {
          ++i;
        } else if (ch == '"') {
          in_string = false;
        }
        continue;
      }
      if (ch == '"') {
        in_string = true;
        continue;
      }
      if (ch == 'n' || ch == 'i' || ch == 'N' || ch == 'I') {
        const std::string word = json.substr(i, 4);
        if (word.rfind("nan", 0) == 0 || word.rfind("inf", 0) == 0 || word.rfind("NaN", 0) == 0 ||
            word.rfind("Inf", 0) == 0) {
          return word;
        }
      }
    }
    return "";
  }

  std::vector<Seed> seeds_;
  std::vector<std::string> paths_;
  std::uint64_t seed_;
  fs::path out_;
};

// Where a crash leaves the case: written before each case, so that a signal handler (or the
// sanitizers' death callback) only renames a folder, which is async-signal-safe.
char g_current[4096];
char g_crash[4096];
std::atomic<bool> g_crash_kept{false};

void KeepCrash() {
  if (g_crash_kept.exchange(true)) return;
  if (std::rename(g_current, g_crash) == 0) {
    const char note[] = "\nliftplan_fuzz: the crashing input is in ";
    (void)!write(2, note, sizeof note - 1);
    (void)!write(2, g_crash, std::strlen(g_crash));
    (void)!write(2, "\n", 1);
  }
}

void OnSignal(int sig) {
  KeepCrash();
  signal(sig, SIG_DFL);
  raise(sig);
}

struct Options {
  std::uint64_t seed = 1;
  std::optional<std::size_t> cases;
  std::optional<double> seconds;
  std::optional<std::size_t> only;
  double budget = 2.0;
  fs::path out = "liftplan_fuzz_out";
  fs::path source = LIFTPLAN_SOURCE_DIR;
};

constexpr const char* kUsage =
    "usage: liftplan_fuzz [--seed N] [--cases N | --seconds S] [--case I] [--budget S]\n"
    "                     [--out DIR] [--source DIR]\n"
    "Mutates the shipped scenes and runs the scene reader, the compiler and the check summary\n"
    "on each case. Exit 0 when no case found anything, 1 on a finding (left in DIR), 2 on bad\n"
    "arguments.\n";

bool ParseOptions(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (i + 1 >= argc) return false;
    const std::string v = argv[++i];
    char* end = nullptr;
    if (a == "--seed") {
      o.seed = std::strtoull(v.c_str(), &end, 10);
    } else if (a == "--cases") {
      o.cases = std::strtoull(v.c_str(), &end, 10);
    } else if (a == "--case") {
      o.only = std::strtoull(v.c_str(), &end, 10);
    } else if (a == "--seconds") {
      o.seconds = std::strtod(v.c_str(), &end);
    } else if (a == "--budget") {
      o.budget = std::strtod(v.c_str(), &end);
    } else if (a == "--out") {
      o.out = v;
      continue;
    } else if (a == "--source") {
      o.source = v;
      continue;
    } else {
      return false;
    }
    if (end == nullptr || *end != '\0' || v.empty()) return false;
  }
  return !(o.cases && o.seconds) && o.budget > 0.0;
}

std::vector<Seed> LoadSeeds(const fs::path& source) {
  std::vector<Seed> seeds;
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(source / "scenes")) {
    if (e.path().extension() == ".yaml") scenes.push_back(e.path());
  }
  std::sort(scenes.begin(), scenes.end());
  for (const fs::path& p : scenes) {
    seeds.push_back(Seed{p.parent_path(), {File{p.filename().string(), ReadFile(p)}}, false});
  }
  const fs::path data = source / "tests" / "data" / "doc";
  Seed with_includes{data, {}, true};
  for (const char* name : {"doc_scene.yaml", "doc_crane.yaml", "doc_crane_heavy.yaml"}) {
    with_includes.files.push_back(File{name, ReadFile(data / name)});
  }
  seeds.push_back(with_includes);
  return seeds;
}

int Main(int argc, char** argv) {
  Options o;
  if (!ParseOptions(argc, argv, o)) {
    std::cerr << kUsage;
    return 2;
  }
  const std::vector<Seed> seeds = LoadSeeds(o.source);
  std::vector<std::string> paths;
  for (const Seed& s : seeds) {
    // Every seed compiles as it is, so that the mutations start from a valid scene.
    const std::string path = (s.dir / s.files[0].name).string();
    Diagnostics diag;
    std::optional<DocNode> doc = LoadDocument(path, {}, diag);
    if (!doc || !CompileDocument(*doc, diag)) {
      std::cerr << "liftplan_fuzz: seed " << path << " does not compile:\n" << diag.Format();
      return 2;
    }
    CollectPaths(*doc, "", paths);
  }
  fs::create_directories(o.out);
  Fuzzer fuzzer(seeds, paths, o.seed, o.out);

  // Crashes and hangs leave the case behind.
  std::snprintf(g_current, sizeof g_current, "%s", (o.out / "current").c_str());
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) signal(sig, OnSignal);
#if defined(__SANITIZE_ADDRESS__)
  __sanitizer_set_death_callback(KeepCrash);
#endif
  // The budget is the main thread's CPU time, so that a loaded machine does not make findings;
  // a case blocked in a call (a pipe, a device) is caught by wall time, at thirty times the
  // budget (a starved process on a loaded machine gets little CPU for seconds).
  using Clock = std::chrono::steady_clock;
  clockid_t cpu_clock{};
  pthread_getcpuclockid(pthread_self(), &cpu_clock);
  const auto cpu_ns = [cpu_clock] {
    timespec ts{};
    clock_gettime(cpu_clock, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
  };
  const auto wall_ns = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
        .count();
  };
  std::atomic<std::int64_t> started_cpu{-1}, started_wall{-1};
  std::atomic<bool> done{false};
  std::atomic<std::size_t> running{0};
  const auto budget_ns = static_cast<std::int64_t>(o.budget * 1e9);
  std::thread watchdog([&] {
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const std::int64_t cpu = started_cpu, wall = started_wall;
      if (cpu < 0 || wall < 0) continue;
      const bool over_cpu = cpu_ns() - cpu > budget_ns;
      if (!over_cpu && wall_ns() - wall <= 30 * budget_ns) continue;
      KeepCrash();
      std::cerr << "liftplan_fuzz: finding in case " << running << ": "
                << (over_cpu ? "it ran over the budget of " : "it blocked for thirty times ")
                << o.budget << " s\n  input: " << g_crash << "\n  replay: liftplan_fuzz --seed "
                << o.seed << " --case " << running << "\n";
      std::_Exit(1);
    }
  });

  const auto start = Clock::now();
  std::size_t cases = 0, compiled = 0, refused = 0;
  std::string finding;
  std::size_t finding_case = 0;
  for (std::size_t index = o.only.value_or(0);; ++index) {
    if (o.only && index != *o.only) break;
    if (!o.only) {
      if (o.seconds) {
        if (std::chrono::duration<double>(Clock::now() - start).count() >= *o.seconds) break;
      } else if (index >= o.cases.value_or(1000)) {
        break;
      }
    }
    const Case c = fuzzer.Make(index);
    fuzzer.Write(c);
    std::ofstream(o.out / "current" / "case.txt")
        << "--seed " << o.seed << " --case " << index << "\n";
    std::snprintf(
        g_crash, sizeof g_crash, "%s",
        (o.out / ("finding-" + std::to_string(o.seed) + "-" + std::to_string(index))).c_str());
    bool ok_compiled = false;
    running = index;
    started_wall = wall_ns();
    started_cpu = cpu_ns();
    const std::string what = fuzzer.Run(c, ok_compiled);
    const double took = static_cast<double>(cpu_ns() - started_cpu) * 1e-9;
    started_cpu = -1;
    started_wall = -1;
    ++cases;
    (ok_compiled ? compiled : refused) += 1;
    if (!what.empty() || took > o.budget) {
      finding = what.empty() ? "the case took " + std::to_string(took) + " s of CPU time" : what;
      finding_case = index;
      break;
    }
  }
  done = true;
  watchdog.join();
  std::cout << "liftplan_fuzz: seed " << o.seed << ": " << cases << " cases, " << compiled
            << " compiled, " << refused << " refused with located diagnostics, "
            << (finding.empty() ? 0 : 1) << " findings\n";
  if (finding.empty()) {
    std::error_code ec;
    fs::remove_all(o.out / "current", ec);
    return 0;
  }
  const fs::path kept = fuzzer.Keep(finding_case, finding);
  std::cerr << "liftplan_fuzz: finding in case " << finding_case << ": " << finding
            << "\n  input: " << kept.string() << "\n  replay: liftplan_fuzz --seed " << o.seed
            << " --case " << finding_case << "\n";
  return 1;
}

}  // namespace
}  // namespace liftplan

int main(int argc, char** argv) { return liftplan::Main(argc, argv); }
