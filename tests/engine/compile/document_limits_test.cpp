// Input limits of the scene reader: inputs found by mutation fuzzing that used to crash, hang or
// exhaust memory. Each one is now refused with exit code 2 and FILE:LINE:COLUMN: error: MESSAGE.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/compile/document.h"
#include "tests/test_support.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;

// A fresh temporary folder, removed with everything in it at the end of the test.
class TempFolder {
 public:
  TempFolder() {
    std::string t = (fs::temp_directory_path() / "liftplan_limits_test.XXXXXX").string();
    if (mkdtemp(t.data()) != nullptr) path_ = t;
  }
  ~TempFolder() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  // Writes `text` to NAME in the folder and gives its path.
  std::string Write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string Path(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// `liftplan check FILE` on TEXT written to a temporary file: the run, and the file's path.
struct CheckRun {
  CliRun run;
  std::string file;
};
CheckRun CheckText(const TempFolder& tmp, const std::string& text,
                   const std::vector<std::string>& sets = {}) {
  const std::string file = tmp.Write("scene.yaml", text);
  std::vector<std::string> args{"check", file};
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return CheckRun{Cli(args), file};
}

// The one error of a failed load, formatted.
std::string LoadError(const std::string& text, const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(Override{s});
  Diagnostics diag;
  EXPECT_FALSE(LoadDocumentFromString(text, "t.yaml", overrides, diag));
  EXPECT_EQ(diag.errors().size(), 1u) << diag.Format();
  return diag.Format();
}

constexpr const char* kOneError = "1 error; nothing was written\n";

// --- 1. aliases that name the value they stand in ---

TEST(AliasLimits, ASelfReferentialAliasIsRefusedWhereItStands) {
  TempFolder tmp;
  const CheckRun c = CheckText(tmp, "liftplan: 1\na: &a [*a]\n");
  EXPECT_EQ(c.run.code, 2);
  EXPECT_EQ(c.run.out, "");
  EXPECT_EQ(c.run.err, c.file +
                           ":2:8: error: alias '*a' stands inside the value it names (anchored "
                           "at line 2, column 4); expected an alias of a value that ends before "
                           "the alias\n" +
                           kOneError);
}

TEST(AliasLimits, ASelfReferentialAliasInAMappingIsRefused) {
  EXPECT_EQ(LoadError("top:\n  x: &m\n    y: 1\n    z: [1, {w: *m}]\n"),
            "t.yaml:4:16: error: alias '*m' stands inside the value it names (anchored at line "
            "2, column 6); expected an alias of a value that ends before the alias\n");
}

TEST(AliasLimits, ASelfReferentialAliasInASetValueIsRefused) {
  TempFolder tmp;
  const CheckRun c =
      CheckText(tmp, "liftplan: 1\nvessel: {heel: 1 deg}\n", {"vessel.heel=&a [*a]"});
  EXPECT_EQ(c.run.code, 2);
  EXPECT_EQ(c.run.err,
            "--set:1:13: error: expected a YAML value after 'vessel.heel=', got '&a [*a]': alias "
            "'*a' stands inside the value it names (anchored at line 1, column 1); expected an "
            "alias of a value that ends before the alias\n" +
                std::string(kOneError));
}

TEST(AliasLimits, AnAliasOfAFinishedValueIsACopy) {
  Diagnostics diag;
  std::optional<DocNode> doc =
      LoadDocumentFromString("a: &a [1, {b: 2}]\nc: [*a, *a]\n", "t.yaml", {}, diag);
  ASSERT_TRUE(doc) << diag.Format();
  const DocNode* c = doc->Find("c");
  ASSERT_EQ(c->items.size(), 2u);
  EXPECT_EQ(c->items[1].items[1].Find("b")->scalar, "2");
  // The copy points where the anchored value was written.
  EXPECT_EQ(c->items[1].loc.line, 1);
  EXPECT_EQ(c->items[1].loc.column, 4);
}

// --- 2. alias expansion ("billion laughs") ---

// Eight levels of ten aliases of the level below: under 1 kB that expands to 10^8 values.
std::string Laughs() {
  std::string text = "liftplan: 1\nl0: &l0 lol\n";
  for (int level = 1; level <= 8; ++level) {
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *l" : "*l") + std::to_string(level - 1);
    text += "]\n";
  }
  return text;
}

TEST(AliasLimits, ExpansionBeyondTheValueLimitIsRefusedAtTheAlias) {
  TempFolder tmp;
  const std::string text = Laughs();
  ASSERT_LT(text.size(), 1000u);
  const CheckRun c = CheckText(tmp, text);
  EXPECT_EQ(c.run.code, 2);
  // Level k is a list of 1 + 10 * (level k-1) values, charged once where it is read and once
  // for its anchored copy: 246,923 values up to the list of level 6, whose seventh alias of
  // level 5 (111,111 values) passes 10^6 (line 8, column 40).
  EXPECT_EQ(c.run.err, c.file +
                           ":8:40: error: alias '*l5' copies 111111 values, which grows the "
                           "document to more than 1000000 values; expected at most 1000000 "
                           "values and 64 MiB of keys and scalars once aliases are expanded\n" +
                           kOneError);
}

TEST(AliasLimits, ExpansionBeyondTheTextLimitIsRefusedAtTheAlias) {
  // One scalar of 1 MiB, copied 70 times, is 70 MiB of text.
  std::string text = "a: &big " + std::string(std::size_t{1} << 20, 'x') + "\nb: [";
  for (int k = 0; k < 70; ++k) text += (k ? ", *big" : "*big");
  text += "]\n";
  const std::string error = LoadError(text);
  EXPECT_EQ(error.rfind("t.yaml:2:", 0), 0u) << error;
  EXPECT_NE(error.find("alias '*big' copies 1 values, which grows the document to more than 64 "
                       "MiB of keys and scalars"),
            std::string::npos)
      << error;
}

TEST(AliasLimits, ADocumentOfTooManyPlainValuesIsRefused) {
  const std::string message =
      ": error: the document holds more than 1000000 values; expected at most 1000000 values "
      "(keys, scalars, lists and mappings, counting what aliases and includes copy) and 64 MiB of "
      "keys and scalars\n";
  // A flow list is counted before yaml-cpp reads it: its opener and 10^6 commas pass the limit
  // at the last comma, column 4 + 2 * 10^6.
  std::string flow = "a: [";
  for (std::size_t k = 0; k < kMaxDocumentNodes; ++k) flow += "1,";
  EXPECT_EQ(LoadError(flow + "1]\n"), "t.yaml:1:2000004" + message);
  // A block list as it is read: the root, key 'a', the list and 999,997 items fit.
  std::string block = "a:\n";
  for (std::size_t k = 0; k < kMaxDocumentNodes; ++k) block += "- 1\n";
  EXPECT_EQ(LoadError(block), "t.yaml:999999:3" + message);
}

// --- 3. files that are not regular files of bounded size ---

TEST(FileLimits, ADeviceAsTheSceneIsRefusedWithoutReadingIt) {
  const CliRun r = Cli({"check", "/dev/zero"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "/dev/zero: error: cannot read scene file '/dev/zero': it is a device, pipe or socket; "
            "expected a regular YAML file\n" +
                std::string(kOneError));
}

TEST(FileLimits, ADeviceIncludeIsRefusedAtTheInclude) {
  TempFolder tmp;
  const CheckRun c = CheckText(tmp, "liftplan: 1\nvessel:\n  include: /dev/zero\n");
  EXPECT_EQ(c.run.code, 2);
  EXPECT_EQ(c.run.err, c.file +
                           ":3:12: error: include: cannot read scene file '/dev/zero': it is a "
                           "device, pipe or socket; expected a regular YAML file\n" +
                           kOneError);
}

TEST(FileLimits, AFifoIncludeIsRefusedWithoutBlocking) {
  TempFolder tmp;
  ASSERT_EQ(mkfifo(tmp.Path("pipe.yaml").c_str(), 0600), 0);
  const CheckRun c = CheckText(tmp, "liftplan: 1\ninclude: pipe.yaml\n");
  EXPECT_EQ(c.run.code, 2);
  EXPECT_EQ(c.run.err,
            c.file + ":2:10: error: include: cannot read scene file '" + tmp.Path("pipe.yaml") +
                "': it is a device, pipe or socket; expected a regular YAML file\n" + kOneError);
}

TEST(FileLimits, AFolderIncludeIsRefused) {
  TempFolder tmp;
  fs::create_directory(tmp.Path("cranes"));
  const CheckRun c = CheckText(tmp, "liftplan: 1\ninclude: cranes\n");
  EXPECT_EQ(c.run.code, 2);
  EXPECT_EQ(c.run.err, c.file + ":2:10: error: include: cannot read scene file '" +
                           tmp.Path("cranes") + "': it is a folder; expected a YAML file\n" +
                           kOneError);
}

TEST(FileLimits, AFileAboveTheSizeLimitIsRefused) {
  TempFolder tmp;
  const std::string big = tmp.Write("big.yaml", "a: 1\n");
  fs::resize_file(big, kMaxSceneFileBytes + 1);  // sparse: costs no disk
  const CliRun r = Cli({"check", big});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, big + ": error: cannot read scene file '" + big +
                       "': it holds 16777217 bytes; expected at most 16 MiB\n" + kOneError);
  // A file of exactly the limit is read.
  fs::resize_file(big, kMaxSceneFileBytes);
  Diagnostics diag;
  EXPECT_FALSE(LoadDocument(big, {}, diag));  // NUL bytes are not YAML...
  ASSERT_FALSE(diag.errors().empty());
  EXPECT_EQ(diag.Format().find("cannot read"), std::string::npos) << diag.Format();  // ...but read
}

// --- 4. include fan-out, depth and count ---

TEST(IncludeLimits, AFileIncludedTenTimesAtEachOfEightLevelsIsReadOnce) {
  TempFolder tmp;
  tmp.Write("f8.yaml", "leaf: {x: 1}\n");
  for (int level = 7; level >= 0; --level) {
    std::string text = "include: [";
    for (int k = 0; k < 10; ++k) text += (k ? ", f" : "f") + std::to_string(level + 1) + ".yaml";
    text += "]\nlevel" + std::to_string(level) + ": " + std::to_string(level) + "\n";
    tmp.Write("f" + std::to_string(level) + ".yaml", text);
  }
  Diagnostics diag;
  std::optional<DocNode> doc = LoadDocument(tmp.Path("f0.yaml"), {}, diag);
  ASSERT_TRUE(doc) << diag.Format();
  // Every level's own key and the leaf, merged: 10^8 inclusions of the same keys give one each.
  ASSERT_EQ(doc->entries.size(), 9u);
  EXPECT_EQ(doc->Find("leaf")->Find("x")->scalar, "1");
  EXPECT_EQ(doc->Find("leaf")->Find("x")->loc.file, tmp.Path("f8.yaml"));
  EXPECT_EQ(doc->Find("level7")->scalar, "7");
}

TEST(IncludeLimits, IncludesNestedDeeperThanTheLimitAreRefused) {
  TempFolder tmp;
  for (int k = 0; k <= kMaxIncludeDepth + 1; ++k) {
    tmp.Write("c" + std::to_string(k) + ".yaml",
              "include: c" + std::to_string(k + 1) + ".yaml\nk" + std::to_string(k) + ": 1\n");
  }
  Diagnostics diag;
  EXPECT_FALSE(LoadDocument(tmp.Path("c0.yaml"), {}, diag));
  // c0 includes c1 (1 deep) ... c16 (16 deep); c16 including c17 is one too many.
  EXPECT_EQ(diag.Format(), tmp.Path("c16.yaml") + ":1:10: error: include: '" +
                               tmp.Path("c17.yaml") +
                               "' would be included 17 files deep; expected includes nested at "
                               "most 16 deep\n");
  // Sixteen deep is read.
  tmp.Write("c16.yaml", "k16: 1\n");
  diag = Diagnostics();
  std::optional<DocNode> doc = LoadDocument(tmp.Path("c0.yaml"), {}, diag);
  ASSERT_TRUE(doc) << diag.Format();
  EXPECT_EQ(doc->entries.size(), 17u);
}

TEST(IncludeLimits, MoreIncludesThanTheLimitAreRefusedAtTheFirstOneTooMany) {
  TempFolder tmp;
  tmp.Write("part.yaml", "x: 1\n");
  std::string text = "include:\n";
  for (int k = 0; k <= kMaxIncludes; ++k) text += "  - part.yaml\n";
  const CheckRun c = CheckText(tmp, text);
  EXPECT_EQ(c.run.code, 2);
  EXPECT_EQ(c.run.err, c.file +
                           ":258:5: error: include: more than 256 included files in this "
                           "scene; expected at most 256 (every file name under an include: "
                           "counts)\n" +
                           kOneError);
}

// --- 5. large inputs stay correct (their speed is in tests/benchmarks/document_benchmark) ---

TEST(LargeInputs, EveryKeyOfALargeMappingIsFoundAndDuplicatesAreNamed) {
  std::string text;
  const int n = 20000;
  for (int k = 0; k < n; ++k)
    text += "key" + std::to_string(k * 7919 % n) + ": " + std::to_string(k) + "\n";
  Diagnostics diag;
  std::optional<DocNode> doc = LoadDocumentFromString(text, "t.yaml", {}, diag);
  ASSERT_TRUE(doc) << diag.Format();
  for (int k = 0; k < n; ++k) {
    const DocNode* v = doc->Find("key" + std::to_string(k * 7919 % n));
    ASSERT_NE(v, nullptr) << k;
    EXPECT_EQ(v->scalar, std::to_string(k));
  }
  EXPECT_EQ(doc->Find("key20000"), nullptr);
  EXPECT_TRUE(doc->HasKeyWithPrefix("key1999"));
  EXPECT_FALSE(doc->HasKeyWithPrefix("key20000"));
  EXPECT_EQ(LoadError(text + "key5: again\n"),
            "t.yaml:20001:1: error: duplicate key 'key5' (first given at line " +
                std::to_string([] {
                  for (int k = 0;; ++k) {
                    if (k * 7919 % 20000 == 5) return k + 1;
                  }
                }()) +
                ")\n");
}

TEST(LargeInputs, SetAddsAndReplacesKeysOfALargeMapping) {
  std::string text = "m:\n";
  for (int k = 0; k < 1000; ++k)
    text += "  k" + std::to_string(k) + ": " + std::to_string(k) + "\n";
  text += "  a.b: dotted\n";
  Diagnostics diag;
  std::optional<DocNode> doc = LoadDocumentFromString(
      text, "t.yaml", {Override{"m.new=1"}, Override{"m.k500=x"}, Override{"m.a.b=y"}}, diag);
  ASSERT_TRUE(doc) << diag.Format();
  const DocNode* m = doc->Find("m");
  ASSERT_EQ(m->entries.size(), 1002u);
  EXPECT_EQ(m->Find("new")->scalar, "1");
  EXPECT_EQ(m->Find("k500")->scalar, "x");
  EXPECT_EQ(m->Find("a.b")->scalar, "y");
  EXPECT_EQ(m->Find("k999")->scalar, "999");
}

TEST(LargeInputs, ALongSetPathIsRefusedAtItsFirstMissingPart) {
  std::string path = "m";
  for (int k = 0; k < 50000; ++k) path += ".p";
  const std::string error = LoadError("m: {a: 1}\n", {path + "=1"});
  EXPECT_EQ(error.rfind("--set:1:1: error: --set m.p.p.p", 0), 0u);
  EXPECT_NE(error.find(": 'm.p' names nothing in the scene; expected one of the keys of 'm': a\n"),
            std::string::npos);
}

TEST(LargeInputs, ANameListInAMessageIsCapped) {
  std::string text;
  for (int k = 0; k < 30; ++k) text += "k" + std::to_string(k) + ": 1\n";
  EXPECT_EQ(LoadError(text, {"nope.x=1"}),
            "--set:1:1: error: --set nope.x: 'nope' names nothing in the scene; expected one of "
            "the keys of '<root>': k0, k1, k2, k3, k4, k5, k6, k7, k8, k9, k10, k11, k12, k13, "
            "k14, k15, k16, k17, k18, k19 and 10 more\n");
}

TEST(LargeInputs, MoreSetOptionsThanTheLimitAreRefused) {
  std::vector<std::string> sets(kMaxOverrides + 1, "a=2");
  EXPECT_EQ(LoadError("a: 1\n", sets),
            "--set:1001:1: error: more than 1000 --set options (1001); expected at most 1000\n");
  sets.pop_back();
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(Override{s});
  Diagnostics diag;
  EXPECT_TRUE(LoadDocumentFromString("a: 1\n", "t.yaml", overrides, diag)) << diag.Format();
}

TEST(LargeInputs, ALongScalarIsShortenedInMessages) {
  EXPECT_EQ(LoadError("a:\n  <<: " + std::string(200, 'y') + "\n"),
            "t.yaml:2:7: error: <<: expected an alias of a mapping such as '<<: *main_hook', found "
            "'" +
                std::string(60, 'y') + "...' (200 characters)\n");
}

// --- 6. a second YAML document ---

TEST(DocumentLimits, ASecondDocumentIsRefusedAtItsStart) {
  TempFolder tmp;
  const CheckRun c = CheckText(tmp, "liftplan: 1\n---\nvessel: {}\n");
  EXPECT_EQ(c.run.code, 2);
  EXPECT_EQ(c.run.err, c.file +
                           ":2:1: error: expected one YAML document, found a second one here "
                           "(after '---' or '...'); a scene is a single document: remove the "
                           "marker or what follows it\n" +
                           kOneError);
}

TEST(DocumentLimits, AnythingAfterTheDocumentEndIsRefused) {
  EXPECT_EQ(LoadError("a: 1\n...\n  b: 2\n"),
            "t.yaml:3:3: error: expected one YAML document, found a second one here (after '---' "
            "or '...'); a scene is a single document: remove the marker or what follows it\n");
  EXPECT_EQ(LoadError("a: 1\n---\n").rfind("t.yaml:2:1: error: expected one YAML document", 0), 0u);
}

TEST(DocumentLimits, ADocumentEndWithOnlyCommentsAfterItIsRead) {
  Diagnostics diag;
  std::optional<DocNode> doc =
      LoadDocumentFromString("---\na: 1\n...\n# the end\n", "t.yaml", {}, diag);
  ASSERT_TRUE(doc) << diag.Format();
  EXPECT_EQ(doc->Find("a")->scalar, "1");
}

// --- 7. nesting depth ---

// The flow nesting is counted before yaml-cpp reads the text: the 101st bracket is refused.
TEST(NestingLimits, AHundredThousandNestedListsAreRefusedAtTheFirstLevelTooDeep) {
  TempFolder tmp;
  const CheckRun c =
      CheckText(tmp, "liftplan: 1\na: " + std::string(100000, '[') + std::string(100000, ']'));
  EXPECT_EQ(c.run.code, 2);
  EXPECT_EQ(c.run.err, c.file +
                           ":2:104: error: lists and mappings nested deeper than 100 levels; "
                           "expected at most 100\n" +
                           kOneError);
}

TEST(NestingLimits, AHundredThousandNestedMappingsAreRefused) {
  EXPECT_EQ(LoadError(std::string(100000, '{')),
            "t.yaml:1:101: error: lists and mappings nested deeper than 100 levels; expected at "
            "most 100\n");
}

// Block nesting is counted as the document is read: the 101st level is refused.
TEST(NestingLimits, BlockMappingsNestedTooDeepAreRefused) {
  std::string text;
  for (int k = 0; k < 101; ++k) text += std::string(k, ' ') + "a:\n";
  text += std::string(101, ' ') + "a: 1\n";
  EXPECT_EQ(LoadError(text),
            "t.yaml:101:101: error: lists and mappings nested deeper than 100 "
            "levels; expected at most 100\n");
}

TEST(NestingLimits, AHundredLevelsAreRead) {
  Diagnostics diag;
  std::optional<DocNode> doc = LoadDocumentFromString(
      std::string(100, '[') + "1" + std::string(100, ']'), "t.yaml", {}, diag);
  ASSERT_TRUE(doc) << diag.Format();
  const DocNode* n = &*doc;
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(n->IsSequence());
    n = &n->items.at(0);
  }
  EXPECT_EQ(n->scalar, "1");
}

TEST(NestingLimits, AnAliasThatNestsTooDeepIsRefused) {
  const std::string deep = std::string(60, '[') + "1" + std::string(60, ']');
  EXPECT_EQ(LoadError("a: &d " + deep + "\nb: " + std::string(40, '[') + "*d" +
                      std::string(40, ']') + "\n"),
            "t.yaml:2:44: error: alias '*d' nests lists and mappings deeper than 100 levels; "
            "expected at most 100\n");
}

}  // namespace
}  // namespace liftplan
