#include "engine/compile/document.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "engine/compile/yaml_text.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;
using yaml_text::Budget;
using yaml_text::Mib;
using yaml_text::ParseText;

// Mappings with fewer keys are searched by a scan, which is faster there than an index.
constexpr std::size_t kIndexFrom = 16;
// Keys listed in a message about a path that names nothing.
constexpr std::size_t kKeysListed = 20;

// `overlay` wins over `base`; mappings merge key by key, anything else is replaced whole.
void MergeInto(DocNode& base, DocNode&& overlay) {
  if (!base.IsMap() || !overlay.IsMap()) {
    base = std::move(overlay);
    return;
  }
  for (DocNode::Entry& entry : overlay.entries) {
    if (DocNode* existing = base.Find(entry.key)) {
      MergeInto(*existing, std::move(entry.value));
    } else {
      base.Append(std::move(entry));
    }
  }
  base.loc = overlay.loc;
}

// Reads a whole scene file into `text`: only a regular file (never a folder, device or pipe,
// which is opened without blocking and refused) of at most kMaxSceneFileBytes.
bool ReadSceneFile(const std::string& path, const SourceLoc& from, std::string& text,
                   Diagnostics& diag) {
  const std::string what =
      std::string(from.line > 0 ? "include: " : "") + "cannot read scene file '" + path + "'";
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    diag.Error(from, what + (error == ENOENT ? ": no such file"
                                             : ": " + std::string(std::strerror(error))));
    return false;
  }
  struct stat st {};
  std::string refusal;
  if (::fstat(fd, &st) != 0) {
    refusal = ": " + std::string(std::strerror(errno));
  } else if (S_ISDIR(st.st_mode)) {
    refusal = ": it is a folder; expected a YAML file";
  } else if (!S_ISREG(st.st_mode)) {
    refusal = ": it is a device, pipe or socket; expected a regular YAML file";
  } else if (static_cast<std::uintmax_t>(st.st_size) > kMaxSceneFileBytes) {
    refusal = ": it holds " + std::to_string(st.st_size) + " bytes; expected at most " +
              Mib(kMaxSceneFileBytes);
  }
  if (refusal.empty()) {
    // Read to the end, which may differ from the size stat gave, but never past the limit.
    text.clear();
    char buffer[65536];
    for (;;) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        refusal = ": " + std::string(std::strerror(errno));
        break;
      }
      if (n == 0) break;
      if (text.size() + static_cast<std::size_t>(n) > kMaxSceneFileBytes) {
        refusal = ": it holds more than " + Mib(kMaxSceneFileBytes) + "; expected at most " +
                  Mib(kMaxSceneFileBytes);
        break;
      }
      text.append(buffer, static_cast<std::size_t>(n));
    }
  }
  ::close(fd);
  if (refusal.empty()) return true;
  diag.Error(from, what + refusal);
  return false;
}

// Counts the values in a tree and the bytes of its keys and scalars, as a Budget charges them.
void Measure(const DocNode& node, std::size_t& nodes, std::size_t& bytes) {
  ++nodes;
  bytes += node.scalar.size();
  for (const DocNode& item : node.items) Measure(item, nodes, bytes);
  for (const DocNode::Entry& e : node.entries) {
    ++nodes;
    bytes += e.key.size();
    Measure(e.value, nodes, bytes);
  }
}

class IncludeResolver {
 public:
  IncludeResolver(Budget& budget, Diagnostics& diag) : budget_(budget), diag_(diag) {}

  std::vector<std::string> files_read;  // every file read, once, in the order read

  bool ResolveFile(const std::string& path, const SourceLoc& from, DocNode& out) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
    const std::string key = ec ? path : canonical.string();
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      if (stack_[i] == key) {
        std::string chain;
        for (std::size_t k = i; k < stack_.size(); ++k) {
          chain += fs::path(stack_[k]).filename().string() + " -> ";
        }
        chain += fs::path(key).filename().string();
        diag_.Error(from, "include cycle: '" + path + "' is already being read (" + chain +
                              "); expected each file at most once along a chain of includes");
        return false;
      }
    }
    if (stack_.size() > static_cast<std::size_t>(kMaxIncludeDepth)) {
      diag_.Error(from, "include: '" + path + "' would be included " +
                            std::to_string(stack_.size()) +
                            " files deep; expected includes nested at most " +
                            std::to_string(kMaxIncludeDepth) + " deep");
      return false;
    }
    // A file included again is taken from the cache: read and parsed once.
    const auto cached = cache_.find(key);
    if (cached != cache_.end()) {
      if (!cached->second.ok) return false;  // its errors were reported where first included
      const std::string over = budget_.Charge(cached->second.nodes, cached->second.bytes);
      if (!over.empty()) {
        diag_.Error(from, "include: '" + path + "' grows the document to " + over +
                              "; expected at most " + std::to_string(kMaxDocumentNodes) +
                              " values and " + Mib(kMaxDocumentTextBytes) +
                              " of keys and scalars with every include expanded");
        return false;
      }
      out = cached->second.doc;
      return true;
    }
    std::string text;
    if (!ReadSceneFile(path, from, text, diag_)) return false;
    files_read.push_back(path);
    const bool ok = ResolveText(text, path, key, out);
    Cached& entry = cache_[key];
    entry.ok = ok;
    if (ok) {
      entry.doc = out;
      Measure(out, entry.nodes, entry.bytes);
    }
    return ok;
  }

  bool ResolveText(const std::string& text, const std::string& path, const std::string& key,
                   DocNode& out) {
    std::optional<DocNode> doc = ParseText(text, path, budget_, diag_);
    if (!doc) return false;
    stack_.push_back(key);
    const bool ok = Resolve(*doc, fs::path(path).parent_path());
    stack_.pop_back();
    out = std::move(*doc);
    return ok;
  }

 private:
  struct Cached {
    bool ok = false;
    DocNode doc;
    std::size_t nodes = 0, bytes = 0;
  };

  // Replaces every `include:` in `node` (depth first) by the included mappings.
  bool Resolve(DocNode& node, const fs::path& dir) {
    bool ok = true;
    if (node.IsSequence()) {
      for (DocNode& item : node.items) ok = Resolve(item, dir) && ok;
      return ok;
    }
    if (!node.IsMap()) return true;
    for (DocNode::Entry& entry : node.entries) {
      if (entry.key != "include") ok = Resolve(entry.value, dir) && ok;
    }
    const DocNode* include = node.Find("include");
    if (include == nullptr) return ok;

    std::vector<const DocNode*> files;
    if (include->IsScalar()) {
      files.push_back(include);
    } else if (include->IsSequence()) {
      for (const DocNode& item : include->items) files.push_back(&item);
    } else {
      diag_.Error(include->loc, "include: expected a file name or a list of file names, found " +
                                    include->Describe());
      return false;
    }
    DocNode merged;
    merged.kind = DocNode::Kind::kMap;
    merged.loc = node.loc;
    for (const DocNode* file : files) {
      if (!file->IsScalar() || file->scalar.empty()) {
        diag_.Error(file->loc, "include: expected a file name, found " + file->Describe());
        ok = false;
        continue;
      }
      if (++includes_ > kMaxIncludes) {
        diag_.Error(file->loc, "include: more than " + std::to_string(kMaxIncludes) +
                                   " included files in this scene; expected at most " +
                                   std::to_string(kMaxIncludes) +
                                   " (every file name under an include: counts)");
        return false;
      }
      DocNode included;
      const fs::path target = dir / file->scalar;
      if (!ResolveFile(target.lexically_normal().string(), file->loc, included)) {
        ok = false;
        continue;
      }
      if (!included.IsMap()) {
        diag_.Error(file->loc, "include: expected '" + file->scalar +
                                   "' to hold a mapping of keys, found " + included.Describe());
        ok = false;
        continue;
      }
      MergeInto(merged, std::move(included));
    }
    DocNode own;
    own.kind = DocNode::Kind::kMap;
    own.loc = node.loc;
    for (DocNode::Entry& entry : node.entries) {
      if (entry.key != "include") own.entries.push_back(std::move(entry));
    }
    own.IndexKeys();
    MergeInto(merged, std::move(own));
    node = std::move(merged);
    return ok;
  }

  Budget& budget_;
  Diagnostics& diag_;
  std::vector<std::string> stack_;
  std::map<std::string, Cached> cache_;  // by canonical path
  int includes_ = 0;
};

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::string current;
  for (char c : path) {
    if (c == '.') {
      parts.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  parts.push_back(current);
  return parts;
}

bool ParseIndex(const std::string& s, std::size_t& index) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  index = static_cast<std::size_t>(std::stoul(s));
  return true;
}

// The end of the longest run parts[i, end) that, joined by dots, is a key of `map` (its key in
// `key`), or 0. `rest` is the path from parts[i] on. A small mapping is scanned key by key; a
// large one is searched by a run that grows only while some key starts with it. Either way the
// cost follows the keys and the path once, not the path once per part.
std::size_t KeyRunEnd(const DocNode& map, const std::vector<std::string>& parts, std::size_t i,
                      std::string_view rest, std::string& key) {
  std::size_t end = 0;
  if (map.entries.size() < kIndexFrom) {
    for (const DocNode::Entry& e : map.entries) {
      const std::string& k = e.key;
      if (k.size() < key.size() || (end != 0 && k.size() == key.size())) continue;
      if (rest.compare(0, k.size(), k) != 0) continue;
      if (k.size() != rest.size() && (k.size() > rest.size() || rest[k.size()] != '.')) continue;
      key = k;
      end = i + 1 + static_cast<std::size_t>(std::count(k.begin(), k.end(), '.'));
    }
    return end;
  }
  std::string run = parts[i];
  std::size_t end_size = 0;
  for (std::size_t j = i + 1;; ++j) {
    if (map.Find(run) != nullptr) {
      end = j;
      end_size = run.size();
    }
    if (j == parts.size()) break;
    run += '.';
    if (!map.HasKeyWithPrefix(run)) break;
    run += parts[j];
  }
  run.resize(end_size);
  key = std::move(run);
  return end;
}

// Applies one --set. Names may contain dots ("crane.slew" under a plan step's `set:`), so at a
// mapping the longest run of path parts that names a key is taken first (KeyRunEnd).
bool ApplyOverride(DocNode& root, const Override& o, int ordinal, Budget& budget,
                   Diagnostics& diag) {
  const SourceLoc loc{"--set", ordinal, 1};
  const std::size_t eq = o.text.find('=');
  if (eq == std::string::npos || eq == 0) {
    diag.Error(loc, "expected PATH=VALUE such as 'vessel.heel=3deg', got '" + o.text + "'");
    return false;
  }
  const std::string path = o.text.substr(0, eq);
  const std::string value_text = o.text.substr(eq + 1);
  const SourceLoc value_loc{"--set", ordinal, static_cast<int>(eq) + 2};

  Diagnostics parse_diag;
  std::optional<DocNode> value = ParseText(value_text, "--set", budget, parse_diag);
  if (!value) {
    std::string why;
    if (!parse_diag.errors().empty()) why = ": " + parse_diag.errors()[0].message;
    diag.Error(value_loc,
               "expected a YAML value after '" + path + "=', got '" + value_text + "'" + why);
    return false;
  }
  // Every node of the value points at the value on the command line.
  std::vector<DocNode*> todo{&*value};
  while (!todo.empty()) {
    DocNode* n = todo.back();
    todo.pop_back();
    n->loc = value_loc;
    for (DocNode& item : n->items) todo.push_back(&item);
    for (DocNode::Entry& e : n->entries) {
      e.key_loc = value_loc;
      todo.push_back(&e.value);
    }
  }

  const std::vector<std::string> parts = SplitPath(path);
  std::vector<std::size_t> offset(parts.size(), 0);  // where each part starts in `path`
  for (std::size_t k = 1; k < parts.size(); ++k)
    offset[k] = offset[k - 1] + parts[k - 1].size() + 1;
  DocNode* node = &root;
  std::string walked;
  std::size_t i = 0;
  while (i < parts.size()) {
    if (node->IsSequence()) {
      std::size_t index = 0;
      if (!ParseIndex(parts[i], index) || index >= node->items.size()) {
        diag.Error(loc, "--set " + path + ": '" + (walked.empty() ? "<root>" : walked) +
                            "' is a list of " + std::to_string(node->items.size()) +
                            (node->items.size() == 1 ? " item" : " items") +
                            "; expected an index below " + std::to_string(node->items.size()) +
                            ", got '" + parts[i] + "'");
        return false;
      }
      node = &node->items[index];
      walked += (walked.empty() ? "" : ".") + parts[i];
      ++i;
      continue;
    }
    if (!node->IsMap()) {
      diag.Error(loc, "--set " + path + ": '" + walked + "' is " + node->Describe() +
                          ", which has no key '" + parts[i] + "'");
      return false;
    }
    std::string key;
    const std::size_t end =
        KeyRunEnd(*node, parts, i, std::string_view(path).substr(offset[i]), key);
    if (end != 0) {
      node = node->Find(key);
      walked += (walked.empty() ? "" : ".") + key;
      i = end;
      continue;
    }
    // A missing last key of an existing mapping is added: the compiler then checks it is a
    // known key. A missing key higher up names nothing.
    if (i + 1 == parts.size()) {
      // The new key is reported, if unknown, where it stands in the path.
      const SourceLoc key_loc{"--set", ordinal, static_cast<int>(eq - parts[i].size()) + 1};
      node->Append(DocNode::Entry{parts[i], key_loc, std::move(*value)});
      return true;
    }
    std::string keys;
    for (std::size_t k = 0; k < node->entries.size() && k < kKeysListed; ++k) {
      keys += (keys.empty() ? "" : ", ") + node->entries[k].key;
    }
    if (node->entries.size() > kKeysListed) {
      keys += " and " + std::to_string(node->entries.size() - kKeysListed) + " more";
    }
    diag.Error(loc, "--set " + path + ": '" + (walked.empty() ? "" : walked + ".") + parts[i] +
                        "' names nothing in the scene; expected one of the keys of '" +
                        (walked.empty() ? "<root>" : walked) +
                        "': " + (keys.empty() ? "none" : keys));
    return false;
  }
  *node = std::move(*value);
  return true;
}

std::optional<DocNode> Finish(DocNode doc, bool ok, const std::vector<Override>& overrides,
                              Budget& budget, Diagnostics& diag) {
  if (!ok) return std::nullopt;
  if (overrides.size() > static_cast<std::size_t>(kMaxOverrides)) {
    diag.Error(SourceLoc{"--set", kMaxOverrides + 1, 1},
               "more than " + std::to_string(kMaxOverrides) + " --set options (" +
                   std::to_string(overrides.size()) + "); expected at most " +
                   std::to_string(kMaxOverrides));
    return std::nullopt;
  }
  bool overrides_ok = true;
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    overrides_ok =
        ApplyOverride(doc, overrides[i], static_cast<int>(i) + 1, budget, diag) && overrides_ok;
  }
  if (!overrides_ok) return std::nullopt;
  return doc;
}

}  // namespace

const DocNode* DocNode::Find(const std::string& key) const {
  if (!by_key_.empty() && by_key_.size() == entries.size()) {
    const auto it = std::lower_bound(
        by_key_.begin(), by_key_.end(), key,
        [this](std::uint32_t i, const std::string& k) { return entries[i].key < k; });
    if (it != by_key_.end() && entries[*it].key == key) return &entries[*it].value;
    return nullptr;
  }
  for (const Entry& e : entries) {
    if (e.key == key) return &e.value;
  }
  return nullptr;
}

DocNode* DocNode::Find(const std::string& key) {
  return const_cast<DocNode*>(static_cast<const DocNode*>(this)->Find(key));
}

bool DocNode::HasKeyWithPrefix(const std::string& prefix) const {
  const auto starts = [&prefix](const std::string& k) {
    return k.compare(0, prefix.size(), prefix) == 0;
  };
  if (!by_key_.empty() && by_key_.size() == entries.size()) {
    const auto it = std::lower_bound(
        by_key_.begin(), by_key_.end(), prefix,
        [this](std::uint32_t i, const std::string& k) { return entries[i].key < k; });
    return it != by_key_.end() && starts(entries[*it].key);
  }
  for (const Entry& e : entries) {
    if (starts(e.key)) return true;
  }
  return false;
}

void DocNode::Append(Entry entry) {
  const bool indexed = !by_key_.empty() && by_key_.size() == entries.size();
  entries.push_back(std::move(entry));
  if (indexed) {
    const std::uint32_t added = static_cast<std::uint32_t>(entries.size() - 1);
    const auto it = std::lower_bound(
        by_key_.begin(), by_key_.end(), entries.back().key,
        [this](std::uint32_t i, const std::string& k) { return entries[i].key < k; });
    by_key_.insert(it, added);
  } else if (entries.size() >= kIndexFrom) {
    IndexKeys();
  }
}

void DocNode::IndexKeys() {
  by_key_.clear();
  if (entries.size() < kIndexFrom) return;
  by_key_.resize(entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) by_key_[i] = static_cast<std::uint32_t>(i);
  std::sort(by_key_.begin(), by_key_.end(),
            [this](std::uint32_t a, std::uint32_t b) { return entries[a].key < entries[b].key; });
}

std::string DocNode::Describe() const {
  constexpr std::size_t kShown = 60;
  switch (kind) {
    case Kind::kNull:
      return "nothing";
    case Kind::kScalar: {
      if (scalar.size() <= kShown + 20) return "'" + scalar + "'";
      std::size_t cut = kShown;
      while (cut > 0 && (static_cast<unsigned char>(scalar[cut]) & 0xC0) == 0x80) --cut;
      return "'" + scalar.substr(0, cut) + "...' (" + std::to_string(scalar.size()) +
             " characters)";
    }
    case Kind::kSequence:
      return "a list";
    case Kind::kMap:
      return "a mapping";
  }
  return "a value";
}

std::optional<DocNode> LoadDocument(const std::string& path, const std::vector<Override>& overrides,
                                    Diagnostics& diagnostics, std::vector<std::string>* files) {
  Budget budget;
  IncludeResolver resolver(budget, diagnostics);
  DocNode doc;
  const bool ok = resolver.ResolveFile(path, SourceLoc{path, 0, 0}, doc);
  if (files != nullptr) *files = resolver.files_read;
  return Finish(std::move(doc), ok, overrides, budget, diagnostics);
}

std::optional<DocNode> LoadDocumentFromString(const std::string& text, const std::string& path,
                                              const std::vector<Override>& overrides,
                                              Diagnostics& diagnostics) {
  Budget budget;
  IncludeResolver resolver(budget, diagnostics);
  DocNode doc;
  const bool ok = resolver.ResolveText(text, path, path, doc);
  return Finish(std::move(doc), ok, overrides, budget, diagnostics);
}

}  // namespace liftplan
