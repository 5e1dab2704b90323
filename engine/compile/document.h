// The scene document: the YAML tree after includes and --set overrides, every node carrying the
// file, line and column where its value was written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/compile/diagnostics.h"

namespace liftplan {

// Input limits. The reader refuses, with the location where a limit was passed, any input beyond
// them, so that no scene file, include or --set can exhaust memory, the stack or time.
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t{16} << 20;  // one file, 16 MiB
inline constexpr int kMaxIncludeDepth = 16;   // files along one chain of includes
inline constexpr int kMaxIncludes = 256;      // `include:` file names read in one document
inline constexpr int kMaxNestingDepth = 100;  // lists and mappings inside one another
inline constexpr std::size_t kMaxDocumentNodes = 1000000;  // values, after aliases and includes
inline constexpr std::size_t kMaxDocumentTextBytes = std::size_t{64} << 20;  // keys and scalars
inline constexpr int kMaxOverrides = 1000;  // --set options on one command line

class DocNode {
 public:
  enum class Kind { kNull, kScalar, kSequence, kMap };
  struct Entry;

  Kind kind = Kind::kNull;
  std::string scalar;          // kScalar
  std::vector<DocNode> items;  // kSequence
  std::vector<Entry> entries;  // kMap, in document order, keys unique
  SourceLoc loc;               // where the value starts

  bool IsMap() const { return kind == Kind::kMap; }
  bool IsSequence() const { return kind == Kind::kSequence; }
  bool IsScalar() const { return kind == Kind::kScalar; }
  bool IsNull() const { return kind == Kind::kNull; }
  // The value of `key`, or null. Logarithmic in the number of keys of an indexed mapping (see
  // IndexKeys), linear otherwise.
  const DocNode* Find(const std::string& key) const;
  DocNode* Find(const std::string& key);
  // Whether some key of the mapping starts with `prefix`.
  bool HasKeyWithPrefix(const std::string& prefix) const;
  // Appends an entry whose key the mapping does not hold yet, keeping the index.
  void Append(Entry entry);
  // Indexes the keys of a large mapping after `entries` was filled or changed in place. The
  // document layer indexes every mapping it builds; an index that no longer covers every entry
  // is not used.
  void IndexKeys();
  // "a mapping", "a list", "'abc'" or "nothing": what a message says was found. A long scalar is
  // shortened.
  std::string Describe() const;

 private:
  std::vector<std::uint32_t> by_key_;  // entry indices in key order; empty for small mappings
};

struct DocNode::Entry {
  std::string key;
  SourceLoc key_loc;
  DocNode value;
};

// A --set PATH=VALUE override, in command-line order.
struct Override {
  std::string text;  // "vessel.heel=3deg" as typed
};

// Reads a scene file, follows `include:` keys (paths relative to the including file; the
// including mapping overrides what it includes, mappings merging key by key; each file is read
// and parsed once however often it is included), then applies the overrides. Returns nothing and
// fills `diagnostics` on bad YAML, a second YAML document, a missing, cyclic or unreadable
// include, an input beyond the limits above, or an override whose path names nothing.
// `files`, when given, receives the path of every file read: the scene first, then each
// include once, in the order they were first read.
std::optional<DocNode> LoadDocument(const std::string& path, const std::vector<Override>& overrides,
                                    Diagnostics& diagnostics,
                                    std::vector<std::string>* files = nullptr);

// The same from text, for tests: `path` names the text in messages and anchors relative includes.
std::optional<DocNode> LoadDocumentFromString(const std::string& text, const std::string& path,
                                              const std::vector<Override>& overrides,
                                              Diagnostics& diagnostics);

}  // namespace liftplan
