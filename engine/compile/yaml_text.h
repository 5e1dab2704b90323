// Reading one YAML text into a DocNode tree within the reader's limits (document.h): the event
// handler that builds the tree, and the scans of the raw text that refuse what yaml-cpp would
// choke on or report badly. PRIVATE to the compile layer (document.cpp).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "engine/compile/diagnostics.h"
#include "engine/compile/document.h"

namespace liftplan {
namespace yaml_text {

// "N MiB".
std::string Mib(std::size_t bytes);

// What the document may still grow by: every value made while reading, by the text, by an alias
// that copies an anchored value or by an include, is charged here.
struct Budget {
  std::size_t nodes = 0;
  std::size_t bytes = 0;
  // An empty string when the charge fits, else what was exceeded.
  std::string Charge(std::size_t more_nodes, std::size_t more_bytes) {
    if (more_nodes > kMaxDocumentNodes - nodes) {
      return "more than " + std::to_string(kMaxDocumentNodes) + " values";
    }
    if (more_bytes > kMaxDocumentTextBytes - bytes) {
      return "more than " + Mib(kMaxDocumentTextBytes) + " of keys and scalars";
    }
    nodes += more_nodes;
    bytes += more_bytes;
    return "";
  }
};

// The tree of one YAML text, every value charged to `budget`; nullopt after an error in `diag`.
std::optional<DocNode> ParseText(const std::string& text, const std::string& file, Budget& budget,
                                 Diagnostics& diag);

}  // namespace yaml_text
}  // namespace liftplan
