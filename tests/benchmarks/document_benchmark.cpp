// Scene reader speed against input size: each benchmark runs a range of sizes and fits the
// complexity, which must stay linear or n log n (the reader once took seconds on 100,000 keys).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "engine/compile/compiler.h"
#include "engine/compile/document.h"

namespace liftplan {
namespace {

// A mapping of n keys, in no sorted order.
std::string ManyKeys(int n, const std::string& indent) {
  std::string text;
  for (int k = 0; k < n; ++k) {
    text += indent + "key" + std::to_string((k * 7919L) % n) + ": " + std::to_string(k) + "\n";
  }
  return text;
}

// Reading n top-level keys: duplicate checks and the key index.
void BM_LoadTopLevelKeys(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string text = ManyKeys(n, "");
  for (auto _ : state) {
    Diagnostics diag;
    std::optional<DocNode> doc = LoadDocumentFromString(text, "keys.yaml", {}, diag);
    if (!doc) state.SkipWithError("did not load");
    benchmark::DoNotOptimize(doc);
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_LoadTopLevelKeys)->RangeMultiplier(10)->Range(1000, 100000)->Complexity();

// `liftplan check` on a scene with n unknown top-level keys: the compiler names every one.
void BM_CompileTopLevelKeys(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string text = "liftplan: 1\n" + ManyKeys(n, "");
  for (auto _ : state) {
    Diagnostics diag;
    std::optional<DocNode> doc = LoadDocumentFromString(text, "keys.yaml", {}, diag);
    if (!doc || CompileDocument(*doc, diag)) state.SkipWithError("expected unknown keys");
    benchmark::DoNotOptimize(diag);
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_CompileTopLevelKeys)->RangeMultiplier(10)->Range(1000, 100000)->Complexity();

// An include of a mapping of n keys, merged under the including mapping's own n keys.
void BM_IncludeMerge(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  // The included keys come through a YAML merge key as well, which merges the same way.
  const std::string text =
      "base: &base\n" + ManyKeys(n, "  ") + "copy:\n  <<: *base\n" + ManyKeys(n / 2, "  ");
  for (auto _ : state) {
    Diagnostics diag;
    std::optional<DocNode> doc = LoadDocumentFromString(text, "merge.yaml", {}, diag);
    if (!doc) state.SkipWithError("did not load");
    benchmark::DoNotOptimize(doc);
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_IncludeMerge)->RangeMultiplier(10)->Range(1000, 100000)->Complexity();

// A --set path of n parts that names nothing after its first part.
void BM_SetLongPath(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string path = "m";
  for (int k = 0; k < n; ++k) path += ".p";
  const std::vector<Override> overrides{Override{path + "=1"}};
  for (auto _ : state) {
    Diagnostics diag;
    if (LoadDocumentFromString("m: {a: 1}\n", "set.yaml", overrides, diag)) {
      state.SkipWithError("expected an error");
    }
    benchmark::DoNotOptimize(diag);
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_SetLongPath)->RangeMultiplier(10)->Range(500, 50000)->Complexity();

// A --set path of n parts that is one key holding n - 1 dots.
void BM_SetDottedKey(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string key = "p";
  for (int k = 1; k < n; ++k) key += ".p";
  // An explicit key ('? '): YAML allows an implicit key of at most 1024 characters.
  const std::string text = "m:\n  ? '" + key + "'\n  : 0\n";
  const std::vector<Override> overrides{Override{"m." + key + "=1"}};
  for (auto _ : state) {
    Diagnostics diag;
    std::optional<DocNode> doc = LoadDocumentFromString(text, "set.yaml", overrides, diag);
    if (!doc || doc->Find("m")->Find(key)->scalar != "1") state.SkipWithError("not set");
    benchmark::DoNotOptimize(doc);
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_SetDottedKey)->RangeMultiplier(10)->Range(500, 50000)->Complexity();

// n --set options, each adding a key to a mapping of 10,000 keys: reading the mapping costs
// the same for every n, each --set next to nothing.
void BM_SetManyKeys(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string text = "m:\n" + ManyKeys(10000, "  ");
  std::vector<Override> overrides;
  for (int k = 0; k < n; ++k) overrides.push_back(Override{"m.new" + std::to_string(k) + "=1"});
  for (auto _ : state) {
    Diagnostics diag;
    std::optional<DocNode> doc = LoadDocumentFromString(text, "set.yaml", overrides, diag);
    if (!doc) state.SkipWithError("did not load");
    benchmark::DoNotOptimize(doc);
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_SetManyKeys)->RangeMultiplier(10)->Range(10, 1000)->Complexity();

// n aliases of a list of 100 values: each alias is a copy.
void BM_AliasCopies(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string text = "a: &a [";
  for (int k = 0; k < 100; ++k) text += (k ? ", " : "") + std::to_string(k);
  text += "]\nb: [";
  for (int k = 0; k < n; ++k) text += (k ? ", *a" : "*a");
  text += "]\n";
  for (auto _ : state) {
    Diagnostics diag;
    std::optional<DocNode> doc = LoadDocumentFromString(text, "alias.yaml", {}, diag);
    if (!doc) state.SkipWithError("did not load");
    benchmark::DoNotOptimize(doc);
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_AliasCopies)->RangeMultiplier(10)->Range(10, 1000)->Complexity();

}  // namespace
}  // namespace liftplan

BENCHMARK_MAIN();
