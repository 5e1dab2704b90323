#include "engine/compile/yaml_text.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <utility>

namespace liftplan {
namespace yaml_text {

std::string Mib(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

namespace {

SourceLoc LocOf(const YAML::Mark& mark, const std::string& file) {
  // yaml-cpp marks are 0-based; ours are 1-based. A null mark (-1) means the whole file.
  SourceLoc loc{file, 0, 0};
  if (mark.line >= 0) {
    loc.line = mark.line + 1;
    loc.column = mark.column + 1;
  }
  return loc;
}

std::string NestingTooDeep() {
  return "lists and mappings nested deeper than " + std::to_string(kMaxNestingDepth) +
         " levels; expected at most " + std::to_string(kMaxNestingDepth);
}

std::string TooManyValues(const std::string& over) {
  return "the document holds " + over + "; expected at most " + std::to_string(kMaxDocumentNodes) +
         " values (keys, scalars, lists and mappings, counting what aliases and includes copy) "
         "and " +
         Mib(kMaxDocumentTextBytes) + " of keys and scalars";
}

// Ends the parse of one text at a limit.
struct Stop {
  SourceLoc loc;
  std::string message;
};

// Builds the DocNode tree from the parser's events, so that aliases, depth and size are in our
// hands: an alias copies its anchored value (charged to the budget), an alias inside the value
// it names is refused, nesting deeper than kMaxNestingDepth stops the parse before yaml-cpp or
// any later pass recurses that deep. Keys are checked for duplicates as they come, and the YAML
// merge key `<<` is applied where its mapping ends.
class DocBuilder final : public YAML::EventHandler {
 public:
  DocBuilder(const std::string& file, Budget& budget, Diagnostics& diag)
      : file_(file), budget_(budget), diag_(diag) {
    stack_.reserve(kMaxNestingDepth);
  }

  bool ok() const { return ok_; }
  // The document, or null (at 1:1) for an empty text.
  DocNode TakeRoot() {
    if (!have_root_) root_.loc = SourceLoc{file_, 1, 1};
    return std::move(root_);
  }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnAnchor(const YAML::Mark&, const std::string& name) override { anchor_name_ = name; }

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    DocNode n;
    n.loc = LocOf(mark, file_);
    Leaf(std::move(n), anchor);
  }

  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    DocNode n;
    n.kind = DocNode::Kind::kScalar;
    n.scalar = value;
    n.loc = LocOf(mark, file_);
    Leaf(std::move(n), anchor);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const SourceLoc loc = LocOf(mark, file_);
    const Anchor& a = anchors_.at(anchor);
    if (a.open) {
      diag_.Error(loc, "alias '*" + a.name +
                           "' stands inside the value it names (anchored at line " +
                           std::to_string(a.loc.line) + ", column " + std::to_string(a.loc.column) +
                           "); expected an alias of a value that ends before the alias");
      ok_ = false;
      DocNode n;
      n.loc = loc;
      Charge(1, 0, loc);
      Add(std::move(n), 1, 0, 0);
      return;
    }
    if (stack_.size() + a.height > static_cast<std::size_t>(kMaxNestingDepth)) {
      throw Stop{loc, "alias '*" + a.name + "' nests lists and mappings deeper than " +
                          std::to_string(kMaxNestingDepth) + " levels; expected at most " +
                          std::to_string(kMaxNestingDepth)};
    }
    const std::string over = budget_.Charge(a.nodes, a.bytes);
    if (!over.empty()) {
      throw Stop{loc, "alias '*" + a.name + "' copies " + std::to_string(a.nodes) +
                          " values, which grows the document to " + over + "; expected at most " +
                          std::to_string(kMaxDocumentNodes) + " values and " +
                          Mib(kMaxDocumentTextBytes) +
                          " of keys and scalars once aliases are expanded"};
    }
    Add(DocNode(a.node), a.nodes, a.bytes, a.height);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(DocNode::Kind::kSequence, mark, anchor);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Open(DocNode::Kind::kMap, mark, anchor);
  }
  void OnMapEnd() override { Close(); }

 private:
  struct Frame {
    DocNode node;
    YAML::anchor_t anchor = 0;
    std::size_t nodes = 1;   // in this value, itself and keys included
    std::size_t bytes = 0;   // of its keys and scalars
    std::size_t height = 1;  // lists and mappings, this one included
    // A mapping: whether the next value is a key's value, that key, and each key given so far
    // with the line of its value.
    bool have_key = false;
    bool key_ok = false;
    std::string key;
    SourceLoc key_loc;
    std::unordered_map<std::string, int> lines;
  };
  struct Anchor {
    std::string name;
    SourceLoc loc;
    bool open = true;  // a list or mapping still being read
    DocNode node;
    std::size_t nodes = 0, bytes = 0, height = 0;
  };

  void Charge(std::size_t nodes, std::size_t bytes, const SourceLoc& loc) {
    const std::string over = budget_.Charge(nodes, bytes);
    if (!over.empty()) {
      throw Stop{loc, TooManyValues(over)};
    }
  }

  Anchor& NewAnchor(YAML::anchor_t anchor, const SourceLoc& loc) {
    Anchor& a = anchors_[anchor];
    a = Anchor{};
    a.name = anchor_name_;
    a.loc = loc;
    return a;
  }

  // An anchored value is kept as a copy for its aliases; the copy is charged too.
  void Keep(Anchor& a, const DocNode& node, std::size_t nodes, std::size_t bytes,
            std::size_t height) {
    Charge(nodes, bytes, node.loc);
    a.open = false;
    a.node = node;
    a.nodes = nodes;
    a.bytes = bytes;
    a.height = height;
  }

  void Leaf(DocNode&& n, YAML::anchor_t anchor) {
    const std::size_t bytes = n.scalar.size();
    Charge(1, bytes, n.loc);
    if (anchor != 0) Keep(NewAnchor(anchor, n.loc), n, 1, bytes, 0);
    Add(std::move(n), 1, bytes, 0);
  }

  void Open(DocNode::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    const SourceLoc loc = LocOf(mark, file_);
    if (stack_.size() >= static_cast<std::size_t>(kMaxNestingDepth)) {
      throw Stop{loc, NestingTooDeep()};
    }
    Charge(1, 0, loc);
    if (anchor != 0) NewAnchor(anchor, loc);
    stack_.emplace_back();
    Frame& f = stack_.back();
    f.node.kind = kind;
    f.node.loc = loc;
    f.anchor = anchor;
  }

  void Close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.node.IsMap()) {
      if (f.lines.count("<<") != 0) ApplyMergeKey(f);
      f.node.IndexKeys();
    }
    if (f.anchor != 0) Keep(anchors_.at(f.anchor), f.node, f.nodes, f.bytes, f.height);
    Add(std::move(f.node), f.nodes, f.bytes, f.height);
  }

  // A finished value goes to the list or mapping being read, or is the document.
  void Add(DocNode&& n, std::size_t nodes, std::size_t bytes, std::size_t height) {
    if (stack_.empty()) {
      root_ = std::move(n);
      have_root_ = true;
      return;
    }
    Frame& f = stack_.back();
    f.nodes += nodes;
    f.bytes += bytes;
    f.height = std::max(f.height, height + 1);
    if (f.node.IsSequence()) {
      f.node.items.push_back(std::move(n));
      return;
    }
    if (!f.have_key) {
      f.have_key = true;
      f.key_ok = false;
      f.key_loc = n.loc;
      if (!n.IsScalar()) {
        diag_.Error(n.loc, "expected a plain name as a mapping key, found a complex key");
        ok_ = false;
        return;
      }
      const auto first = f.lines.find(n.scalar);
      if (first != f.lines.end()) {
        diag_.Error(n.loc, "duplicate key '" + n.scalar + "' (first given at line " +
                               std::to_string(first->second) + ")");
        ok_ = false;
        return;
      }
      f.key = std::move(n.scalar);
      f.key_ok = true;
      return;
    }
    f.have_key = false;
    if (!f.key_ok) return;
    // A key with an empty value has no mark of its own: point at the key.
    if (n.IsNull()) n.loc = f.key_loc;
    f.lines.emplace(f.key, n.loc.line);
    f.node.entries.push_back(DocNode::Entry{std::move(f.key), f.key_loc, std::move(n)});
  }

  // The YAML merge key, which yaml-cpp leaves as a plain key: `<<: *anchor` (or a list of
  // anchors) supplies keys that the mapping itself does not give. Earlier anchors in a list win.
  void ApplyMergeKey(Frame& f) {
    std::vector<DocNode::Entry> own;
    own.reserve(f.node.entries.size());
    DocNode merge;
    for (DocNode::Entry& e : f.node.entries) {
      if (e.key == "<<") {
        merge = std::move(e.value);
      } else {
        own.push_back(std::move(e));
      }
    }
    std::vector<DocNode*> sources;
    if (merge.IsMap()) {
      sources.push_back(&merge);
    } else if (merge.IsSequence()) {
      for (DocNode& item : merge.items) sources.push_back(&item);
    }
    const std::string expected =
        "<<: expected an alias of a mapping such as '<<: *main_hook', found ";
    for (const DocNode* source : sources) {
      if (!source->IsMap()) {
        diag_.Error(source->loc, expected + source->Describe());
        ok_ = false;
        return;
      }
    }
    if (sources.empty()) {
      diag_.Error(merge.loc, expected + merge.Describe());
      ok_ = false;
      return;
    }
    f.lines.erase("<<");
    for (DocNode* source : sources) {
      for (DocNode::Entry& e : source->entries) {
        if (f.lines.emplace(e.key, e.value.loc.line).second) own.push_back(std::move(e));
      }
    }
    f.node.entries = std::move(own);
  }

  const std::string& file_;
  Budget& budget_;
  Diagnostics& diag_;
  std::vector<Frame> stack_;
  std::unordered_map<YAML::anchor_t, Anchor> anchors_;
  std::string anchor_name_;
  DocNode root_;
  bool have_root_ = false;
  bool ok_ = true;
};

// Stops at the start of a second document in the same text.
class SecondDocument final : public YAML::EventHandler {
 public:
  explicit SecondDocument(const std::string& file) : file_(file) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    throw Stop{LocOf(mark, file_),
               "expected one YAML document, found a second one here (after '---' or '...'); a "
               "scene is a single document: remove the marker or what follows it"};
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  const std::string& file_;
};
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

// A scan of the text before yaml-cpp reads it. yaml-cpp holds the tokens of a flow collection
// in memory until it can tell whether they start a key, which for `{{{{...` or a long one-line
// `[1, 2, ...]` is gigabytes before the first event: so flow nesting deeper than
// kMaxNestingDepth and more flow values than kMaxDocumentNodes are refused here, at the bracket
// or comma that passes the limit. The scan skips quoted text and comments and takes a bracket
// as an opener where a flow collection can start, as FindUnclosedFlow does.
bool FlowWithinLimits(const std::string& text, const std::string& file, Diagnostics& diag) {
  int depth = 0;
  std::size_t values = 0;
  int ln = 1, col = 0;
  char quote = 0;
  bool comment = false;
  char previous = '\n';  // the last character that was not a space
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    ++col;
    if (c == '\n') {
      ++ln;
      col = 0;
      comment = false;
      previous = '\n';
      continue;
    }
    const bool node_start = depth > 0 || std::strchr("\n:,-[{?", previous) != nullptr;
    if (comment) {
    } else if (quote != 0) {
      if (c == '\\' && quote == '"') {
        ++i;
        ++col;
      } else if (c == quote) {
        quote = 0;
      }
    } else if (c == '#' && (col == 1 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      comment = true;
    } else if ((c == '"' || c == '\'') && node_start) {
      quote = c;
    } else if ((c == '[' || c == '{') && node_start) {
      if (++depth > kMaxNestingDepth) {
        diag.Error(SourceLoc{file, ln, col}, NestingTooDeep());
        return false;
      }
      ++values;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (c == ',' && depth > 0) {
      ++values;
    }
    if (values > kMaxDocumentNodes) {
      diag.Error(SourceLoc{file, ln, col},
                 TooManyValues("more than " + std::to_string(kMaxDocumentNodes) + " values"));
      return false;
    }
    if (c != ' ' && c != '\t') previous = c;
  }
  return true;
}

}  // namespace

std::optional<DocNode> ParseText(const std::string& text, const std::string& file, Budget& budget,
                                 Diagnostics& diag) {
  if (!FlowWithinLimits(text, file, diag)) return std::nullopt;
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocBuilder builder(file, budget, diag);
  try {
    if (parser.HandleNextDocument(builder)) {
      SecondDocument second(file);
      parser.HandleNextDocument(second);
    }
  } catch (const Stop& stop) {
    diag.Error(stop.loc, stop.message);
    return std::nullopt;
  } catch (const YAML::Exception& e) {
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
  if (!builder.ok()) return std::nullopt;
  return builder.TakeRoot();
}

}  // namespace yaml_text
}  // namespace liftplan
