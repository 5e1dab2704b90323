// The `vessel:` section: heel, trim, deck, hull, mesh, vertices and prescribed motion.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <string>
#include <utility>

#include "engine/base/numbers.h"
#include "engine/compile/detail_compiler.h"

namespace liftplan {
namespace detail {

namespace fs = std::filesystem;

void Compiler::ReadVertices(const DocNode* n, const std::string& what, std::vector<Vertex>& out) {
  if (n == nullptr) return;
  if (!n->IsMap()) {
    Error(n->loc,
          what + ": expected a mapping of vertex names to [x, y, z], found " + n->Describe());
    return;
  }
  for (const DocNode::Entry& e : n->entries) {
    if (!IsIdentifier(e.key)) {
      Error(e.key_loc, what + ": expected a vertex name, got " + Quote(e.key));
      continue;
    }
    Vertex v;
    v.name = e.key;
    // Kept when its position is bad (already reported), so that what names it finds it.
    ReadVector3(&e.value, Dimension::kLength, what + "." + e.key, v.p_B);
    out.push_back(v);
  }
}

void Compiler::ReadVessel(const DocNode* n) {
  if (n == nullptr) return;
  Vessel& v = model_.vessel;
  MapReader r(*this, n, "vessel");
  if (!r.valid()) return;
  v.loc = n->loc;
  if (const DocNode* x = r.Get("name")) ReadString(x, r.What("name"), v.name);
  if (const DocNode* x = r.Get("heel")) ReadAngleWithin(x, r.What("heel"), 30.0, v.heel);
  if (const DocNode* x = r.Get("trim")) ReadAngleWithin(x, r.What("trim"), 30.0, v.trim);
  if (const DocNode* x = r.Get("deck_height")) {
    ReadQuantity(x, Dimension::kLength, r.What("deck_height"), v.deck_height);
  }
  if (const DocNode* x = r.Get("hull")) {
    ReadHull(x, "vessel: hull", model_.vessel.deck_height, model_.vessel.hull_size,
             model_.vessel.hull_center);
  }
  if (const DocNode* x = r.Get("mesh")) {
    ReadMesh(x, r.What("mesh"), v.mesh);
    v.mesh_loc = x->loc;
  }
  ReadVertices(r.Get("vertices"), r.What("vertices"), v.vertices);
  if (const DocNode* x = r.Get("motion")) ReadMotion(x);
  r.Finish();
}

void Compiler::ReadAngleWithin(const DocNode* n, const std::string& what, double limit_deg,
                               double& out) {
  double a = 0.0;
  if (!ReadQuantity(n, Dimension::kAngle, what, a)) return;
  if (std::abs(a) > limit_deg * kPi / 180.0) {
    Error(n->loc, what + ": expected an angle within +/-" + std::to_string(int(limit_deg)) +
                      " deg, got " + Quote(n->scalar));
    return;
  }
  out = a;
}

void Compiler::ReadHull(const DocNode* n, const std::string& context, double deck_height,
                        Vector3d& size, Vector3d& center) {
  MapReader r(*this, n, context);
  if (!r.valid()) return;
  ReadPositive(r.Need("length", "a positive length such as '70 m'"), Dimension::kLength,
               r.What("length"), size.x());
  ReadPositive(r.Need("beam", "a positive length such as '32 m'"), Dimension::kLength,
               r.What("beam"), size.y());
  ReadPositive(r.Need("depth", "a positive length such as '6 m'"), Dimension::kLength,
               r.What("depth"), size.z());
  center = Vector3d(0.0, 0.0, deck_height - 0.5 * size.z());
  if (const DocNode* c = r.Get("center")) {
    ReadVector3(c, Dimension::kLength, r.What("center"), center);
  }
  r.Finish();
}

void Compiler::ReadMesh(const DocNode* n, const std::string& what, std::string& out) {
  std::string name;
  if (!ReadString(n, what, name)) return;
  const fs::path path = fs::path(n->loc.file).parent_path() / name;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    Error(n->loc, what + ": expected a mesh file (OBJ, STL or glTF), but " +
                      Quote(path.lexically_normal().string()) + " does not exist");
    return;
  }
  out = path.lexically_normal().string();
}

void Compiler::ReadMotion(const DocNode* n) {
  MapReader r(*this, n, "vessel: motion");
  if (!r.valid()) return;
  const DocNode* file = r.Need("file",
                               "a CSV time series of t, surge, sway, heave, roll, "
                               "pitch, yaw");
  r.Finish();
  std::string name;
  if (!ReadString(file, r.What("file"), name)) return;
  const fs::path path = (fs::path(file->loc.file).parent_path() / name).lexically_normal();
  std::ifstream in(path);
  if (!in) {
    Error(file->loc, r.What("file") + ": cannot read " + Quote(path.string()));
    return;
  }
  MotionSeries& m = model_.vessel.motion;
  m.file = path.string();
  ReadMotionCsv(in, m.file);
  model_.vessel.has_motion = !m.time.empty();
}

void Compiler::ReadMotionCsv(std::istream& in, const std::string& file) {
  static const char* kColumns[7] = {"t", "surge", "sway", "heave", "roll", "pitch", "yaw"};
  static const Dimension kDims[7] = {Dimension::kTime,   Dimension::kLength, Dimension::kLength,
                                     Dimension::kLength, Dimension::kAngle,  Dimension::kAngle,
                                     Dimension::kAngle};
  std::string line;
  int line_no = 0;
  double scale[7];
  bool have_header = false;
  MotionSeries& m = model_.vessel.motion;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::pair<std::string, int>> cells;  // text, 1-based column
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      std::string cell =
          line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      size_t lead = cell.find_first_not_of(" \t");
      size_t trail = cell.find_last_not_of(" \t");
      const int col = static_cast<int>(start + (lead == std::string::npos ? 0 : lead)) + 1;
      cells.emplace_back(lead == std::string::npos ? "" : cell.substr(lead, trail - lead + 1), col);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (cells.size() != 7) {
      Error(SourceLoc{file, line_no, 1},
            "expected 7 comma-separated columns (t, surge, sway, "
            "heave, roll, pitch, yaw), found " +
                std::to_string(cells.size()));
      return;
    }
    if (!have_header) {
      for (int i = 0; i < 7; ++i) {
        std::string head = cells[i].first;
        std::string unit;
        const size_t bracket = head.find('[');
        if (bracket != std::string::npos && head.back() == ']') {
          unit = head.substr(bracket + 1, head.size() - bracket - 2);
          head = head.substr(0, bracket);
        }
        if (head != kColumns[i]) {
          Error(SourceLoc{file, line_no, cells[i].second},
                "expected column " + std::to_string(i + 1) + " to be '" + kColumns[i] + "', got " +
                    Quote(cells[i].first));
          return;
        }
        scale[i] = 1.0;
        if (!unit.empty()) {
          const QuantityResult q = ParseQuantity("1 " + unit, kDims[i]);
          if (!q.ok) {
            Error(SourceLoc{file, line_no, cells[i].second},
                  std::string(kColumns[i]) + ": " + q.error);
            return;
          }
          scale[i] = q.value;
        }
      }
      have_header = true;
      continue;
    }
    std::array<double, 6> q{};
    double t = 0.0;
    for (int i = 0; i < 7; ++i) {
      const QuantityResult v = ParseQuantity(cells[i].first, Dimension::kDimensionless);
      if (!v.ok || cells[i].first.find_first_of("%") != std::string::npos) {
        Error(SourceLoc{file, line_no, cells[i].second},
              std::string(kColumns[i]) + ": expected a plain number, got " + Quote(cells[i].first));
        return;
      }
      const double si = v.value * scale[i];
      if (!(std::abs(si) <= MagnitudeLimit(kDims[i]))) {
        Error(SourceLoc{file, line_no, cells[i].second},
              std::string(kColumns[i]) + ": expected " + std::string(DimensionNoun(kDims[i])) +
                  " within +/-" + std::string(MagnitudeLimitText(kDims[i])) + ", got " +
                  Quote(cells[i].first));
        return;
      }
      (i == 0 ? t : q[i - 1]) = si;
    }
    if (!m.time.empty() && !(t > m.time.back())) {
      Error(SourceLoc{file, line_no, cells[0].second},
            "t: expected times that increase from row to row, got " + Quote(cells[0].first));
      return;
    }
    m.time.push_back(t);
    m.q.push_back(q);
  }
  if (m.time.size() < 2) {
    Error(SourceLoc{file, std::max(line_no, 1), 1},
          "expected a header and at least two rows of motion, found " +
              (have_header ? std::to_string(m.time.size()) + (m.time.size() == 1 ? " row" : " rows")
                           : std::string("no header")));
    m.time.clear();
    m.q.clear();
  }
}

int Compiler::AddBody(const DocNode& node, const std::string& name, const std::string& short_name,
                      int crane, BodyRole role, const std::string& context,
                      const SourceLoc& key_loc) {
  if (!IsIdentifier(short_name)) {
    Error(key_loc,
          context + ": expected a name (letters, digits, '_' or '-'), got " + Quote(short_name));
    rejected_bodies_.push_back(short_name);
    rejected_bodies_.push_back(name);
    return -1;
  }
  if (model_.FindBody(name) >= 0 || name == "vessel") {
    Error(key_loc, context + ": the name " + Quote(name) + " is already used by another body");
    return -1;
  }
  Body b;
  b.name = name;
  b.crane = crane;
  b.role = role;
  b.loc = key_loc;
  model_.bodies.push_back(b);
  body_decls_.push_back(BodyDecl{&node, context, short_name});
  return static_cast<int>(model_.bodies.size()) - 1;
}

void Compiler::DeclareBodies(const DocNode* n, int crane, BodyRole role,
                             const std::string& crane_context, const std::string& noun) {
  if (n == nullptr) return;
  if (!n->IsMap()) {
    Error(n->loc,
          crane_context + ": expected a mapping of " + noun + " names, found " + n->Describe());
    return;
  }
  for (const DocNode::Entry& e : n->entries) {
    const int b = AddBody(e.value, model_.cranes[crane].name + "." + e.key, e.key, crane, role,
                          crane_context + ", " + noun + " " + Quote(e.key), e.key_loc);
    if (b >= 0) {
      model_.cranes[crane].bodies.push_back(b);
      if (role == BodyRole::kHook) model_.cranes[crane].hooks.push_back(b);
    }
  }
}

void Compiler::AddRope(const DocNode& node, const std::string& name, const std::string& short_name,
                       int crane, Rope::Kind kind, const std::string& context,
                       const SourceLoc& key_loc) {
  if (!IsIdentifier(short_name)) {
    Error(key_loc, context + ": expected a name (letters, digits, '_' or '-')");
    return;
  }
  if (model_.FindRope(name) >= 0) {
    Error(key_loc, context + ": the name " + Quote(name) + " is already used by another rope");
    return;
  }
  Rope rope;
  rope.name = name;
  rope.kind = kind;
  rope.crane = crane;
  rope.loc = key_loc;
  if (kind == Rope::Kind::kGrommet) rope.parts = 2;
  model_.ropes.push_back(rope);
  rope_decls_.push_back(RopeDecl{&node, context, short_name});
}

}  // namespace detail
}  // namespace liftplan
