// The scene document: the YAML tree after includes and --set overrides, every node carrying the
// file, line and column where its value was written.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compile/diagnostics.h"

namespace liftplan {

class DocNode {
 public:
  enum class Kind { kNull, kScalar, kSequence, kMap };
  struct Entry;

  Kind kind = Kind::kNull;
  std::string scalar;          // kScalar
  std::vector<DocNode> items;  // kSequence
  std::vector<Entry> entries;  // kMap, in document order
  SourceLoc loc;               // where the value starts

  bool IsMap() const { return kind == Kind::kMap; }
  bool IsSequence() const { return kind == Kind::kSequence; }
  bool IsScalar() const { return kind == Kind::kScalar; }
  bool IsNull() const { return kind == Kind::kNull; }
  const DocNode* Find(const std::string& key) const;
  DocNode* Find(const std::string& key);
  // "a mapping", "a list", "'abc'" or "nothing": what a message says was found.
  std::string Describe() const;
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
// including mapping overrides what it includes, mappings merging key by key), then applies the
// overrides. Returns nothing and fills `diagnostics` on bad YAML, a missing or cyclic include, or
// an override whose path names nothing.
std::optional<DocNode> LoadDocument(const std::string& path, const std::vector<Override>& overrides,
                                    Diagnostics& diagnostics);

// The same from text, for tests: `path` names the text in messages and anchors relative includes.
std::optional<DocNode> LoadDocumentFromString(const std::string& text, const std::string& path,
                                              const std::vector<Override>& overrides,
                                              Diagnostics& diagnostics);

}  // namespace liftplan
