#include "compile/document.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace liftplan {
namespace {

namespace fs = std::filesystem;

SourceLoc LocOf(const YAML::Mark& mark, const std::string& file) {
  // yaml-cpp marks are 0-based; ours are 1-based. A null mark (-1) means the whole file.
  SourceLoc loc{file, 0, 0};
  if (mark.line >= 0) {
    loc.line = mark.line + 1;
    loc.column = mark.column + 1;
  }
  return loc;
}

// The YAML merge key, which yaml-cpp leaves as a plain key: `<<: *anchor` (or a list of
// anchors) supplies keys that the mapping itself does not give. Earlier anchors in a list win.
bool ApplyMergeKey(DocNode& map, Diagnostics& diag) {
  DocNode* merge = map.Find("<<");
  if (merge == nullptr) return true;
  std::vector<const DocNode*> sources;
  if (merge->IsMap()) {
    sources.push_back(merge);
  } else if (merge->IsSequence()) {
    for (const DocNode& item : merge->items) sources.push_back(&item);
  }
  for (const DocNode* source : sources) {
    if (!source->IsMap()) {
      diag.Error(source->loc,
                 "<<: expected an alias of a mapping such as '<<: *main_hook', found " +
                     source->Describe());
      return false;
    }
  }
  if (sources.empty()) {
    diag.Error(merge->loc, "<<: expected an alias of a mapping such as '<<: *main_hook', found " +
                               merge->Describe());
    return false;
  }
  DocNode merged;
  merged.kind = DocNode::Kind::kMap;
  merged.loc = map.loc;
  for (DocNode::Entry& e : map.entries) {
    if (e.key != "<<") merged.entries.push_back(e);
  }
  for (const DocNode* source : sources) {
    for (const DocNode::Entry& e : source->entries) {
      if (merged.Find(e.key) == nullptr) merged.entries.push_back(e);
    }
  }
  map = std::move(merged);
  return true;
}

bool Convert(const YAML::Node& node, const std::string& file, DocNode& out, Diagnostics& diag) {
  out.loc = LocOf(node.Mark(), file);
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      out.kind = DocNode::Kind::kNull;
      return true;
    case YAML::NodeType::Scalar:
      out.kind = DocNode::Kind::kScalar;
      out.scalar = node.Scalar();
      return true;
    case YAML::NodeType::Sequence: {
      out.kind = DocNode::Kind::kSequence;
      bool ok = true;
      for (const YAML::Node& item : node) {
        out.items.emplace_back();
        ok = Convert(item, file, out.items.back(), diag) && ok;
      }
      return ok;
    }
    case YAML::NodeType::Map: {
      out.kind = DocNode::Kind::kMap;
      bool ok = true;
      for (const auto& kv : node) {
        const SourceLoc key_loc = LocOf(kv.first.Mark(), file);
        if (!kv.first.IsScalar()) {
          diag.Error(key_loc, "expected a plain name as a mapping key, found a complex key");
          ok = false;
          continue;
        }
        const std::string key = kv.first.Scalar();
        if (const DocNode* first = out.Find(key)) {
          diag.Error(key_loc, "duplicate key '" + key + "' (first given at line " +
                                  std::to_string(first->loc.line) + ")");
          ok = false;
          continue;
        }
        DocNode::Entry entry;
        entry.key = key;
        entry.key_loc = key_loc;
        ok = Convert(kv.second, file, entry.value, diag) && ok;
        // A key with an empty value has no mark of its own: point at the key.
        if (entry.value.IsNull()) entry.value.loc = key_loc;
        out.entries.push_back(std::move(entry));
      }
      return ApplyMergeKey(out, diag) && ok;
    }
  }
  return false;
}

// A tab in the indentation of a line up to `last_line` (1-based), where YAML takes only spaces.
bool FindIndentTab(const std::string& text, int last_line, int& line, int& column) {
  std::istringstream in(text);
  std::string l;
  for (line = 1; line <= last_line && std::getline(in, l); ++line) {
    const size_t content = l.find_first_not_of(" \t");
    if (content == std::string::npos || l[content] == '#') continue;
    const size_t tab = l.find('\t');
    if (tab < content) {
      column = static_cast<int>(tab) + 1;
      return true;
    }
  }
  return false;
}

// The '[' or '{' still open where the parser gave up at (0-based) `stop_line`, `stop_column`:
// a scan that skips quoted text and comments and takes a bracket as an opener only where a flow
// collection can start.
bool FindUnclosedFlow(const std::string& text, int stop_line, int stop_column, char opener,
                      int& line, int& column) {
  struct Open {
    char c;
    int line, column;
  };
  std::vector<Open> stack;
  int ln = 0, col = 0;
  char quote = 0;
  bool comment = false;
  char previous = '\n';  // the last character that was not a space
  for (size_t i = 0; i < text.size(); ++i) {
    if (ln > stop_line || (ln == stop_line && col >= stop_column)) break;
    const char c = text[i];
    if (c == '\n') {
      ++ln;
      col = 0;
      comment = false;
      previous = '\n';
      continue;
    }
    const bool node_start = std::string("\n:,-[{").find(previous) != std::string::npos;
    if (comment) {
    } else if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '#' && (col == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      comment = true;
    } else if ((c == '"' || c == '\'') && node_start) {
      quote = c;
    } else if ((c == '[' || c == '{') && node_start) {
      stack.push_back(Open{c, ln, col});
    } else if ((c == ']' || c == '}') && !stack.empty()) {
      stack.pop_back();
    }
    if (c != ' ' && c != '\t') previous = c;
    ++col;
  }
  for (auto it = stack.rbegin(); it != stack.rend(); ++it) {
    if (it->c == opener) {
      line = it->line + 1;
      column = it->column + 1;
      return true;
    }
  }
  return false;
}

std::optional<DocNode> ParseText(const std::string& text, const std::string& file,
                                 Diagnostics& diag) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    const SourceLoc at = LocOf(e.mark, file);
    int line = 0, column = 0;
    if (FindIndentTab(text, at.line > 0 ? at.line : 1 << 30, line, column)) {
      diag.Error(SourceLoc{file, line, column},
                 "invalid YAML: expected spaces for indentation, found a tab");
      return std::nullopt;
    }
    const bool seq_flow = e.msg == YAML::ErrorMsg::END_OF_SEQ_FLOW;
    const bool map_flow = e.msg == YAML::ErrorMsg::END_OF_MAP_FLOW;
    if ((seq_flow || map_flow) && at.line > 0 &&
        FindUnclosedFlow(text, e.mark.line, e.mark.column, seq_flow ? '[' : '{', line, column)) {
      diag.Error(SourceLoc{file, line, column},
                 std::string("invalid YAML: expected '") + (seq_flow ? "]" : "}") +
                     "' to close the " + (seq_flow ? "list" : "mapping") +
                     " opened here, found none before line " + std::to_string(at.line) +
                     ", column " + std::to_string(at.column));
      return std::nullopt;
    }
    std::string hint;
    if (e.msg == YAML::ErrorMsg::END_OF_MAP || e.msg == YAML::ErrorMsg::END_OF_SEQ ||
        e.msg == YAML::ErrorMsg::MAP_VALUE || e.msg == YAML::ErrorMsg::BLOCK_ENTRY) {
      hint =
          "; check the indentation: the keys of one mapping, and the '-' items of one list, "
          "must start in the same column";
    }
    diag.Error(at, "invalid YAML: " + e.msg + hint);
    return std::nullopt;
  }
  DocNode out;
  if (!Convert(root, file, out, diag)) return std::nullopt;
  if (out.IsNull()) out.loc = SourceLoc{file, 1, 1};
  return out;
}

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
      base.entries.push_back(std::move(entry));
    }
  }
  base.loc = overlay.loc;
}

class IncludeResolver {
 public:
  explicit IncludeResolver(Diagnostics& diag) : diag_(diag) {}

  bool ResolveFile(const std::string& path, const SourceLoc& from, DocNode& out) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
    const std::string key = ec ? path : canonical.string();
    for (size_t i = 0; i < stack_.size(); ++i) {
      if (stack_[i] == key) {
        std::string chain;
        for (size_t k = i; k < stack_.size(); ++k) {
          chain += fs::path(stack_[k]).filename().string() + " -> ";
        }
        chain += fs::path(key).filename().string();
        diag_.Error(from, "include cycle: '" + path + "' is already being read (" + chain +
                              "); expected each file at most once along a chain of includes");
        return false;
      }
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      const bool include = from.line > 0;
      diag_.Error(from, std::string(include ? "include: " : "") + "cannot read scene file '" +
                            path + "'" + (fs::exists(path, ec) ? "" : ": no such file"));
      return false;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    return ResolveText(buffer.str(), path, key, out);
  }

  bool ResolveText(const std::string& text, const std::string& path, const std::string& key,
                   DocNode& out) {
    std::optional<DocNode> doc = ParseText(text, path, diag_);
    if (!doc) return false;
    stack_.push_back(key);
    const bool ok = Resolve(*doc, fs::path(path).parent_path());
    stack_.pop_back();
    out = std::move(*doc);
    return ok;
  }

 private:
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
    MergeInto(merged, std::move(own));
    node = std::move(merged);
    return ok;
  }

  Diagnostics& diag_;
  std::vector<std::string> stack_;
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

bool ParseIndex(const std::string& s, size_t& index) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  index = static_cast<size_t>(std::stoul(s));
  return true;
}

// Applies one --set. Names may contain dots ("crane.slew" under a plan step's `set:`), so at a
// mapping the longest run of path parts that names a key is taken first.
bool ApplyOverride(DocNode& root, const Override& o, int ordinal, Diagnostics& diag) {
  const SourceLoc loc{"--set", ordinal, 1};
  const size_t eq = o.text.find('=');
  if (eq == std::string::npos || eq == 0) {
    diag.Error(loc, "expected PATH=VALUE such as 'vessel.heel=3deg', got '" + o.text + "'");
    return false;
  }
  const std::string path = o.text.substr(0, eq);
  const std::string value_text = o.text.substr(eq + 1);
  const SourceLoc value_loc{"--set", ordinal, static_cast<int>(eq) + 2};

  Diagnostics parse_diag;
  std::optional<DocNode> value = ParseText(value_text, "--set", parse_diag);
  if (!value) {
    diag.Error(value_loc, "expected a YAML value after '" + path + "=', got '" + value_text + "'");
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
  DocNode* node = &root;
  std::string walked;
  size_t i = 0;
  while (i < parts.size()) {
    if (node->IsSequence()) {
      size_t index = 0;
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
    bool found = false;
    for (size_t j = parts.size(); j > i; --j) {
      std::string key = parts[i];
      for (size_t k = i + 1; k < j; ++k) key += "." + parts[k];
      if (DocNode* child = node->Find(key)) {
        node = child;
        walked += (walked.empty() ? "" : ".") + key;
        i = j;
        found = true;
        break;
      }
    }
    if (found) continue;
    // A missing last key of an existing mapping is added: the compiler then checks it is a
    // known key. A missing key higher up names nothing.
    if (i + 1 == parts.size()) {
      // The new key is reported, if unknown, where it stands in the path.
      const SourceLoc key_loc{"--set", ordinal, static_cast<int>(eq - parts[i].size()) + 1};
      node->entries.push_back(DocNode::Entry{parts[i], key_loc, std::move(*value)});
      return true;
    }
    std::string keys;
    for (const DocNode::Entry& e : node->entries) keys += (keys.empty() ? "" : ", ") + e.key;
    diag.Error(loc, "--set " + path + ": '" + (walked.empty() ? "" : walked + ".") + parts[i] +
                        "' names nothing in the scene; expected one of the keys of '" +
                        (walked.empty() ? "<root>" : walked) +
                        "': " + (keys.empty() ? "none" : keys));
    return false;
  }
  *node = std::move(*value);
  return true;
}

std::optional<DocNode> Finish(std::optional<DocNode> doc, bool ok,
                              const std::vector<Override>& overrides, Diagnostics& diag) {
  if (!ok || !doc) return std::nullopt;
  bool overrides_ok = true;
  for (size_t i = 0; i < overrides.size(); ++i) {
    overrides_ok = ApplyOverride(*doc, overrides[i], static_cast<int>(i) + 1, diag) && overrides_ok;
  }
  if (!overrides_ok) return std::nullopt;
  return doc;
}

}  // namespace

const DocNode* DocNode::Find(const std::string& key) const {
  for (const Entry& e : entries) {
    if (e.key == key) return &e.value;
  }
  return nullptr;
}

DocNode* DocNode::Find(const std::string& key) {
  for (Entry& e : entries) {
    if (e.key == key) return &e.value;
  }
  return nullptr;
}

std::string DocNode::Describe() const {
  switch (kind) {
    case Kind::kNull:
      return "nothing";
    case Kind::kScalar:
      return "'" + scalar + "'";
    case Kind::kSequence:
      return "a list";
    case Kind::kMap:
      return "a mapping";
  }
  return "a value";
}

std::optional<DocNode> LoadDocument(const std::string& path, const std::vector<Override>& overrides,
                                    Diagnostics& diagnostics) {
  IncludeResolver resolver(diagnostics);
  DocNode doc;
  const bool ok = resolver.ResolveFile(path, SourceLoc{path, 0, 0}, doc);
  return Finish(std::move(doc), ok, overrides, diagnostics);
}

std::optional<DocNode> LoadDocumentFromString(const std::string& text, const std::string& path,
                                              const std::vector<Override>& overrides,
                                              Diagnostics& diagnostics) {
  IncludeResolver resolver(diagnostics);
  DocNode doc;
  const bool ok = resolver.ResolveText(text, path, path, doc);
  return Finish(std::move(doc), ok, overrides, diagnostics);
}

}  // namespace liftplan
