#include "compile/compiler.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>

#include "compile/units.h"

namespace liftplan {
namespace {

namespace fs = std::filesystem;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// ---------------------------------------------------------------------------------------------
// Small helpers

bool IsIdentifier(const std::string& s) {
  if (s.empty()) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (!alpha(s[0])) return false;
  for (char c : s) {
    if (!alpha(c) && !(c >= '0' && c <= '9') && c != '_' && c != '-') return false;
  }
  return true;
}

// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
// neighbouring letters ("hele" for "heel") each cost one.
int EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<int>> d(a.size() + 1, std::vector<int>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// "; did you mean 'mass'?" when a candidate is close, else "".
std::string Suggest(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = 1 << 30;
  const std::size_t allowed = std::max<std::size_t>(1, name.size() / 3);
  for (const std::string& c : candidates) {
    // The distance is at least the difference in length: a long name costs nothing.
    if (c.size() > name.size() + allowed || name.size() > c.size() + allowed) continue;
    const int d = EditDistance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  if (best.empty() || static_cast<std::size_t>(best_distance) > allowed) return "";
  return "; did you mean '" + best + "'?";
}

std::string PositiveNoun(Dimension d) {
  std::string noun(DimensionNoun(d));
  if (noun.rfind("an ", 0) == 0)
    noun = noun.substr(3);
  else if (noun.rfind("a ", 0) == 0)
    noun = noun.substr(2);
  return "a positive " + noun;
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// A mapping key read as a name where it was written (load charts, tuggers and supports are
// keyed by the names of what they apply to).
DocNode KeyAsNode(const DocNode::Entry& e) {
  DocNode n;
  n.kind = DocNode::Kind::kScalar;
  n.scalar = e.key;
  n.loc = e.key_loc;
  return n;
}

// In messages a crane part is just a body ("'crane.jib' is a body").
std::string RoleNoun(BodyRole role) {
  return role == BodyRole::kCranePart ? "body" : BodyRoleName(role);
}

// ---------------------------------------------------------------------------------------------
// The compiler

class Compiler;

// Reads one mapping: remembers which keys were asked for, so that Finish() can refuse the rest.
class MapReader {
 public:
  MapReader(Compiler& compiler, const DocNode* node, std::string context);
  bool valid() const { return valid_; }
  const DocNode* Get(const std::string& key);
  const DocNode* Need(const std::string& key, const std::string& expected);
  std::string What(const std::string& key) const { return context_ + ": " + key; }
  const std::string& context() const { return context_; }
  const DocNode& node() const { return *node_; }
  void Finish();

 private:
  Compiler& compiler_;
  const DocNode* node_;
  std::string context_;
  bool valid_ = false;
  std::vector<std::string> known_;
};

struct BodyDecl {
  const DocNode* node = nullptr;
  std::string context;  // "crane 'crane', body 'jib'"
  std::string short_name;
};

struct ActuatorDecl {
  const DocNode* node = nullptr;
  std::string context;
  std::string short_name;
};

struct RopeDecl {
  const DocNode* node = nullptr;
  std::string context;
  std::string short_name;
};

class Compiler {
 public:
  explicit Compiler(Diagnostics& diag) : diag_(diag) {}

  void Error(const SourceLoc& loc, std::string message) { diag_.Error(loc, std::move(message)); }

  std::optional<SceneModel> Run(const DocNode& root) {
    model_.file = root.loc.file;
    if (root.IsNull()) {
      Error(root.loc, "scene: expected a mapping of keys starting with 'liftplan: " +
                          std::to_string(kSceneFormatVersion) + "', found an empty file");
      return std::nullopt;
    }
    MapReader scene(*this, &root, "scene");
    if (!scene.valid()) return std::nullopt;
    ReadVersion(scene);
    if (const DocNode* n = scene.Get("name")) ReadString(n, scene.What("name"), model_.name);
    if (const DocNode* n = scene.Get("description")) {
      std::string ignored_text;  // free text for people; kept only in the file
      ReadString(n, scene.What("description"), ignored_text);
    }
    if (const DocNode* n = scene.Get("gravity")) {
      ReadPositive(n, Dimension::kAcceleration, scene.What("gravity"), model_.gravity);
    }
    ReadVessel(scene.Need("vessel", "the vessel: heel, trim, deck height"));

    // Declarations first, so that any section may name anything.
    const DocNode* cranes = scene.Get("cranes");
    const DocNode* loads = scene.Get("loads");
    const DocNode* rigging = scene.Get("rigging");
    const DocNode* tuggers = scene.Get("tuggers");
    const DocNode* plan = scene.Get("plan");
    if (const DocNode* checks = scene.Get("checks")) ReadChecks(checks);
    DeclareCranes(cranes);
    DeclareLoads(loads);
    DeclareRigging(rigging);
    DeclareTuggers(tuggers);
    scene.Finish();
    if (model_.bodies.empty() && !diag_.HasErrors()) {
      Error(root.loc, "scene: expected at least one crane body, hook or load, found none");
    }

    for (size_t i = 0; i < model_.bodies.size(); ++i) ReadBodyData(static_cast<int>(i));
    for (size_t i = 0; i < model_.actuators.size(); ++i) ReadActuator(static_cast<int>(i));
    for (size_t i = 0; i < model_.bodies.size(); ++i) ReadBodyCouplings(static_cast<int>(i));
    for (size_t i = 0; i < model_.ropes.size(); ++i) ReadRope(static_cast<int>(i));
    for (size_t i = 0; i < crane_nodes_.size(); ++i) {
      ReadControllers(static_cast<int>(i));
      ReadLoadCharts(static_cast<int>(i));
    }
    ReadPlan(plan);
    if (!diag_.HasErrors()) CheckPlanInForce();
    if (plan == nullptr && !diag_.HasErrors()) {
      Error(root.loc,
            "scene: missing key 'plan' (expected the list of lift steps that solve, sweep, "
            "simulate and report run, such as '- {name: lift, set: {crane.hoist: 20 m}}')");
    }
    if (diag_.HasErrors()) return std::nullopt;

    CheckActuatorUse();
    CheckDeterminacy();
    if (!diag_.HasErrors()) CheckEngineLimits();
    if (diag_.HasErrors()) return std::nullopt;
    return std::move(model_);
  }

  // --- Scalar readers. Each reports its own error and returns false on bad input.

  bool ReadString(const DocNode* n, const std::string& what, std::string& out) {
    if (n == nullptr) return false;
    if (!n->IsScalar()) {
      Error(n->loc, what + ": expected text, found " + n->Describe());
      return false;
    }
    out = n->scalar;
    return true;
  }

  bool ReadName(const DocNode* n, const std::string& what, std::string& out) {
    if (!ReadString(n, what, out)) return false;
    if (!IsIdentifier(out)) {
      Error(n->loc, what +
                        ": expected a name (letters, digits, '_' or '-', starting with a "
                        "letter), got " +
                        Quote(out));
      return false;
    }
    return true;
  }

  bool ReadQuantity(const DocNode* n, Dimension d, const std::string& what, double& out) {
    if (n == nullptr) return false;
    if (!n->IsScalar()) {
      Error(n->loc, what + ": expected " + std::string(DimensionNoun(d)) + " such as '" +
                        std::string(DimensionExample(d)) + "', found " + n->Describe());
      return false;
    }
    const QuantityResult q = ParseQuantity(n->scalar, d);
    if (!q.ok) {
      Error(n->loc, what + ": " + q.error);
      return false;
    }
    out = q.value;
    return true;
  }

  bool ReadPositive(const DocNode* n, Dimension d, const std::string& what, double& out) {
    double v = 0.0;
    if (!ReadQuantity(n, d, what, v)) return false;
    if (!(v > 0.0)) {
      Error(n->loc, what + ": expected " + PositiveNoun(d) + " such as '" +
                        std::string(DimensionExample(d)) + "', got " + Quote(n->scalar));
      return false;
    }
    out = v;
    return true;
  }

  bool ReadNonNegative(const DocNode* n, Dimension d, const std::string& what, double& out) {
    double v = 0.0;
    if (!ReadQuantity(n, d, what, v)) return false;
    if (v < 0.0) {
      Error(n->loc, what + ": expected " + std::string(DimensionNoun(d)) +
                        " of zero or more, got " + Quote(n->scalar));
      return false;
    }
    out = v;
    return true;
  }

  bool ReadInt(const DocNode* n, const std::string& what, int min, int max, int& out) {
    if (n == nullptr) return false;
    const std::string range =
        "a whole number from " + std::to_string(min) + " to " + std::to_string(max);
    if (!n->IsScalar()) {
      Error(n->loc, what + ": expected " + range + ", found " + n->Describe());
      return false;
    }
    const std::string& s = n->scalar;
    bool digits = !s.empty() && s.size() < 10;
    for (char c : s) digits = digits && c >= '0' && c <= '9';
    if (!digits || std::stol(s) < min || std::stol(s) > max) {
      Error(n->loc, what + ": expected " + range + ", got " + Quote(s));
      return false;
    }
    out = std::stoi(s);
    return true;
  }

  bool ReadVector3(const DocNode* n, Dimension d, const std::string& what, Vector3d& out) {
    if (n == nullptr) return false;
    if (!n->IsSequence() || n->items.size() != 3) {
      Error(n->loc,
            what + ": expected a list of three values [x, y, z] such as [0 m, 0 m, " +
                std::string(d == Dimension::kLength ? "10 m" : "1") + "], found " +
                (n->IsSequence() ? "a list of " + std::to_string(n->items.size()) : n->Describe()));
      return false;
    }
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      ok = ReadQuantity(&n->items[i], d, what + "[" + std::to_string(i) + "]", out[i]) && ok;
    }
    return ok;
  }

  bool ReadQuantityList(const DocNode* n, Dimension d, const std::string& what,
                        std::vector<double>& out) {
    if (n == nullptr) return false;
    if (!n->IsSequence() || n->items.empty()) {
      Error(n->loc, what + ": expected a non-empty list of values such as [" +
                        std::string(DimensionExample(d)) + "], found " + n->Describe());
      return false;
    }
    out.clear();
    bool ok = true;
    for (size_t i = 0; i < n->items.size(); ++i) {
      double v = 0.0;
      ok = ReadQuantity(&n->items[i], d, what + "[" + std::to_string(i) + "]", v) && ok;
      out.push_back(v);
    }
    return ok;
  }

  bool CheckIncreasing(const DocNode* n, const std::string& what, const std::vector<double>& v) {
    for (size_t i = 1; i < v.size(); ++i) {
      if (!(v[i] > v[i - 1])) {
        Error(n->items[i].loc, what + ": expected values that increase along the list, got " +
                                   Quote(n->items[i].scalar) + " after " +
                                   Quote(n->items[i - 1].scalar));
        return false;
      }
    }
    return true;
  }

 private:
  // --- Name lookup

  std::vector<std::string> BodyCandidates(int crane) const {
    std::vector<std::string> out{"vessel"};
    for (const Body& b : model_.bodies) {
      out.push_back(b.name);
      if (crane >= 0 && b.crane == crane)
        out.push_back(body_decls_[&b - model_.bodies.data()].short_name);
    }
    return out;
  }

  template <typename T, typename Decl>
  int LookUp(const std::vector<T>& items, const std::vector<Decl>& decls, int crane,
             const std::string& name, std::vector<std::string>& candidates) const {
    int found = -1;
    for (size_t i = 0; i < items.size(); ++i) {
      const bool same_crane = crane >= 0 && items[i].crane == crane;
      if (same_crane && decls[i].short_name == name) return static_cast<int>(i);
      if (items[i].name == name) found = static_cast<int>(i);
    }
    if (found >= 0) return found;
    for (size_t i = 0; i < items.size(); ++i) {
      candidates.push_back(items[i].name);
      if (crane >= 0 && items[i].crane == crane) candidates.push_back(decls[i].short_name);
    }
    return -1;
  }

  // A body named in crane `crane` (or globally when -1): short names first within the crane.
  bool ResolveBody(const DocNode* n, int crane, const std::string& what, bool allow_vessel,
                   int& out) {
    std::string name;
    if (!ReadString(n, what, name)) return false;
    if (name == "vessel") {
      if (allow_vessel) {
        out = kVessel;
        return true;
      }
      Error(n->loc, what + ": expected a body, got 'vessel', which is not allowed here");
      return false;
    }
    std::vector<std::string> candidates;
    if (allow_vessel) candidates.push_back("vessel");
    const int i = LookUp(model_.bodies, body_decls_, crane, name, candidates);
    if (i < 0) {
      // A body whose bad name was reported where it is declared is not "unknown" again.
      if (std::find(rejected_bodies_.begin(), rejected_bodies_.end(), name) ==
          rejected_bodies_.end()) {
        Error(n->loc, what + ": unknown body " + Quote(name) + Suggest(name, candidates));
      }
      return false;
    }
    out = i;
    return true;
  }

  bool ResolveActuator(const DocNode* n, int crane, const std::string& what, int& out) {
    std::string name;
    if (!ReadString(n, what, name)) return false;
    std::vector<std::string> candidates;
    const int i = LookUp(model_.actuators, actuator_decls_, crane, name, candidates);
    if (i < 0) {
      Error(n->loc, what + ": unknown actuator " + Quote(name) + Suggest(name, candidates));
      return false;
    }
    out = i;
    return true;
  }

  bool ResolveRope(const DocNode* n, int crane, const std::string& what, int& out) {
    std::string name;
    if (!ReadString(n, what, name)) return false;
    std::vector<std::string> candidates;
    const int i = LookUp(model_.ropes, rope_decls_, crane, name, candidates);
    if (i < 0) {
      Error(n->loc,
            what + ": unknown rope, sling or tugger " + Quote(name) + Suggest(name, candidates));
      return false;
    }
    out = i;
    return true;
  }

  const std::vector<Vertex>& VerticesOf(int body) const {
    return body == kVessel ? model_.vessel.vertices : model_.bodies[body].vertices;
  }
  std::string BodyName(int body) const {
    return body == kVessel ? std::string("vessel") : model_.bodies[body].name;
  }

  bool ResolveVertex(const DocNode* n, int body, const std::string& what, int& out) {
    std::string name;
    if (!ReadString(n, what, name)) return false;
    const std::vector<Vertex>& vertices = VerticesOf(body);
    std::vector<std::string> candidates;
    for (size_t i = 0; i < vertices.size(); ++i) {
      if (vertices[i].name == name) {
        out = static_cast<int>(i);
        return true;
      }
      candidates.push_back(vertices[i].name);
    }
    Error(n->loc, what + ": " + BodyName(body) + " has no vertex " + Quote(name) +
                      Suggest(name, candidates));
    return false;
  }

  bool ResolveSheave(const DocNode* n, int body, const std::string& what, int& out) {
    std::string name;
    if (!ReadString(n, what, name)) return false;
    if (body == kVessel) {
      Error(n->loc, what + ": the vessel carries no sheaves; put the sheave on a body");
      return false;
    }
    std::vector<std::string> candidates;
    const std::vector<Sheave>& sheaves = model_.bodies[body].sheaves;
    for (size_t i = 0; i < sheaves.size(); ++i) {
      if (sheaves[i].name == name) {
        out = static_cast<int>(i);
        return true;
      }
      candidates.push_back(sheaves[i].name);
    }
    Error(n->loc, what + ": " + BodyName(body) + " has no sheave " + Quote(name) +
                      Suggest(name, candidates));
    return false;
  }

  // {body: NAME, vertex: NAME}
  bool ReadBodyVertex(const DocNode* n, int crane, const std::string& what, bool allow_vessel,
                      int& body, int& vertex) {
    MapReader r(*this, n, what);
    if (!r.valid()) return false;
    bool ok =
        ResolveBody(r.Need("body", "the body name"), crane, r.What("body"), allow_vessel, body);
    const DocNode* v = r.Need("vertex", "a vertex of that body");
    r.Finish();
    if (!ok || v == nullptr) return false;
    return ResolveVertex(v, body, r.What("vertex"), vertex);
  }

  // --- Sections

  void ReadVersion(MapReader& scene) {
    const DocNode* n = scene.Need("liftplan", "the scene format version, 'liftplan: 1'");
    if (n == nullptr) return;
    const std::string& s = n->scalar;
    const bool digits = n->IsScalar() && !s.empty() && s.size() < 10 &&
                        s.find_first_not_of("0123456789") == std::string::npos;
    if (!digits || std::stol(s) != kSceneFormatVersion) {
      Error(n->loc, "scene: liftplan: expected format version " +
                        std::to_string(kSceneFormatVersion) + ", got " + n->Describe());
    }
  }

  void ReadVertices(const DocNode* n, const std::string& what, std::vector<Vertex>& out) {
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

  void ReadVessel(const DocNode* n) {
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
    if (const DocNode* x = r.Get("hull")) ReadHull(x);
    if (const DocNode* x = r.Get("mesh")) {
      ReadMesh(x, r.What("mesh"), v.mesh);
      v.mesh_loc = x->loc;
    }
    ReadVertices(r.Get("vertices"), r.What("vertices"), v.vertices);
    if (const DocNode* x = r.Get("motion")) ReadMotion(x);
    r.Finish();
  }

  void ReadAngleWithin(const DocNode* n, const std::string& what, double limit_deg, double& out) {
    double a = 0.0;
    if (!ReadQuantity(n, Dimension::kAngle, what, a)) return;
    if (std::abs(a) > limit_deg * 3.14159265358979323846 / 180.0) {
      Error(n->loc, what + ": expected an angle within +/-" + std::to_string(int(limit_deg)) +
                        " deg, got " + Quote(n->scalar));
      return;
    }
    out = a;
  }

  void ReadHull(const DocNode* n) {
    MapReader r(*this, n, "vessel: hull");
    if (!r.valid()) return;
    Vessel& v = model_.vessel;
    ReadPositive(r.Need("length", "a positive length such as '70 m'"), Dimension::kLength,
                 r.What("length"), v.hull_size.x());
    ReadPositive(r.Need("beam", "a positive length such as '32 m'"), Dimension::kLength,
                 r.What("beam"), v.hull_size.y());
    ReadPositive(r.Need("depth", "a positive length such as '6 m'"), Dimension::kLength,
                 r.What("depth"), v.hull_size.z());
    v.hull_center = Vector3d(0.0, 0.0, v.deck_height - 0.5 * v.hull_size.z());
    if (const DocNode* c = r.Get("center")) {
      ReadVector3(c, Dimension::kLength, r.What("center"), v.hull_center);
    }
    r.Finish();
  }

  void ReadMesh(const DocNode* n, const std::string& what, std::string& out) {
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

  void ReadMotion(const DocNode* n) {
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

  // Header "t,surge,sway,heave,roll,pitch,yaw", each name optionally with a unit in brackets
  // ("roll[deg]"); without one the column is SI (s, m, rad).
  void ReadMotionCsv(std::istream& in, const std::string& file) {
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
        cells.emplace_back(lead == std::string::npos ? "" : cell.substr(lead, trail - lead + 1),
                           col);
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
                  "expected column " + std::to_string(i + 1) + " to be '" + kColumns[i] +
                      "', got " + Quote(cells[i].first));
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
          Error(
              SourceLoc{file, line_no, cells[i].second},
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
      Error(
          SourceLoc{file, std::max(line_no, 1), 1},
          "expected a header and at least two rows of motion, found " +
              (have_header ? std::to_string(m.time.size()) + (m.time.size() == 1 ? " row" : " rows")
                           : std::string("no header")));
      m.time.clear();
      m.q.clear();
    }
  }

  int AddBody(const DocNode& node, const std::string& name, const std::string& short_name,
              int crane, BodyRole role, const std::string& context, const SourceLoc& key_loc) {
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

  void DeclareCranes(const DocNode* n) {
    if (n == nullptr) return;
    if (!n->IsMap()) {
      Error(n->loc,
            "scene: cranes: expected a mapping of crane names to cranes, found " + n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      const std::string context = "crane " + Quote(e.key);
      if (!IsIdentifier(e.key)) {
        Error(e.key_loc, context + ": expected a crane name (letters, digits, '_' or '-')");
        continue;
      }
      const int crane = static_cast<int>(model_.cranes.size());
      Crane c;
      c.name = e.key;
      c.loc = e.key_loc;
      model_.cranes.push_back(c);
      crane_nodes_.push_back(&e.value);
      crane_readers_.push_back(std::make_unique<MapReader>(*this, &e.value, context));
      MapReader& r = *crane_readers_.back();
      if (!r.valid()) continue;
      ReadVector3(r.Need("base", "the crane base position [x, y, z] on the vessel"),
                  Dimension::kLength, r.What("base"), model_.cranes[crane].base);
      DeclareBodies(r.Need("bodies", "a mapping of the crane's bodies"), crane,
                    BodyRole::kCranePart, context, "body");
      DeclareBodies(r.Get("hooks"), crane, BodyRole::kHook, context, "hook");
      DeclareActuators(r.Get("actuators"), crane, context);
      DeclareRopes(r.Get("ropes"), crane, context);
      r.Get("controllers");  // read after every body and actuator is known
      r.Get("load_charts");
      r.Finish();
    }
  }

  void DeclareBodies(const DocNode* n, int crane, BodyRole role, const std::string& crane_context,
                     const std::string& noun) {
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

  void DeclareLoads(const DocNode* n) {
    if (n == nullptr) return;
    if (!n->IsMap()) {
      Error(n->loc, "scene: loads: expected a mapping of load names, found " + n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      AddBody(e.value, e.key, e.key, -1, BodyRole::kLoad, "load " + Quote(e.key), e.key_loc);
    }
  }

  void DeclareRigging(const DocNode* n) {
    if (n == nullptr) return;
    if (!n->IsMap()) {
      Error(n->loc, "scene: rigging: expected a mapping of rigging names, found " + n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      const std::string context = "rigging " + Quote(e.key);
      const DocNode* type = e.value.IsMap() ? e.value.Find("type") : nullptr;
      if (type == nullptr) {
        Error(e.value.loc, context +
                               ": missing key 'type' (expected one of spreader_bar, "
                               "shackle, sling, grommet)");
        continue;
      }
      const std::string t = type->IsScalar() ? type->scalar : std::string();
      if (t == "spreader_bar") {
        AddBody(e.value, e.key, e.key, -1, BodyRole::kSpreaderBar, "spreader bar " + Quote(e.key),
                e.key_loc);
      } else if (t == "shackle") {
        AddBody(e.value, e.key, e.key, -1, BodyRole::kShackle, "shackle " + Quote(e.key),
                e.key_loc);
      } else if (t == "sling" || t == "grommet") {
        AddRope(e.value, e.key, e.key, -1, t == "sling" ? Rope::Kind::kSling : Rope::Kind::kGrommet,
                t + " " + Quote(e.key), e.key_loc);
      } else {
        const std::vector<std::string> kinds{"spreader_bar", "shackle", "sling", "grommet"};
        Error(type->loc, context +
                             ": type: expected one of spreader_bar, shackle, sling, "
                             "grommet, got " +
                             type->Describe() + Suggest(t, kinds));
      }
    }
  }

  void DeclareTuggers(const DocNode* n) {
    if (n == nullptr) return;
    if (!n->IsMap()) {
      Error(n->loc, "scene: tuggers: expected a mapping of tugger names, found " + n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      AddRope(e.value, e.key, e.key, -1, Rope::Kind::kTugger, "tugger " + Quote(e.key), e.key_loc);
    }
  }

  void DeclareActuators(const DocNode* n, int crane, const std::string& crane_context) {
    if (n == nullptr) return;
    if (!n->IsMap()) {
      Error(n->loc, crane_context + ": actuators: expected a mapping of actuator names, found " +
                        n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      const std::string context = crane_context + ", actuator " + Quote(e.key);
      if (!IsIdentifier(e.key)) {
        Error(e.key_loc, context + ": expected a name (letters, digits, '_' or '-')");
        continue;
      }
      Actuator a;
      a.name = model_.cranes[crane].name + "." + e.key;
      a.crane = crane;
      a.loc = e.key_loc;
      if (model_.FindActuator(a.name) >= 0) {
        Error(e.key_loc, context + ": the name " + Quote(a.name) + " is already used");
        continue;
      }
      model_.actuators.push_back(a);
      actuator_decls_.push_back(ActuatorDecl{&e.value, context, e.key});
    }
  }

  void AddRope(const DocNode& node, const std::string& name, const std::string& short_name,
               int crane, Rope::Kind kind, const std::string& context, const SourceLoc& key_loc) {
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

  void DeclareRopes(const DocNode* n, int crane, const std::string& crane_context) {
    if (n == nullptr) return;
    if (!n->IsMap()) {
      Error(n->loc,
            crane_context + ": ropes: expected a mapping of rope names, found " + n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      AddRope(e.value, model_.cranes[crane].name + "." + e.key, e.key, crane, Rope::Kind::kRope,
              crane_context + ", rope " + Quote(e.key), e.key_loc);
    }
  }

  // --- Bodies

  void ReadBodyData(int index) {
    Body& b = model_.bodies[index];
    const BodyDecl& decl = body_decls_[index];
    auto reader = std::make_unique<MapReader>(*this, decl.node, decl.context);
    MapReader& r = *reader;
    body_readers_.push_back(std::move(reader));
    if (!r.valid()) return;
    if (b.role == BodyRole::kSpreaderBar || b.role == BodyRole::kShackle) r.Get("type");
    ReadPositive(r.Need("mass", "a positive mass such as '75 t'"), Dimension::kMass, r.What("mass"),
                 b.mass);
    if (const DocNode* n = r.Get("cog")) ReadVector3(n, Dimension::kLength, r.What("cog"), b.cog_B);
    ReadVertices(r.Get("vertices"), r.What("vertices"), b.vertices);
    ReadSheaves(r.Get("sheaves"), r.What("sheaves"), b);
    if (const DocNode* n = r.Get("shape")) ReadShape(n, r.What("shape"), b.shape);
    if (const DocNode* n = r.Get("mesh")) {
      ReadMesh(n, r.What("mesh"), b.mesh);
      b.mesh_loc = n->loc;
    }
    if (b.role == BodyRole::kLoad) {
      if (const DocNode* n = r.Get("supports")) ReadSupports(n, r.What("supports"), b);
    }
    if (b.role == BodyRole::kSpreaderBar || b.role == BodyRole::kShackle ||
        b.role == BodyRole::kHook) {
      if (const DocNode* n = r.Get("swl")) {
        double swl_mass = 0.0;
        if (ReadPositive(n, Dimension::kMass, r.What("swl"), swl_mass)) {
          b.swl = swl_mass * model_.gravity;
        }
      }
    }
    const DocNode* inertia = r.Get("inertia");
    if (inertia != nullptr) {
      ReadInertia(inertia, r.What("inertia"), b.inertia_B);
    } else if (b.shape.kind != Shape::Kind::kNone && b.mass > 0.0) {
      b.inertia_B = ShapeInertia(b.shape, b.mass, b.cog_B);
    } else if (b.mass > 0.0) {
      Error(decl.node->loc, decl.context +
                                ": expected 'inertia' or a 'shape' to derive the "
                                "inertia from, found neither");
    }
    // Couplings are read after every actuator is known.
    r.Get("parent");
    r.Get("at");
    r.Get("vertex");
    r.Get("offset");
    r.Get("rotation");
    r.Get("joint");
    r.Get("couplings");
    r.Finish();
  }

  // supports: {points: [VERTEX, ...], height: 6 m, stiffness: 1e9 N/m}
  void ReadSupports(const DocNode* n, const std::string& what, Body& b) {
    MapReader r(*this, n, what);
    if (!r.valid()) return;
    const DocNode* points = r.Need("points", "a list of the vertices the load rests on");
    b.supports.height = model_.vessel.deck_height;
    if (const DocNode* h = r.Get("height")) {
      ReadQuantity(h, Dimension::kLength, r.What("height"), b.supports.height);
    }
    if (const DocNode* k = r.Get("stiffness")) {
      ReadPositive(k, Dimension::kStiffness, r.What("stiffness"), b.supports.stiffness);
    }
    r.Finish();
    if (points == nullptr) return;
    if (!points->IsSequence() || points->items.empty()) {
      Error(points->loc, r.What("points") + ": expected a non-empty list of vertex names, found " +
                             points->Describe());
      return;
    }
    for (size_t i = 0; i < points->items.size(); ++i) {
      std::string name;
      if (!ReadString(&points->items[i], r.What("points"), name)) continue;
      std::vector<std::string> candidates;
      int found = -1;
      for (size_t v = 0; v < b.vertices.size(); ++v) {
        if (b.vertices[v].name == name) found = static_cast<int>(v);
        candidates.push_back(b.vertices[v].name);
      }
      if (found < 0) {
        Error(points->items[i].loc, r.What("points") + ": " + b.name + " has no vertex " +
                                        Quote(name) + Suggest(name, candidates));
        continue;
      }
      b.supports.vertices.push_back(found);
    }
  }

  void ReadSheaves(const DocNode* n, const std::string& what, Body& b) {
    if (n == nullptr) return;
    if (!n->IsMap()) {
      Error(n->loc, what + ": expected a mapping of sheave names, found " + n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      const std::string context = what + "." + e.key;
      if (!IsIdentifier(e.key)) {
        Error(e.key_loc, what + ": expected a sheave name, got " + Quote(e.key));
        continue;
      }
      MapReader r(*this, &e.value, context);
      if (!r.valid()) continue;
      Sheave s;
      s.name = e.key;
      bool ok = ReadVector3(r.Need("position", "the sheave centre [x, y, z] in the body frame"),
                            Dimension::kLength, r.What("position"), s.p_B);
      const DocNode* axis = r.Need("axis", "the sheave axis such as [0, 1, 0]");
      if (axis != nullptr &&
          ReadVector3(axis, Dimension::kDimensionless, r.What("axis"), s.axis_B)) {
        if (s.axis_B.norm() < 1e-9) {
          Error(axis->loc, r.What("axis") +
                               ": expected a non-zero direction such as [0, 1, 0], "
                               "got [0, 0, 0]");
          ok = false;
        } else {
          s.axis_B.normalize();
        }
      } else {
        ok = false;
      }
      ok = ReadPositive(r.Need("diameter", "a positive length such as '0.5 m'"), Dimension::kLength,
                        r.What("diameter"), s.diameter) &&
           ok;
      r.Finish();
      (void)ok;  // kept even when invalid (already reported), so that rope paths find it
      b.sheaves.push_back(s);
    }
  }

  void ReadShape(const DocNode* n, const std::string& what, Shape& s) {
    MapReader r(*this, n, what);
    if (!r.valid()) return;
    const DocNode* box = r.Get("box");
    const DocNode* cylinder = r.Get("cylinder");
    const DocNode* sphere = r.Get("sphere");
    if (const DocNode* c = r.Get("center"))
      ReadVector3(c, Dimension::kLength, r.What("center"), s.center);
    const int count = (box ? 1 : 0) + (cylinder ? 1 : 0) + (sphere ? 1 : 0);
    if (count != 1) {
      Error(n->loc, what + ": expected exactly one of 'box', 'cylinder' or 'sphere', found " +
                        std::to_string(count));
      r.Finish();
      return;
    }
    if (box != nullptr) {
      Vector3d size;
      if (ReadVector3(box, Dimension::kLength, r.What("box"), size)) {
        if (size.minCoeff() <= 0.0) {
          Error(box->loc, r.What("box") +
                              ": expected three positive edge lengths, got a zero or "
                              "negative one");
        } else {
          s.kind = Shape::Kind::kBox;
          s.size = size;
        }
      }
    } else if (sphere != nullptr) {
      if (ReadPositive(sphere, Dimension::kLength, r.What("sphere"), s.radius)) {
        s.kind = Shape::Kind::kSphere;
      }
    } else {
      MapReader c(*this, cylinder, r.What("cylinder"));
      if (c.valid()) {
        bool ok = ReadPositive(c.Need("radius", "a positive length"), Dimension::kLength,
                               c.What("radius"), s.radius);
        ok = ReadPositive(c.Need("length", "a positive length"), Dimension::kLength,
                          c.What("length"), s.length) &&
             ok;
        if (const DocNode* axis = c.Get("axis")) {
          std::string a;
          if (ReadString(axis, c.What("axis"), a)) {
            if (a == "x")
              s.axis = 0;
            else if (a == "y")
              s.axis = 1;
            else if (a == "z")
              s.axis = 2;
            else {
              Error(axis->loc, c.What("axis") + ": expected x, y or z, got " + Quote(a));
              ok = false;
            }
          }
        }
        c.Finish();
        if (ok) s.kind = Shape::Kind::kCylinder;
      }
    }
    r.Finish();
  }

  // The inertia of a uniform solid of this shape and mass about its centre, moved to the COG by
  // the parallel-axis theorem.
  static Matrix3d ShapeInertia(const Shape& s, double m, const Vector3d& cog) {
    Matrix3d I = Matrix3d::Zero();
    switch (s.kind) {
      case Shape::Kind::kBox: {
        const Vector3d q = s.size.cwiseProduct(s.size);
        I.diagonal() << m / 12.0 * (q.y() + q.z()), m / 12.0 * (q.x() + q.z()),
            m / 12.0 * (q.x() + q.y());
        break;
      }
      case Shape::Kind::kCylinder: {
        const double axial = 0.5 * m * s.radius * s.radius;
        const double transverse = m / 12.0 * (3.0 * s.radius * s.radius + s.length * s.length);
        I.diagonal().setConstant(transverse);
        I(s.axis, s.axis) = axial;
        break;
      }
      case Shape::Kind::kSphere:
        I.diagonal().setConstant(0.4 * m * s.radius * s.radius);
        break;
      case Shape::Kind::kNone:
        break;
    }
    const Vector3d d = cog - s.center;
    I += m * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose());
    return I;
  }

  void ReadInertia(const DocNode* n, const std::string& what, Matrix3d& out) {
    Matrix3d I = Matrix3d::Zero();
    if (n->IsSequence()) {
      Vector3d d;
      if (!ReadVector3(n, Dimension::kInertia, what, d)) return;
      I.diagonal() = d;
    } else if (n->IsMap()) {
      MapReader r(*this, n, what);
      static const char* kKeys[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
      static const int kRow[6] = {0, 1, 2, 0, 0, 1};
      static const int kCol[6] = {0, 1, 2, 1, 2, 2};
      bool ok = true;
      for (int k = 0; k < 6; ++k) {
        const DocNode* v =
            k < 3 ? r.Need(kKeys[k], "a moment of inertia such as '2000 t*m^2'") : r.Get(kKeys[k]);
        double x = 0.0;
        if (v != nullptr)
          ok = ReadQuantity(v, Dimension::kInertia, r.What(kKeys[k]), x) && ok;
        else if (k < 3)
          ok = false;
        I(kRow[k], kCol[k]) = x;
        I(kCol[k], kRow[k]) = x;
      }
      r.Finish();
      if (!ok) return;
    } else {
      Error(n->loc, what +
                        ": expected [Ixx, Iyy, Izz] or {xx, yy, zz, xy, xz, yz} about the COG, "
                        "found " +
                        n->Describe());
      return;
    }
    Eigen::SelfAdjointEigenSolver<Matrix3d> eig(I);
    const Vector3d e = eig.eigenvalues();  // ascending
    std::ostringstream values;
    values.precision(6);
    values << e[0] << ", " << e[1] << ", " << e[2];
    if (!(e[0] > 0.0)) {
      Error(n->loc, what + ": expected a positive-definite inertia tensor, got principal moments " +
                        values.str() + " kg*m^2");
      return;
    }
    if (e[2] > (e[0] + e[1]) * (1.0 + 1e-9)) {
      Error(n->loc, what +
                        ": expected principal moments that a real body can have (each at most "
                        "the sum of the other two), got " +
                        values.str() + " kg*m^2");
      return;
    }
    out = I;
  }

  // The six DOF of a coupling: a preset name, or a mapping of x, y, z, rx, ry, rz to fixed, free
  // or an actuator name; keys left out take `default_kind`.
  bool ReadJoint(const DocNode* n, int crane, int body, const std::string& what,
                 DofMode::Kind default_kind, std::array<DofMode, 6>& dofs) {
    for (DofMode& d : dofs) d.kind = default_kind;
    if (n == nullptr) return true;
    if (n->IsScalar()) {
      if (n->scalar == "fixed" || n->scalar == "free") {
        for (DofMode& d : dofs) {
          d.kind = n->scalar == "fixed" ? DofMode::Kind::kFixed : DofMode::Kind::kFree;
        }
        return true;
      }
      if (n->scalar == "pinned") {
        for (int i = 0; i < 6; ++i) {
          dofs[i].kind = i < 3 ? DofMode::Kind::kFixed : DofMode::Kind::kFree;
        }
        return true;
      }
      Error(n->loc, what +
                        ": expected fixed, free, pinned or a mapping of x, y, z, rx, ry, rz, "
                        "got " +
                        Quote(n->scalar) + Suggest(n->scalar, {"fixed", "free", "pinned"}));
      return false;
    }
    MapReader r(*this, n, what);
    if (!r.valid()) return false;
    bool ok = true;
    for (int i = 0; i < 6; ++i) {
      const DocNode* v = r.Get(kDofNames[i]);
      if (v == nullptr) continue;
      std::string mode;
      if (!ReadString(v, r.What(kDofNames[i]), mode)) {
        ok = false;
        continue;
      }
      if (mode == "fixed") {
        dofs[i].kind = DofMode::Kind::kFixed;
      } else if (mode == "free") {
        dofs[i].kind = DofMode::Kind::kFree;
      } else {
        int actuator = -1;
        if (!ResolveActuator(v, crane, r.What(kDofNames[i]) + " (fixed, free or an actuator)",
                             actuator)) {
          ok = false;
          continue;
        }
        dofs[i].kind = DofMode::Kind::kActuated;
        dofs[i].actuator = actuator;
        dof_users_.push_back(DofUse{actuator, i, body, v->loc, r.What(kDofNames[i])});
      }
    }
    r.Finish();
    return ok;
  }

  bool ReadCouplingPlacement(MapReader& r, int crane, int child, Coupling& c, bool primary) {
    bool ok = true;
    if (const DocNode* at = r.Get("at")) {
      ok = ResolveVertex(at, c.parent, r.What("at"), c.parent_vertex) && ok;
    }
    if (const DocNode* v = r.Get("vertex")) {
      ok = ResolveVertex(v, child, r.What("vertex"), c.child_vertex) && ok;
    }
    if (const DocNode* o = r.Get("offset")) {
      ok = ReadVector3(o, Dimension::kLength, r.What("offset"), c.translation) && ok;
    }
    if (const DocNode* o = r.Get("rotation")) {
      ok = ReadVector3(o, Dimension::kAngle, r.What("rotation"), c.rotation) && ok;
    }
    (void)crane;
    (void)primary;
    return ok;
  }

  void ReadBodyCouplings(int index) {
    Body& b = model_.bodies[index];
    const BodyDecl& decl = body_decls_[index];
    if (!decl.node->IsMap()) return;
    MapReader r(*this, decl.node, decl.context);
    r.Get("parent");
    const DocNode* parent = decl.node->Find("parent");
    Coupling& c = b.primary;
    c.name = b.name;
    c.loc = parent != nullptr ? parent->loc : decl.node->loc;
    const bool crane_part = b.role == BodyRole::kCranePart;
    bool ok = true;
    if (parent == nullptr) {
      if (crane_part) {
        c.parent = kVessel;  // stands on the vessel at the crane base
      } else {
        Error(decl.node->loc, decl.context +
                                  ": missing key 'parent' (expected the body it hangs "
                                  "from or sits on, for the initial pose)");
        return;
      }
    } else {
      ok = ResolveBody(parent, b.crane, r.What("parent"), true, c.parent);
      if (ok && c.parent == index) {
        Error(parent->loc, r.What("parent") + ": a body cannot be its own parent");
        return;
      }
    }
    if (!ok) return;
    ok = ReadCouplingPlacement(r, b.crane, index, c, true);
    if (crane_part && c.parent == kVessel && c.parent_vertex < 0) {
      c.translation += model_.cranes[b.crane].base;
    }
    // Crane parts sit fixed on their parent unless told otherwise; what hangs is free; rigging
    // hardware is pinned (translations held, free to swing).
    DofMode::Kind default_kind = DofMode::Kind::kFree;
    if (crane_part) default_kind = DofMode::Kind::kFixed;
    const bool pinned_default = b.role == BodyRole::kShackle || b.role == BodyRole::kSpreaderBar;
    ok = ReadJoint(r.Get("joint"), b.crane, index, r.What("joint"), default_kind, c.dofs) && ok;
    const DocNode* joint = decl.node->Find("joint");
    c.joint_loc = joint != nullptr ? joint->loc : c.loc;
    if (pinned_default && decl.node->Find("joint") == nullptr) {
      for (int i = 0; i < 6; ++i)
        c.dofs[i].kind = i < 3 ? DofMode::Kind::kFixed : DofMode::Kind::kFree;
    }
    if (const DocNode* couplings = r.Get("couplings")) ReadExtraCouplings(couplings, index, r);
    (void)ok;
    // Other keys were checked by ReadBodyData; mark them known to this reader too.
    for (const DocNode::Entry& e : decl.node->entries) r.Get(e.key);
    r.Finish();
    // Cycle check along parents.
    int p = c.parent;
    int steps = 0;
    while (p != kVessel && steps <= static_cast<int>(model_.bodies.size())) {
      if (p == index) {
        Error(c.loc, decl.context + ": parent chain loops back to " + Quote(b.name) +
                         "; every body must hang from the vessel through its parents");
        return;
      }
      p = model_.bodies[p].primary.parent;
      ++steps;
    }
  }

  void ReadExtraCouplings(const DocNode* n, int index, MapReader& body_reader) {
    Body& b = model_.bodies[index];
    const std::string what = body_reader.What("couplings");
    if (!n->IsMap()) {
      Error(n->loc, what +
                        ": expected a mapping of coupling names to {to, at, vertex, joint}, "
                        "found " +
                        n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      const std::string context = what + "." + e.key;
      if (!IsIdentifier(e.key)) {
        Error(e.key_loc, what +
                             ": expected a coupling name (letters, digits, '_' or '-', starting "
                             "with a letter), got " +
                             Quote(e.key));
        continue;
      }
      MapReader r(*this, &e.value, context);
      if (!r.valid()) continue;
      Coupling c;
      c.name = b.name + "." + e.key;
      c.loc = e.key_loc;
      bool ok = ResolveBody(r.Need("to", "the other body"), b.crane, r.What("to"), true, c.parent);
      if (ok && c.parent == index) {
        Error(e.value.Find("to")->loc, r.What("to") + ": a body cannot be coupled to itself");
        ok = false;
      }
      if (ok) ok = ReadCouplingPlacement(r, b.crane, index, c, false);
      std::array<DofMode, 6> dofs;
      ok = ReadJoint(r.Get("joint"), b.crane, index, r.What("joint"), DofMode::Kind::kFree, dofs) &&
           ok;
      if (e.value.Find("joint") == nullptr) {
        for (int i = 0; i < 6; ++i)
          dofs[i].kind = i < 3 ? DofMode::Kind::kFixed : DofMode::Kind::kFree;
      }
      c.dofs = dofs;
      const DocNode* joint = e.value.Find("joint");
      c.joint_loc = joint != nullptr ? joint->loc : c.loc;
      r.Finish();
      if (ok) b.extra.push_back(c);
    }
  }

  // --- Actuators

  void ReadSpeed(const DocNode* n, const std::string& what, Dimension speed_dim, Dimension load_dim,
                 SpeedLimit& out) {
    if (n == nullptr) return;
    if (n->IsScalar()) {
      double v = 0.0;
      if (ReadPositive(n, speed_dim, what, v)) {
        out.load = {0.0};
        out.speed = {v};
      }
      return;
    }
    MapReader r(*this, n, what);
    if (!r.valid()) return;
    const DocNode* load =
        r.Need("load", "a list of loads such as [0 " +
                           std::string(load_dim == Dimension::kForce ? "kN" : "kN*m") + ", ...]");
    const DocNode* speed = r.Need("speed", "a list of speeds, one per load");
    r.Finish();
    std::vector<double> loads, speeds;
    if (!ReadQuantityList(load, load_dim, r.What("load"), loads)) return;
    if (!ReadQuantityList(speed, speed_dim, r.What("speed"), speeds)) return;
    if (!CheckIncreasing(load, r.What("load"), loads)) return;
    if (loads.size() != speeds.size()) {
      Error(speed->loc, r.What("speed") + ": expected " + std::to_string(loads.size()) +
                            " speeds, one per load, got " + std::to_string(speeds.size()));
      return;
    }
    for (size_t i = 0; i < speeds.size(); ++i) {
      if (!(speeds[i] > 0.0)) {
        Error(speed->items[i].loc,
              r.What("speed") + ": expected positive speeds, got " + Quote(speed->items[i].scalar));
        return;
      }
    }
    out.load = loads;
    out.speed = speeds;
  }

  bool ReadRange(const DocNode* n, Dimension d, const std::string& what, double& lo, double& hi) {
    std::vector<double> v;
    if (!ReadQuantityList(n, d, what, v)) return false;
    if (v.size() != 2 || !(v[1] > v[0])) {
      Error(n->loc, what + ": expected [min, max] with min below max, got " +
                        (v.size() != 2 ? std::to_string(v.size()) + " values" : "max <= min"));
      return false;
    }
    lo = v[0];
    hi = v[1];
    return true;
  }

  void ReadAcceleration(MapReader& r, Dimension dim, Actuator& a) {
    if (const DocNode* n = r.Get("acceleration")) {
      ReadPositive(n, dim, r.What("acceleration"), a.acceleration);
    }
  }

  void ReadActuator(int index) {
    Actuator& a = model_.actuators[index];
    const ActuatorDecl& decl = actuator_decls_[index];
    MapReader r(*this, decl.node, decl.context);
    if (!r.valid()) return;
    const DocNode* type = r.Need("type", "winch, cylinder, slewing_gear or joint_drive");
    std::string t;
    if (type != nullptr && ReadString(type, r.What("type"), t)) {
      if (t == "winch")
        a.kind = Actuator::Kind::kWinch;
      else if (t == "cylinder")
        a.kind = Actuator::Kind::kCylinder;
      else if (t == "slewing_gear")
        a.kind = Actuator::Kind::kSlewingGear;
      else if (t == "joint_drive")
        a.kind = Actuator::Kind::kJointDrive;
      else {
        Error(type->loc, r.What("type") +
                             ": expected winch, cylinder, slewing_gear or "
                             "joint_drive, got " +
                             Quote(t) +
                             Suggest(t, {"winch", "cylinder", "slewing_gear", "joint_drive"}));
        r.Finish();
        return;
      }
    } else {
      r.Finish();
      return;
    }
    const DocNode* speed = r.Need("speed", "the speed limit, or {load: [...], speed: [...]}");
    switch (a.kind) {
      case Actuator::Kind::kWinch: {
        const DocNode* body = r.Need("body", "the body carrying the drum");
        const DocNode* vertex = r.Need("vertex", "the drum vertex on that body");
        if (body != nullptr && ResolveBody(body, a.crane, r.What("body"), true, a.body) &&
            vertex != nullptr) {
          ResolveVertex(vertex, a.body, r.What("vertex"), a.vertex);
        }
        // Drum torque and rope layers are not modelled: a drum diameter would change nothing.
        if (r.Get("diameter") != nullptr) {
          for (const DocNode::Entry& e : decl.node->entries) {
            if (e.key != "diameter") continue;
            Error(e.key_loc, r.What("diameter") +
                                 ": not supported yet: drum torque and rope layers are not "
                                 "modelled, so a drum diameter would change no result; remove it");
          }
        }
        ReadSpeed(speed, r.What("speed"), Dimension::kSpeed, Dimension::kForce, a.speed);
        ReadAcceleration(r, Dimension::kAcceleration, a);
        break;
      }
      case Actuator::Kind::kCylinder: {
        const bool from_ok = ReadBodyVertex(r.Need("from", "{body, vertex} of the barrel end"),
                                            a.crane, r.What("from"), true, a.body, a.vertex);
        const bool to_ok = ReadBodyVertex(r.Need("to", "{body, vertex} of the rod end"), a.crane,
                                          r.What("to"), true, a.to_body, a.to_vertex);
        if (from_ok && to_ok && a.body == a.to_body) {
          Error(decl.node->loc, decl.context +
                                    ": expected a cylinder between two bodies, both "
                                    "ends are on " +
                                    Quote(BodyName(a.body)));
        }
        const DocNode* stroke = r.Need("stroke", "[min, max] cylinder length");
        if (stroke != nullptr) {
          if (ReadRange(stroke, Dimension::kLength, r.What("stroke"), a.min, a.max) && a.min <= 0) {
            Error(stroke->loc, r.What("stroke") + ": expected a positive minimum length");
          }
        }
        ReadSpeed(speed, r.What("speed"), Dimension::kSpeed, Dimension::kForce, a.speed);
        ReadAcceleration(r, Dimension::kAcceleration, a);
        break;
      }
      case Actuator::Kind::kSlewingGear:
      case Actuator::Kind::kJointDrive: {
        if (const DocNode* range = r.Get("range")) {
          ReadRange(range, Dimension::kAngle, r.What("range"), a.min, a.max);
        }
        ReadSpeed(speed, r.What("speed"), Dimension::kAngularSpeed, Dimension::kMoment, a.speed);
        ReadAcceleration(r, Dimension::kAngularAcceleration, a);
        break;
      }
      case Actuator::Kind::kTuggerWinch:  // made for a tugger, never written in `actuators`
        break;
    }
    r.Finish();
  }

  // --- Ropes, slings, grommets, tuggers

  bool ReadRopePoint(const DocNode* n, int crane, const std::string& what, RopePoint& p) {
    MapReader r(*this, n, what);
    if (!r.valid()) return false;
    p.loc = n->loc;
    const DocNode* winch = r.Get("winch");
    const DocNode* sheave = r.Get("sheave");
    const DocNode* thimble = r.Get("thimble");
    const DocNode* on = r.Get("on");
    r.Finish();
    const int count = (winch ? 1 : 0) + (sheave ? 1 : 0) + (thimble ? 1 : 0);
    if (count != 1) {
      Error(n->loc, what + ": expected exactly one of 'winch', 'sheave' or 'thimble', found " +
                        std::to_string(count));
      return false;
    }
    if (winch != nullptr) {
      if (on != nullptr) {
        Error(on->loc, what + ": a winch point takes no 'on' key; the winch knows its body");
        return false;
      }
      int a = -1;
      if (!ResolveActuator(winch, crane, what + ": winch", a)) return false;
      if (model_.actuators[a].kind != Actuator::Kind::kWinch) {
        Error(winch->loc, what + ": winch: expected a winch, " + Quote(model_.actuators[a].name) +
                              " is another kind of actuator");
        return false;
      }
      p.kind = RopePoint::Kind::kWinch;
      p.index = a;
      p.body = model_.actuators[a].body;
      return true;
    }
    if (on == nullptr) {
      Error(n->loc, what + ": missing key 'on' (the body that carries the " +
                        std::string(sheave ? "sheave" : "thimble") + ")");
      return false;
    }
    if (!ResolveBody(on, crane, what + ": on", thimble != nullptr, p.body)) return false;
    if (sheave != nullptr) {
      p.kind = RopePoint::Kind::kSheave;
      return ResolveSheave(sheave, p.body, what + ": sheave", p.index);
    }
    p.kind = RopePoint::Kind::kThimble;
    return ResolveVertex(thimble, p.body, what + ": thimble", p.index);
  }

  void ReadRope(int index) {
    Rope& rope = model_.ropes[index];
    const RopeDecl& decl = rope_decls_[index];
    MapReader r(*this, decl.node, decl.context);
    if (!r.valid()) return;
    const bool line_rope = rope.kind == Rope::Kind::kRope;
    if (rope.kind == Rope::Kind::kSling || rope.kind == Rope::Kind::kGrommet) r.Get("type");
    if (line_rope) {
      const DocNode* path = r.Need("path", "a list of points: winch, sheaves, thimble");
      if (path != nullptr) {
        if (!path->IsSequence() || path->items.size() < 2) {
          Error(path->loc, r.What("path") + ": expected a list of at least two points, found " +
                               (path->IsSequence() ? std::to_string(path->items.size()) + " point"
                                                   : path->Describe()));
        } else {
          bool ok = true;
          for (size_t i = 0; i < path->items.size(); ++i) {
            RopePoint p;
            if (ReadRopePoint(&path->items[i], rope.crane,
                              r.What("path") + "[" + std::to_string(i) + "]", p)) {
              rope.path.push_back(p);
            } else {
              ok = false;
            }
          }
          if (ok) CheckRopePath(rope, *path, r.What("path"));
          const bool on_vessel = std::all_of(rope.path.begin(), rope.path.end(),
                                             [](const RopePoint& p) { return p.body == kVessel; });
          if (ok && on_vessel) {
            Error(path->loc, r.What("path") +
                                 ": expected a rope that reaches a body, every point is on the "
                                 "vessel");
          }
        }
      }
      if (const DocNode* n = r.Get("parts")) ReadInt(n, r.What("parts"), 1, 64, rope.parts);
      if (const DocNode* n = r.Get("length")) {
        ReadPositive(n, Dimension::kLength, r.What("length"), rope.length);
      }
    } else {
      RopePoint a, b;
      const bool tugger = rope.kind == Rope::Kind::kTugger;
      const DocNode* from = r.Need("from", tugger ? "{body: vessel, vertex} of the tugger winch"
                                                  : "{body, vertex} of the upper end");
      const DocNode* to = r.Need("to", "{body, vertex} of the lower end");
      if (from != nullptr && ReadBodyVertex(from, -1, r.What("from"), true, a.body, a.index)) {
        a.loc = from->loc;
        rope.path.push_back(a);
      }
      if (to != nullptr && ReadBodyVertex(to, -1, r.What("to"), true, b.body, b.index)) {
        b.loc = to->loc;
        rope.path.push_back(b);
      }
      if (rope.path.size() == 2 && rope.path[0].body == rope.path[1].body) {
        Error(decl.node->loc, decl.context + ": expected its two ends on two bodies, both are on " +
                                  Quote(BodyName(rope.path[0].body)));
      }
      if (tugger) {
        ReadPositive(r.Need("tension", "the winch's constant tension such as '50 kN'"),
                     Dimension::kForce, r.What("tension"), rope.tension);
        if (const DocNode* n = r.Get("length")) {
          ReadPositive(n, Dimension::kLength, r.What("length"), rope.length);
        }
      } else {
        ReadPositive(r.Need("length", "the unstretched length such as '12 m'"), Dimension::kLength,
                     r.What("length"), rope.length);
        if (const DocNode* n = r.Get("parts")) ReadInt(n, r.What("parts"), 1, 64, rope.parts);
      }
      for (RopePoint& p : rope.path) p.kind = RopePoint::Kind::kThimble;
    }
    ReadPositive(r.Need("ea", "the axial stiffness EA of one part such as '5e8 N'"),
                 Dimension::kForce, r.What("ea"), rope.ea);
    if (const DocNode* n = r.Get("weight")) {
      ReadNonNegative(n, Dimension::kLinearDensity, r.What("weight"), rope.weight);
    }
    if (const DocNode* n = r.Get("mbl"))
      ReadPositive(n, Dimension::kForce, r.What("mbl"), rope.mbl);
    if (const DocNode* n = r.Get("diameter")) {
      ReadPositive(n, Dimension::kLength, r.What("diameter"), rope.diameter);
    }
    if (rope.kind == Rope::Kind::kSling || rope.kind == Rope::Kind::kGrommet) {
      ReadRiggingSwl(r, rope);
    }
    if (const DocNode* n = r.Get("damping")) {
      double d = 0.0;
      if (ReadNonNegative(n, Dimension::kDimensionless, r.What("damping"), d)) {
        if (d >= 1.0) {
          Error(n->loc, r.What("damping") +
                            ": expected a fraction of critical damping below 1 "
                            "such as '2 %', got " +
                            Quote(n->scalar));
        } else {
          rope.damping = d;
        }
      }
    }
    r.Finish();
  }

  // A sling's or grommet's `swl` (the whole item, a mass); a grommet with one also needs the
  // `pin_diameter` it bends over, for its reduced capacity.
  void ReadRiggingSwl(MapReader& r, Rope& rope) {
    const DocNode* n = r.Get("swl");
    double swl_mass = 0.0;
    if (n != nullptr && ReadPositive(n, Dimension::kMass, r.What("swl"), swl_mass)) {
      rope.swl = swl_mass * model_.gravity;
    }
    if (rope.kind != Rope::Kind::kGrommet) return;
    const DocNode* pin = r.Get("pin_diameter");
    if (pin != nullptr) {
      ReadPositive(pin, Dimension::kLength, r.What("pin_diameter"), rope.pin_diameter);
    }
    if (n != nullptr && (pin == nullptr || rope.diameter == 0.0)) {
      Error(n->loc, r.What("swl") +
                        ": expected 'pin_diameter' (the smallest pin the grommet bends over) and "
                        "'diameter' beside it, for its reduced capacity, found " +
                        (pin == nullptr ? "no pin_diameter" : "no diameter"));
    }
  }

  void CheckRopePath(const Rope& rope, const DocNode& path, const std::string& what) {
    const size_t n = rope.path.size();
    const auto is_end = [](const RopePoint& p) { return p.kind != RopePoint::Kind::kSheave; };
    if (!is_end(rope.path.front())) {
      Error(path.items.front().loc, what +
                                        "[0]: expected the rope to start at a winch or a "
                                        "thimble, found a sheave");
    }
    if (!is_end(rope.path.back())) {
      Error(path.items.back().loc, what + "[" + std::to_string(n - 1) +
                                       "]: expected the rope to "
                                       "end at a winch or a thimble, found a sheave");
    }
    for (size_t i = 1; i + 1 < n; ++i) {
      if (is_end(rope.path[i])) {
        Error(path.items[i].loc,
              what + "[" + std::to_string(i) +
                  "]: expected a sheave between "
                  "the ends of the rope, found a " +
                  (rope.path[i].kind == RopePoint::Kind::kWinch ? "winch" : "thimble"));
      }
    }
    for (size_t i = 1; i < n; ++i) {
      const RopePoint& a = rope.path[i - 1];
      const RopePoint& b = rope.path[i];
      if (a.kind == b.kind && a.body == b.body && a.index == b.index) {
        Error(path.items[i].loc, what + "[" + std::to_string(i) +
                                     "]: the same point twice in a "
                                     "row; a rope runs from one point to another");
      }
    }
  }

  // --- Controllers and load charts

  void ReadControllers(int crane) {
    const DocNode* node =
        crane_nodes_[crane]->IsMap() ? crane_nodes_[crane]->Find("controllers") : nullptr;
    if (node == nullptr) return;
    const std::string crane_context = "crane " + Quote(model_.cranes[crane].name);
    if (!node->IsMap()) {
      Error(node->loc, crane_context +
                           ": controllers: expected a mapping of controller names, "
                           "found " +
                           node->Describe());
      return;
    }
    static const std::vector<std::pair<std::string, Controller::Kind>> kKinds = {
        {"slew_angle", Controller::Kind::kSlewAngle},
        {"luff_angle", Controller::Kind::kLuffAngle},
        {"outreach", Controller::Kind::kOutreach},
        {"hook_height", Controller::Kind::kHookHeight},
        {"hook_below_tip", Controller::Kind::kHookBelowTip},
        {"spreader_yaw", Controller::Kind::kSpreaderYaw},
        {"actuator", Controller::Kind::kActuator},
    };
    for (const DocNode::Entry& e : node->entries) {
      const std::string context = crane_context + ", controller " + Quote(e.key);
      if (!IsIdentifier(e.key)) {
        Error(e.key_loc, context + ": expected a name (letters, digits, '_' or '-')");
        continue;
      }
      MapReader r(*this, &e.value, context);
      if (!r.valid()) continue;
      Controller c;
      c.name = model_.cranes[crane].name + "." + e.key;
      c.crane = crane;
      c.loc = e.key_loc;
      std::string type;
      const DocNode* type_node = r.Need("type", "the reference quantity, such as hook_height");
      bool ok = type_node != nullptr && ReadString(type_node, r.What("type"), type);
      if (ok) {
        ok = false;
        std::vector<std::string> names;
        for (const auto& [name, kind] : kKinds) {
          names.push_back(name);
          if (name == type) {
            c.kind = kind;
            ok = true;
          }
        }
        if (!ok) {
          std::string list;
          for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
          Error(type_node->loc, r.What("type") + ": expected one of " + list + ", got " +
                                    Quote(type) + Suggest(type, names));
        }
      }
      // Actuators: `actuator: NAME` or `actuators: [NAME, ...]`; a spreader_yaw controller names
      // the tuggers whose winch tension it sets: `tugger: NAME` or `tuggers: [NAME, ...]`.
      const DocNode* one = r.Get("actuator");
      const DocNode* many = r.Get("actuators");
      const DocNode* one_tugger = r.Get("tugger");
      const DocNode* many_tuggers = r.Get("tuggers");
      const bool yaw = ok && c.kind == Controller::Kind::kSpreaderYaw;
      if (yaw) {
        if (one != nullptr || many != nullptr) {
          const DocNode* n = one != nullptr ? one : many;
          Error(n->loc, r.What(one != nullptr ? "actuator" : "actuators") +
                            ": a spreader_yaw controller turns the bar by tugger winches; name "
                            "the tuggers it drives with 'tugger' or 'tuggers'");
          ok = false;
        } else if (!ReadControllerList(one_tugger, many_tuggers, r, "tugger", c)) {
          ok = false;
        }
      } else {
        const bool type_known = ok;
        for (const char* key : {"tugger", "tuggers"}) {
          const DocNode* n = r.node().Find(key);
          if (n != nullptr && type_known) {
            Error(n->loc, r.What(key) +
                              ": only a spreader_yaw controller drives tugger winches; "
                              "remove it");
            ok = false;
          }
        }
        if ((one != nullptr || many != nullptr || type_known) &&
            !ReadControllerList(one, many, r, "actuator", c)) {
          ok = false;
        }
      }
      const DocNode* body = r.Get("body");
      const DocNode* hook = r.Get("hook");
      const DocNode* sheave = r.Get("sheave");
      if (ok) ok = ReadControllerTargets(c, r, body, hook, sheave);
      r.Finish();
      if (ok)
        model_.controllers.push_back(c);
      else
        rejected_controllers_.push_back(c.name);  // already reported: no "unknown" later
    }
  }

  // What fixes a body's turn about the vertical, for people, or "" when nothing does: a second
  // coupling (a bar pinned to two hooks: it turns only as far as the hooks swing apart), or a
  // chain of couplings that fix rz up to the vessel or a crane part.
  std::string YawHeldBy(int body) const {
    for (int b = body;;) {
      const Body& x = model_.bodies[b];
      if (!x.extra.empty()) {
        std::string to;
        for (const Coupling& k : x.extra) to += " and " + Quote(BodyName(k.parent));
        return "its couplings to " + Quote(BodyName(x.primary.parent)) + to;
      }
      for (const Body& other : model_.bodies) {
        for (const Coupling& k : other.extra) {
          if (k.parent == b) return "the coupling of " + Quote(other.name) + " to it";
        }
      }
      if (!x.primary.dofs[kRz].Suppressed()) return "";
      const int p = x.primary.parent;
      if (p == kVessel || model_.bodies[p].role == BodyRole::kCranePart) {
        return "its coupling to " + Quote(BodyName(p)) + " (rz " +
               (x.primary.dofs[kRz].kind == DofMode::Kind::kFixed ? "fixed" : "actuated") + ")";
      }
      b = p;
    }
  }

  // `KEY: NAME` or `KEYs: [NAME, ...]`: the actuators (or, for KEY "tugger", the tuggers'
  // winches) that a controller drives. Several must be distinct and of one kind: they move
  // together by one unknown.
  bool ReadControllerList(const DocNode* one, const DocNode* many, MapReader& r,
                          const std::string& key, Controller& c) {
    const std::string keys = key + "s";
    const std::string noun = key == "tugger" ? "tugger" : "actuator";
    if ((one == nullptr) == (many == nullptr)) {
      Error(r.node().loc,
            r.context() + ": expected exactly one of '" + key + "' or '" + keys + "'");
      return false;
    }
    std::vector<std::pair<const DocNode*, std::string>> items;
    if (one != nullptr) {
      items.push_back({one, r.What(key)});
    } else if (!many->IsSequence() || many->items.empty()) {
      Error(many->loc, r.What(keys) + ": expected a non-empty list of " + noun + " names, found " +
                           many->Describe());
      return false;
    } else {
      for (size_t i = 0; i < many->items.size(); ++i) {
        items.push_back({&many->items[i], r.What(keys) + "[" + std::to_string(i) + "]"});
      }
    }
    bool ok = true;
    for (const auto& [n, what] : items) {
      int a = -1;
      if (key == "tugger") {
        if (!ResolveTuggerWinch(n, what, a)) {
          ok = false;
          continue;
        }
      } else if (!ResolveActuator(n, c.crane, what, a)) {
        ok = false;
        continue;
      } else if (model_.actuators[a].kind == Actuator::Kind::kTuggerWinch) {
        Error(n->loc, what + ": " + Quote(model_.actuators[a].name) +
                          " is a tugger winch, which only a spreader_yaw controller drives");
        ok = false;
        continue;
      }
      if (std::find(c.actuators.begin(), c.actuators.end(), a) != c.actuators.end()) {
        Error(n->loc,
              what + ": " + Quote(n->scalar) + " is named twice; name each " + noun + " once");
        ok = false;
        continue;
      }
      if (!c.actuators.empty() &&
          model_.actuators[a].kind != model_.actuators[c.actuators[0]].kind) {
        Error(n->loc, what + ": expected actuators of one kind, which move together; " +
                          Quote(model_.actuators[c.actuators[0]].name) + " is a " +
                          ActuatorKindName(model_.actuators[c.actuators[0]].kind) + ", " +
                          Quote(model_.actuators[a].name) + " a " +
                          ActuatorKindName(model_.actuators[a].kind));
        ok = false;
        continue;
      }
      c.actuators.push_back(a);
    }
    return ok;
  }

  // The winch of a tugger line, made the first time a controller names the tugger.
  bool ResolveTuggerWinch(const DocNode* n, const std::string& what, int& out) {
    int rope = -1;
    if (!ResolveRope(n, -1, what, rope)) return false;
    const Rope& t = model_.ropes[rope];
    if (t.kind != Rope::Kind::kTugger) {
      Error(n->loc, what + ": expected a tugger (tuggers.NAME), " + Quote(t.name) + " is a " +
                        RopeKindName(t.kind));
      return false;
    }
    for (size_t a = 0; a < model_.actuators.size(); ++a) {
      if (model_.actuators[a].kind == Actuator::Kind::kTuggerWinch &&
          model_.actuators[a].rope == rope) {
        out = static_cast<int>(a);
        return true;
      }
    }
    Actuator a;
    a.name = t.name;
    a.kind = Actuator::Kind::kTuggerWinch;
    a.rope = rope;
    if (!t.path.empty()) {
      a.body = t.path.front().body;
      a.vertex = t.path.front().index;
    }
    a.loc = t.loc;
    model_.actuators.push_back(a);
    actuator_decls_.push_back({rope_decls_[rope].node, rope_decls_[rope].context, t.name});
    out = static_cast<int>(model_.actuators.size()) - 1;
    return true;
  }

  bool ReadControllerTargets(Controller& c, MapReader& r, const DocNode* body, const DocNode* hook,
                             const DocNode* sheave) {
    const auto kind_of = [&](int a) { return model_.actuators[a].kind; };
    const auto refuse = [&](const DocNode* n, const char* key) {
      if (n != nullptr) {
        Error(n->loc, r.What(key) + ": not used by a controller of this type; remove it");
        return false;
      }
      return true;
    };
    // Every actuator of one of `kinds` (they are of one kind already).
    const auto need_kind = [&](std::initializer_list<Actuator::Kind> kinds, const std::string& noun,
                               const std::string& plural) {
      if (std::find(kinds.begin(), kinds.end(), kind_of(c.actuators[0])) != kinds.end()) {
        return true;
      }
      const DocNode* one = r.node().Find("actuator");
      const bool single = one != nullptr;
      if (one == nullptr) one = &r.node().Find("actuators")->items[0];
      Error(one->loc, r.context() + ": expected " + (single ? "one " + noun : plural) +
                          " to drive, " + Quote(model_.actuators[c.actuators[0]].name) + " is a " +
                          ActuatorKindName(kind_of(c.actuators[0])));
      return false;
    };
    switch (c.kind) {
      case Controller::Kind::kSlewAngle:
        return refuse(body, "body") && refuse(hook, "hook") && refuse(sheave, "sheave") &&
               need_kind({Actuator::Kind::kSlewingGear, Actuator::Kind::kJointDrive},
                         "slewing gear or joint drive", "slewing gears or joint drives");
      case Controller::Kind::kActuator:
        return refuse(body, "body") && refuse(hook, "hook") && refuse(sheave, "sheave");
      case Controller::Kind::kLuffAngle:
      case Controller::Kind::kSpreaderYaw: {
        if (!refuse(hook, "hook") || !refuse(sheave, "sheave")) return false;
        if (body == nullptr) {
          Error(r.node().loc, r.context() +
                                  ": missing key 'body' (the body whose angle is "
                                  "controlled)");
          return false;
        }
        if (!ResolveBody(body, c.crane, r.What("body"), false, c.body)) return false;
        if (c.kind == Controller::Kind::kSpreaderYaw &&
            model_.bodies[c.body].role != BodyRole::kSpreaderBar) {
          Error(body->loc, r.What("body") + ": expected a spreader bar, " +
                               Quote(model_.bodies[c.body].name) + " is a " +
                               RoleNoun(model_.bodies[c.body].role));
          return false;
        }
        if (c.kind == Controller::Kind::kSpreaderYaw) {
          const std::string held = YawHeldBy(c.body);
          if (!held.empty()) {
            Error(body->loc, r.What("body") + ": the yaw of " + Quote(model_.bodies[c.body].name) +
                                 " is fixed by " + held +
                                 ", not by tuggers; a spreader_yaw controller needs a bar that "
                                 "hangs from one hook and turns freely about it");
            return false;
          }
        }
        return true;
      }
      case Controller::Kind::kOutreach:
      case Controller::Kind::kHookHeight:
      case Controller::Kind::kHookBelowTip: {
        if (!refuse(body, "body")) return false;
        if (hook == nullptr) {
          Error(r.node().loc, r.context() + ": missing key 'hook' (the hook it positions)");
          return false;
        }
        if (!ResolveBody(hook, c.crane, r.What("hook"), false, c.body)) return false;
        if (model_.bodies[c.body].role != BodyRole::kHook) {
          Error(hook->loc, r.What("hook") + ": expected a hook, " +
                               Quote(model_.bodies[c.body].name) + " is a " +
                               RoleNoun(model_.bodies[c.body].role));
          return false;
        }
        if (c.kind == Controller::Kind::kHookHeight || c.kind == Controller::Kind::kHookBelowTip) {
          for (int a : c.actuators) {
            if (kind_of(a) != Actuator::Kind::kWinch) {
              Error(r.node().loc, r.context() + ": expected winches to drive, " +
                                      Quote(model_.actuators[a].name) + " is not a winch");
              return false;
            }
          }
        }
        if (c.kind == Controller::Kind::kHookBelowTip) {
          if (sheave == nullptr) {
            Error(r.node().loc, r.context() +
                                    ": missing key 'sheave' ({sheave, on} of the upper "
                                    "block or jib tip)");
            return false;
          }
          MapReader s(*this, sheave, r.What("sheave"));
          if (!s.valid()) return false;
          const DocNode* name = s.Need("sheave", "the sheave name");
          const DocNode* on = s.Need("on", "the body carrying it");
          s.Finish();
          if (name == nullptr || on == nullptr) return false;
          if (!ResolveBody(on, c.crane, s.What("on"), false, c.sheave_body)) return false;
          return ResolveSheave(name, c.sheave_body, s.What("sheave"), c.sheave);
        }
        return refuse(sheave, "sheave");
      }
    }
    return false;
  }

  void ReadLoadCharts(int crane) {
    const DocNode* node =
        crane_nodes_[crane]->IsMap() ? crane_nodes_[crane]->Find("load_charts") : nullptr;
    if (node == nullptr) return;
    const std::string crane_context = "crane " + Quote(model_.cranes[crane].name);
    if (!node->IsMap()) {
      Error(node->loc, crane_context +
                           ": load_charts: expected a mapping of hook names to "
                           "charts, found " +
                           node->Describe());
      return;
    }
    for (const DocNode::Entry& e : node->entries) {
      const std::string context = crane_context + ", load chart " + Quote(e.key);
      LoadChart chart;
      chart.loc = e.key_loc;
      const DocNode key_node = KeyAsNode(e);
      if (!ResolveBody(&key_node, crane, context, false, chart.hook)) continue;
      if (model_.bodies[chart.hook].role != BodyRole::kHook ||
          model_.bodies[chart.hook].crane != crane) {
        Error(e.key_loc,
              context + ": expected a hook of this crane, " + Quote(e.key) + " is not one");
        continue;
      }
      MapReader r(*this, &e.value, context);
      if (!r.valid()) continue;
      const DocNode* radius = r.Need("radius", "a list of increasing radii");
      const DocNode* swl = r.Need("swl", "a list of safe working loads, one per radius");
      const DocNode* hs = r.Get("hs");
      chart.basis = hs != nullptr ? LoadChart::Basis::kSeaState : LoadChart::Basis::kInAir;
      if (const DocNode* b = r.Get("basis")) {
        if (b->IsScalar() && (b->scalar == "in_air" || b->scalar == "sea_state")) {
          chart.basis =
              b->scalar == "in_air" ? LoadChart::Basis::kInAir : LoadChart::Basis::kSeaState;
          if (hs != nullptr && chart.basis == LoadChart::Basis::kInAir) {
            Error(b->loc, r.What("basis") +
                              ": expected 'sea_state' for a chart given per 'hs', got 'in_air'");
          }
        } else {
          Error(b->loc, r.What("basis") + ": expected 'in_air' or 'sea_state', found " +
                            (b->IsScalar() ? Quote(b->scalar) : b->Describe()));
        }
      }
      if (const DocNode* b = r.Get("includes_hook_block")) {
        if (b->IsScalar() && (b->scalar == "true" || b->scalar == "false")) {
          chart.includes_hook_block = b->scalar == "true";
        } else {
          Error(b->loc, r.What("includes_hook_block") + ": expected true or false, found " +
                            (b->IsScalar() ? Quote(b->scalar) : b->Describe()));
        }
      }
      r.Finish();
      if (radius == nullptr || swl == nullptr) continue;
      if (!ReadQuantityList(radius, Dimension::kLength, r.What("radius"), chart.radius) ||
          !CheckIncreasing(radius, r.What("radius"), chart.radius)) {
        continue;
      }
      bool ok = true;
      if (hs == nullptr) {
        std::vector<double> row;
        ok = ReadChartRow(swl, r.What("swl"), chart.radius.size(), row);
        chart.swl.push_back(row);
      } else {
        ok = ReadQuantityList(hs, Dimension::kLength, r.What("hs"), chart.hs) &&
             CheckIncreasing(hs, r.What("hs"), chart.hs);
        if (ok && (!swl->IsSequence() || swl->items.size() != chart.hs.size())) {
          Error(swl->loc, r.What("swl") + ": expected " + std::to_string(chart.hs.size()) +
                              " rows, one list of loads per wave height");
          ok = false;
        }
        for (size_t i = 0; ok && i < chart.hs.size(); ++i) {
          std::vector<double> row;
          ok = ReadChartRow(&swl->items[i], r.What("swl") + "[" + std::to_string(i) + "]",
                            chart.radius.size(), row);
          chart.swl.push_back(row);
        }
      }
      if (ok) model_.load_charts.push_back(chart);
    }
  }

  bool ReadChartRow(const DocNode* n, const std::string& what, size_t count,
                    std::vector<double>& row) {
    if (!ReadQuantityList(n, Dimension::kMass, what, row)) return false;
    if (row.size() != count) {
      Error(n->loc, what + ": expected " + std::to_string(count) + " loads, one per radius, got " +
                        std::to_string(row.size()));
      return false;
    }
    for (size_t i = 0; i < row.size(); ++i) {
      if (!(row[i] > 0.0)) {
        Error(n->items[i].loc,
              what + ": expected positive safe working loads, got " + Quote(n->items[i].scalar));
        return false;
      }
    }
    return true;
  }

  // --- Checks

  void ReadChecks(const DocNode* n) {
    MapReader r(*this, n, "checks");
    if (!r.valid()) return;
    CheckSettings& c = model_.checks;
    if (const DocNode* d = r.Get("daf")) {
      if (d->IsScalar() && d->scalar == "offshore") {
        c.daf_offshore = true;
      } else if (d->IsScalar() && ParseQuantity(d->scalar, Dimension::kDimensionless).ok) {
        double v = 0.0;
        ReadQuantity(d, Dimension::kDimensionless, r.What("daf"), v);
        if (v < 1.0) {
          Error(d->loc, r.What("daf") + ": expected a factor of at least 1 such as '1.1', got " +
                            Quote(d->scalar));
        } else {
          c.daf_offshore = false;
          c.daf = v;
        }
      } else {
        Error(d->loc, r.What("daf") + ": expected 'offshore' or a factor such as '1.1', found " +
                          d->Describe());
      }
    }
    const auto factor = [&](const char* key, double& out) {
      if (const DocNode* f = r.Get(key)) {
        double v = 0.0;
        if (ReadQuantity(f, Dimension::kDimensionless, r.What(key), v)) {
          if (v < 1.0) {
            Error(f->loc, r.What(key) + ": expected a safety factor of at least 1, got " +
                              Quote(f->scalar));
          } else {
            out = v;
          }
        }
      }
    };
    factor("rope_safety_factor", c.rope_safety_factor);
    factor("sling_safety_factor", c.sling_safety_factor);
    factor("tugger_safety_factor", c.tugger_safety_factor);
    if (const DocNode* x = r.Get("clearance")) {
      c.clearance_stated = ReadNonNegative(x, Dimension::kLength, r.What("clearance"), c.clearance);
    }
    if (const DocNode* x = r.Get("max_tilt")) {
      ReadAngleWithin(x, r.What("max_tilt"), 90.0, c.max_tilt);
      c.max_tilt_stated = true;
    }
    if (const DocNode* x = r.Get("weight_contingency")) {
      double v = 0.0;
      if (ReadQuantity(x, Dimension::kDimensionless, r.What("weight_contingency"), v)) {
        if (v < 1.0) {
          Error(x->loc, r.What("weight_contingency") +
                            ": expected a factor of at least 1 such as '1.05', got " +
                            Quote(x->scalar));
        } else {
          c.weight_contingency = v;
          c.weight_contingency_stated = true;
        }
      }
    }
    factor("skew_load_factor", c.skew_load_factor);
    if (const DocNode* x = r.Get("sling_length_tolerance")) {
      ReadPositive(x, Dimension::kLength, r.What("sling_length_tolerance"),
                   c.sling_length_tolerance);
    }
    if (const DocNode* x = r.Get("hs")) ReadNonNegative(x, Dimension::kLength, r.What("hs"), c.hs);
    r.Finish();
  }

  // --- Plan

  Dimension ControllerDimension(const Controller& c) const {
    switch (c.kind) {
      case Controller::Kind::kSlewAngle:
      case Controller::Kind::kLuffAngle:
      case Controller::Kind::kSpreaderYaw:
        return Dimension::kAngle;
      case Controller::Kind::kOutreach:
      case Controller::Kind::kHookHeight:
      case Controller::Kind::kHookBelowTip:
        return Dimension::kLength;
      case Controller::Kind::kActuator: {
        const Actuator::Kind k = model_.actuators[c.actuators[0]].kind;
        return k == Actuator::Kind::kWinch || k == Actuator::Kind::kCylinder ? Dimension::kLength
                                                                             : Dimension::kAngle;
      }
    }
    return Dimension::kLength;
  }

  void ReadPlan(const DocNode* n) {
    if (n == nullptr) return;
    if (!n->IsSequence() || n->items.empty()) {
      Error(n->loc,
            "scene: plan: expected a list of at least one step, such as '- {name: lift, "
            "set: {crane.hoist: 20 m}}', found " +
                (n->IsSequence() ? std::string("an empty list") : n->Describe()));
      return;
    }
    std::vector<int> state(model_.ropes.size(), 0);  // 0 unseen, 1 attached, 2 detached
    controller_in_force_.assign(model_.controllers.size(), false);
    for (size_t i = 0; i < n->items.size(); ++i) {
      const DocNode& item = n->items[i];
      std::string context = "plan step " + std::to_string(i + 1);
      MapReader r(*this, &item, context);
      if (!r.valid()) continue;
      PlanStep step;
      step.loc = item.loc;
      if (ReadName(r.Need("name", "a step name such as 'lift-off'"), r.What("name"), step.name)) {
        for (const PlanStep& other : model_.plan) {
          if (other.name == step.name) {
            Error(item.Find("name")->loc, r.What("name") + ": the name " + Quote(step.name) +
                                              " is already used by an earlier step");
          }
        }
      }
      if (const DocNode* set = r.Get("set")) ReadStepSettings(set, r.What("set"), step);
      for (const PlanStep::Setting& set : step.set) controller_in_force_[set.controller] = true;
      if (const DocNode* a = r.Get("attach")) ReadStepRopes(a, r.What("attach"), step.attach);
      if (const DocNode* d = r.Get("detach")) ReadStepRopes(d, r.What("detach"), step.detach);
      if (const DocNode* t = r.Get("tuggers")) ReadStepTuggers(t, r.What("tuggers"), step);
      if (const DocNode* t = r.Get("supports")) ReadStepSupports(t, r.What("supports"), step);
      if (const DocNode* w = r.Get("wait"))
        ReadNonNegative(w, Dimension::kTime, r.What("wait"), step.wait);
      r.Finish();
      for (size_t k = 0; k < step.attach.size(); ++k) {
        const int rope = step.attach[k];
        if (state[rope] == 1) {
          Error(item.Find("attach")->items[k].loc,
                r.What("attach") + ": " + Quote(model_.ropes[rope].name) + " is already attached");
        }
        if (state[rope] == 0) model_.ropes[rope].initially_active = false;
        state[rope] = 1;
      }
      detach_locs_.emplace_back();
      for (size_t k = 0; k < step.detach.size(); ++k) {
        const int rope = step.detach[k];
        detach_locs_.back().push_back(item.Find("detach")->items[k].loc);
        if (state[rope] == 2 || (state[rope] == 0 && !model_.ropes[rope].initially_active)) {
          Error(item.Find("detach")->items[k].loc,
                r.What("detach") + ": " + Quote(model_.ropes[rope].name) + " is not attached");
        }
        state[rope] = 2;
      }
      model_.plan.push_back(step);
    }
  }

  void ReadStepSettings(const DocNode* n, const std::string& what, PlanStep& step) {
    if (!n->IsMap()) {
      Error(n->loc,
            what + ": expected a mapping of controller names to values, found " + n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      int found = -1;
      std::vector<std::string> names;
      for (size_t c = 0; c < model_.controllers.size(); ++c) {
        if (model_.controllers[c].name == e.key) found = static_cast<int>(c);
        names.push_back(model_.controllers[c].name);
      }
      if (found < 0) {
        if (std::find(rejected_controllers_.begin(), rejected_controllers_.end(), e.key) ==
            rejected_controllers_.end()) {
          Error(e.key_loc, what + ": unknown controller " + Quote(e.key) + Suggest(e.key, names));
        }
        continue;
      }
      PlanStep::Setting s;
      s.controller = found;
      s.loc = e.value.loc;
      if (ReadQuantity(&e.value, ControllerDimension(model_.controllers[found]), what + "." + e.key,
                       s.value)) {
        step.set.push_back(s);
      }
    }
  }

  void ReadStepRopes(const DocNode* n, const std::string& what, std::vector<int>& out) {
    if (!n->IsSequence()) {
      Error(n->loc,
            what + ": expected a list of sling, grommet or tugger names, found " + n->Describe());
      return;
    }
    for (size_t i = 0; i < n->items.size(); ++i) {
      int rope = -1;
      if (ResolveRope(&n->items[i], -1, what + "[" + std::to_string(i) + "]", rope)) {
        out.push_back(rope);
      }
    }
  }

  // supports: {LOAD: 12 m | none}: the plane the load rests on from this step on.
  void ReadStepSupports(const DocNode* n, const std::string& what, PlanStep& step) {
    if (!n->IsMap()) {
      Error(n->loc,
            what + ": expected a mapping of load names to support heights, found " + n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      const DocNode key_node = KeyAsNode(e);
      PlanStep::SupportHeight s;
      if (!ResolveBody(&key_node, -1, what, false, s.body)) continue;
      if (model_.bodies[s.body].supports.vertices.empty()) {
        Error(e.key_loc, what + ": " + Quote(e.key) +
                             " has no supports; give the load "
                             "'supports: {points: [...]}' first");
        continue;
      }
      if (e.value.IsScalar() && e.value.scalar == "none") {
        s.remove = true;
      } else if (!ReadQuantity(&e.value, Dimension::kLength, what + "." + e.key, s.height)) {
        continue;
      }
      step.supports.push_back(s);
    }
  }

  // The controller in force whose tugger winch sets this tugger's tension, or -1.
  int TuggerDriverInForce(int rope) const {
    for (size_t k = 0; k < model_.controllers.size(); ++k) {
      if (!controller_in_force_[k]) continue;
      for (int a : model_.controllers[k].actuators) {
        if (model_.actuators[a].kind == Actuator::Kind::kTuggerWinch &&
            model_.actuators[a].rope == rope) {
          return static_cast<int>(k);
        }
      }
    }
    return -1;
  }

  void ReadStepTuggers(const DocNode* n, const std::string& what, PlanStep& step) {
    if (!n->IsMap()) {
      Error(n->loc,
            what + ": expected a mapping of tugger names to tensions, found " + n->Describe());
      return;
    }
    for (const DocNode::Entry& e : n->entries) {
      const DocNode key_node = KeyAsNode(e);
      int rope = -1;
      if (!ResolveRope(&key_node, -1, what, rope)) continue;
      if (model_.ropes[rope].kind != Rope::Kind::kTugger) {
        Error(e.key_loc, what + ": expected a tugger, " + Quote(e.key) + " is a " +
                             (model_.ropes[rope].kind == Rope::Kind::kRope    ? "crane rope"
                              : model_.ropes[rope].kind == Rope::Kind::kSling ? "sling"
                                                                              : "grommet"));
        continue;
      }
      // A tugger whose tension a spreader_yaw controller solves is not set by hand as well.
      const int driver = TuggerDriverInForce(rope);
      if (driver >= 0) {
        Error(e.key_loc, what + ": the tension of " + Quote(e.key) + " is solved by controller " +
                             Quote(model_.controllers[driver].name) +
                             ", in force from the step that first sets it; change the yaw "
                             "instead");
        continue;
      }
      PlanStep::TuggerTension t;
      t.rope = rope;
      if (ReadNonNegative(&e.value, Dimension::kForce, what + "." + e.key, t.tension)) {
        step.tuggers.push_back(t);
      }
    }
  }

  // What statics needs of the controllers in force, step by step. A reference stays in force
  // once set, so two controllers that share an actuator can never both hold it; and a
  // spreader_yaw controller turns its bar by its tuggers, which must then be attached.
  void CheckPlanInForce() {
    const auto step_name = [&](int i) {
      return "step " + std::to_string(i + 1) + " " + Quote(model_.plan[i].name);
    };
    std::vector<int> since(model_.controllers.size(), -1);  // the step that first sets it
    std::vector<bool> active, reported(model_.ropes.size(), false);
    for (const Rope& r : model_.ropes) active.push_back(r.initially_active);
    for (size_t i = 0; i < model_.plan.size(); ++i) {
      const PlanStep& step = model_.plan[i];
      const std::string context = "plan step " + std::to_string(i + 1);
      std::vector<SourceLoc> set_here(model_.controllers.size());
      for (const PlanStep::Setting& s : step.set) {
        const Controller& c = model_.controllers[s.controller];
        if (since[s.controller] >= 0) continue;
        for (size_t k = 0; k < model_.controllers.size(); ++k) {
          if (since[k] < 0) continue;
          for (int a : c.actuators) {
            const std::vector<int>& other = model_.controllers[k].actuators;
            if (std::find(other.begin(), other.end(), a) == other.end()) continue;
            Error(s.loc, context + ": set." + c.name + ": controller " + Quote(c.name) +
                             " drives " + Quote(model_.actuators[a].name) + ", which controller " +
                             Quote(model_.controllers[k].name) + " drives from " +
                             step_name(since[k]) +
                             " on; a reference stays in force once set, so drive each "
                             "actuator by one controller");
            break;
          }
        }
        since[s.controller] = static_cast<int>(i);
        set_here[s.controller] = s.loc;
      }
      for (int r : step.attach) active[r] = true;
      for (int r : step.detach) active[r] = false;
      for (size_t k = 0; k < model_.controllers.size(); ++k) {
        if (since[k] < 0) continue;
        const Controller& c = model_.controllers[k];
        for (int a : c.actuators) {
          const Actuator& act = model_.actuators[a];
          if (act.kind != Actuator::Kind::kTuggerWinch || active[act.rope] || reported[act.rope]) {
            continue;
          }
          reported[act.rope] = true;
          if (since[k] == static_cast<int>(i)) {
            Error(set_here[k], context + ": set." + c.name + ": controller " + Quote(c.name) +
                                   " turns its bar by tugger " + Quote(act.name) +
                                   ", which is not attached in this step; attach it first");
          } else {
            for (size_t d = 0; d < step.detach.size(); ++d) {
              if (step.detach[d] != act.rope) continue;
              Error(detach_locs_[i][d],
                    context + ": detach[" + std::to_string(d) + "]: tugger " + Quote(act.name) +
                        " turns the bar of controller " + Quote(c.name) + ", in force from " +
                        step_name(since[k]) + " on; it cannot be let go while the yaw is held");
            }
          }
        }
      }
    }
  }

  // --- Whole-model checks

  struct DofUse {
    int actuator;
    int dof;
    int body;  // whose coupling it is
    SourceLoc loc;
    std::string what;
  };

  void CheckActuatorUse() {
    std::vector<int> uses(model_.actuators.size(), 0);
    for (const DofUse& u : dof_users_) {
      const Actuator& a = model_.actuators[u.actuator];
      ++uses[u.actuator];
      if (a.kind == Actuator::Kind::kWinch || a.kind == Actuator::Kind::kCylinder) {
        Error(u.loc, u.what + ": " + Quote(a.name) + " is a " +
                         (a.kind == Actuator::Kind::kWinch ? "winch" : "cylinder") +
                         ", which drives through its rope or its two vertices; leave this DOF "
                         "free");
      } else if (a.kind == Actuator::Kind::kSlewingGear && u.dof < 3) {
        Error(u.loc, u.what + ": slewing gear " + Quote(a.name) +
                         " turns a rotational DOF "
                         "(rx, ry or rz), not " +
                         kDofNames[u.dof]);
      } else if (uses[u.actuator] == 2) {
        Error(u.loc, u.what + ": " + Quote(a.name) +
                         " already drives another DOF; give each "
                         "DOF its own actuator");
      }
    }
    std::vector<bool> winch_used(model_.actuators.size(), false);
    for (const Rope& r : model_.ropes) {
      for (const RopePoint& p : r.path) {
        if (p.kind == RopePoint::Kind::kWinch) winch_used[p.index] = true;
      }
    }
    for (size_t i = 0; i < model_.actuators.size(); ++i) {
      const Actuator& a = model_.actuators[i];
      const bool joint_kind =
          a.kind == Actuator::Kind::kSlewingGear || a.kind == Actuator::Kind::kJointDrive;
      if (joint_kind && uses[i] == 0) {
        Error(a.loc, actuator_decls_[i].context +
                         ": drives no DOF; name it in a body's joint, "
                         "such as 'joint: {rz: " +
                         actuator_decls_[i].short_name + "}'");
      }
      if (a.kind == Actuator::Kind::kWinch && !winch_used[i]) {
        Error(a.loc, actuator_decls_[i].context + ": no rope starts or ends at this winch");
      }
    }
  }

  // Over-determination: at most six suppressed DOF per body over all its couplings.
  // Under-determination: every body must be held, through couplings that fix its translations,
  // ropes, slings or cylinders, by something that leads to the vessel. Rotations left free are
  // held by gravity (a hook aligns itself); tuggers only steady a load and hold nothing.
  void CheckDeterminacy() {
    const int n = static_cast<int>(model_.bodies.size());
    for (int i = 0; i < n; ++i) {
      const Body& b = model_.bodies[i];
      int total = b.primary.SuppressedCount();
      std::string parts =
          std::to_string(b.primary.SuppressedCount()) + " to " + Quote(BodyName(b.primary.parent));
      for (const Coupling& c : b.extra) {
        total += c.SuppressedCount();
        parts += ", " + std::to_string(c.SuppressedCount()) + " to " + Quote(BodyName(c.parent));
      }
      if (total > 6) {
        Error(b.loc, body_decls_[i].context + ": over-determined: its couplings suppress " +
                         std::to_string(total) + " DOF (" + parts +
                         "), a body can take at most 6; free "
                         "the rotations of one coupling ('joint: pinned') or remove a coupling");
      }
    }

    // Union-find over bodies and the vessel (index n).
    std::vector<int> root(n + 1);
    std::iota(root.begin(), root.end(), 0);
    std::function<int(int)> find = [&](int x) {
      return root[x] == x ? x : root[x] = find(root[x]);
    };
    const auto id = [&](int body) { return body == kVessel ? n : body; };
    const auto unite = [&](int a, int b) { root[find(id(a))] = find(id(b)); };
    const auto holds_translation = [](const Coupling& c) {
      return c.dofs[kX].Suppressed() && c.dofs[kY].Suppressed() && c.dofs[kZ].Suppressed();
    };
    for (int i = 0; i < n; ++i) {
      const Body& b = model_.bodies[i];
      if (holds_translation(b.primary)) unite(i, b.primary.parent);
      for (const Coupling& c : b.extra) {
        if (holds_translation(c)) unite(i, c.parent);
      }
    }
    for (const Rope& r : model_.ropes) {
      if (r.kind == Rope::Kind::kTugger) continue;
      for (size_t k = 1; k < r.path.size(); ++k) unite(r.path[k - 1].body, r.path[k].body);
    }
    for (const Actuator& a : model_.actuators) {
      if (a.kind == Actuator::Kind::kCylinder) unite(a.body, a.to_body);
    }
    for (int i = 0; i < n; ++i) {
      if (!model_.bodies[i].supports.vertices.empty()) unite(i, kVessel);
    }
    std::map<int, std::vector<int>> unheld;  // by group root, bodies in file order
    for (int i = 0; i < n; ++i) {
      if (find(i) != find(n)) unheld[find(i)].push_back(i);
    }
    std::vector<std::vector<int>> groups;
    for (auto& [group_root, members] : unheld) groups.push_back(members);
    std::sort(groups.begin(), groups.end());
    for (const std::vector<int>& members : groups) {
      std::string names;
      for (int m : members) names += (names.empty() ? "" : ", ") + Quote(model_.bodies[m].name);
      const int first = members.front();
      const Coupling& c = model_.bodies[first].primary;
      std::string free;
      for (int d = 0; d < 6; ++d) {
        if (!c.dofs[d].Suppressed()) free += (free.empty() ? "" : ", ") + std::string(kDofNames[d]);
      }
      Error(model_.bodies[first].loc,
            body_decls_[first].context + ": under-determined: nothing holds " +
                (members.size() == 1 ? "it" : "the bodies " + names) + " (free DOF " + free +
                "); expected a coupling that fixes its translations, a rope, a sling, a "
                "cylinder or supports leading to the vessel");
    }
  }

  // --- What the time-domain engine can build (engine/physics/scene_world.cpp), refused here
  // where it was written, so that every command refuses the same scenes.

  // The context of a coupling in messages: "crane 'c', hook 'hook'" for the primary one,
  // "crane 'c', hook 'hook': couplings.tie" for an extra one.
  std::string CouplingContext(int body, int index) const {
    const Body& b = model_.bodies[body];
    if (index == 0) return body_decls_[body].context;
    const Coupling& c = b.extra[static_cast<size_t>(index - 1)];
    return body_decls_[body].context + ": couplings." + c.name.substr(b.name.size() + 1);
  }

  const Coupling& CouplingOf(int body, int index) const {
    return index == 0 ? model_.bodies[body].primary
                      : model_.bodies[body].extra[static_cast<size_t>(index - 1)];
  }

  static bool IsPinned(const Coupling& c) {
    return c.dofs[kX].Suppressed() && c.dofs[kY].Suppressed() && c.dofs[kZ].Suppressed() &&
           !c.dofs[kRx].Suppressed() && !c.dofs[kRy].Suppressed() && !c.dofs[kRz].Suppressed();
  }

  bool OnCraneOrVessel(int body, int crane) const {
    return body == kVessel ||
           (model_.bodies[body].role == BodyRole::kCranePart && model_.bodies[body].crane == crane);
  }

  // A crane is driven when every DOF of its parts is fixed or moved by a joint drive or slewing
  // gear and nothing acts between its parts and the vessel alone (a rope or cylinder, a fixed
  // coupling of a hook, load or rigging body): the engine then moves its parts as prescribed
  // instead of simulating them as one multibody.
  bool IsDrivenCrane(int crane) const {
    bool any = false;
    for (const Body& body : model_.bodies) {
      if (body.role != BodyRole::kCranePart || body.crane != crane) continue;
      any = true;
      if (!body.extra.empty()) return false;
      for (const DofMode& d : body.primary.dofs) {
        if (d.kind == DofMode::Kind::kFree) return false;
        if (d.kind != DofMode::Kind::kActuated) continue;
        const Actuator::Kind k = model_.actuators[d.actuator].kind;
        if (k != Actuator::Kind::kJointDrive && k != Actuator::Kind::kSlewingGear) return false;
      }
    }
    if (!any) return false;
    for (const Rope& rope : model_.ropes) {
      if (rope.kind == Rope::Kind::kTugger) continue;
      bool moved = false;
      for (const RopePoint& p : rope.path) moved = moved || !OnCraneOrVessel(p.body, crane);
      if (!moved) return false;
    }
    for (const Actuator& a : model_.actuators) {
      if (a.kind == Actuator::Kind::kCylinder && OnCraneOrVessel(a.body, crane) &&
          OnCraneOrVessel(a.to_body, crane)) {
        return false;
      }
    }
    for (size_t b = 0; b < model_.bodies.size(); ++b) {
      const Body& body = model_.bodies[b];
      if (body.role == BodyRole::kCranePart) continue;
      for (size_t i = 0; i <= body.extra.size(); ++i) {
        const Coupling& k = CouplingOf(static_cast<int>(b), static_cast<int>(i));
        if (k.SuppressedCount() == 6 && k.parent != kVessel && OnCraneOrVessel(k.parent, crane)) {
          return false;
        }
      }
    }
    return true;
  }

  // Crane parts: no closed loops; and on a crane that is not driven (one multibody of one-DOF
  // joints), a parent on the same crane and at most one free or actuated DOF per part.
  void CheckCranePartJoints(const std::vector<bool>& driven) {
    for (size_t i = 0; i < model_.bodies.size(); ++i) {
      const Body& b = model_.bodies[i];
      if (b.role != BodyRole::kCranePart) continue;
      for (size_t e = 0; e < b.extra.size(); ++e) {
        Error(b.extra[e].loc, CouplingContext(static_cast<int>(i), static_cast<int>(e) + 1) +
                                  ": a crane part is placed by its parent alone; extra couplings "
                                  "on crane parts (closed loops) are not supported yet");
      }
      if (!b.extra.empty() || driven[static_cast<size_t>(b.crane)]) continue;
      const Coupling& c = b.primary;
      const std::string crane = Quote(model_.cranes[static_cast<size_t>(b.crane)].name);
      if (c.parent != kVessel && !OnCraneOrVessel(c.parent, b.crane)) {
        const Body& p = model_.bodies[c.parent];
        Error(c.loc, body_decls_[i].context + ": parent: expected the vessel or a body of crane " +
                         crane + ", got " + RoleNoun(p.role) + " " + Quote(p.name) +
                         "; a crane part on another crane or on a hook, load or rigging is not "
                         "supported yet");
      }
      std::string moving;
      int count = 0;
      for (int d = 0; d < 6; ++d) {
        if (c.dofs[d].kind == DofMode::Kind::kFixed) continue;
        moving += (moving.empty() ? "" : ", ") + std::string(kDofNames[d]);
        ++count;
      }
      if (count > 1) {
        Error(c.joint_loc, body_decls_[i].context +
                               ": joint: expected at most one free or actuated DOF, found " +
                               std::to_string(count) + " (" + moving +
                               "); multi-DOF joints on crane parts are supported only when every "
                               "DOF of the crane is fixed or set by a joint drive or slewing gear");
      }
    }
  }

  // Hooks, loads and rigging: couplings that are free, pinned or fixed, with no actuated DOF.
  void CheckHangingCouplings() {
    for (const DofUse& u : dof_users_) {
      const Actuator& a = model_.actuators[u.actuator];
      const Body& b = model_.bodies[u.body];
      if (b.role == BodyRole::kCranePart) continue;
      if (a.kind == Actuator::Kind::kWinch || a.kind == Actuator::Kind::kCylinder) continue;
      Error(u.loc, u.what + ": expected fixed or free, got " + ActuatorKindName(a.kind) + " " +
                       Quote(a.name) + "; only crane parts take actuated DOF");
    }
    for (size_t i = 0; i < model_.bodies.size(); ++i) {
      const Body& b = model_.bodies[i];
      if (b.role == BodyRole::kCranePart) continue;
      for (size_t e = 0; e <= b.extra.size(); ++e) {
        const Coupling& c = CouplingOf(static_cast<int>(i), static_cast<int>(e));
        bool actuated = false;
        std::string fixed, free;
        for (int d = 0; d < 6; ++d) {
          actuated = actuated || c.dofs[d].kind == DofMode::Kind::kActuated;
          std::string& list = c.dofs[d].Suppressed() ? fixed : free;
          list += (list.empty() ? "" : ", ") + std::string(kDofNames[d]);
        }
        const int n = c.SuppressedCount();
        if (actuated || n == 0 || n == 6 || IsPinned(c)) continue;
        Error(c.joint_loc, CouplingContext(static_cast<int>(i), static_cast<int>(e)) +
                               ": joint: expected free, pinned (x, y, z fixed) or fixed, found " +
                               fixed + " fixed and " + free +
                               " free; other mixes are not supported yet on a " + RoleNoun(b.role));
      }
    }
  }

  // The multibody the engine simulates each body in: one per crane that is not driven, one per
  // tree of hooks, loads and rigging joined by pinned or fixed couplings; -1 for the parts of a
  // driven crane, which move as prescribed.
  std::vector<int> Multibodies(const std::vector<bool>& driven) const {
    const int n = static_cast<int>(model_.bodies.size());
    std::vector<int> root(static_cast<size_t>(n));
    std::iota(root.begin(), root.end(), 0);
    std::function<int(int)> find = [&](int x) {
      return root[x] == x ? x : root[x] = find(root[x]);
    };
    for (int i = 0; i < n; ++i) {
      const Body& b = model_.bodies[i];
      if (b.role == BodyRole::kCranePart) continue;
      for (size_t e = 0; e <= b.extra.size(); ++e) {
        const Coupling& c = CouplingOf(i, static_cast<int>(e));
        if (c.SuppressedCount() == 0 || c.parent == kVessel) continue;
        if (model_.bodies[c.parent].role == BodyRole::kCranePart) continue;
        root[find(i)] = find(c.parent);
      }
    }
    std::vector<int> multi(static_cast<size_t>(n), -1);
    for (int i = 0; i < n; ++i) {
      const Body& b = model_.bodies[i];
      if (b.role == BodyRole::kCranePart) {
        if (!driven[static_cast<size_t>(b.crane)]) multi[i] = n + b.crane;
      } else {
        multi[i] = find(i);
      }
    }
    return multi;
  }

  // A rope row pulls on one or two multibodies; a cylinder's length row on one or two.
  void CheckRowBodies(const std::vector<int>& multi) {
    const auto movable = [&](const std::vector<int>& on) {
      std::vector<int> seen, first;  // multibodies, and the first body seen on each
      for (int b : on) {
        if (b == kVessel || multi[b] < 0) continue;
        if (std::find(seen.begin(), seen.end(), multi[b]) != seen.end()) continue;
        seen.push_back(multi[b]);
        first.push_back(b);
      }
      return first;
    };
    for (size_t r = 0; r < model_.ropes.size(); ++r) {
      const Rope& rope = model_.ropes[r];
      if (rope.kind == Rope::Kind::kTugger) continue;
      std::vector<int> on;
      for (const RopePoint& p : rope.path) on.push_back(p.body);
      const std::vector<int> bodies = movable(on);
      const DocNode* path = rope_decls_[r].node->Find("path");
      const SourceLoc& loc = path != nullptr ? path->loc : rope.loc;
      if (bodies.empty()) {
        Error(loc, rope_decls_[r].context +
                       ": path: every point is on the vessel or on a crane moved by its drives "
                       "alone; expected a rope that pulls on a body that moves");
      } else if (bodies.size() > 2) {
        std::string names;
        for (int b : bodies) names += (names.empty() ? "" : ", ") + Quote(model_.bodies[b].name);
        Error(loc, rope_decls_[r].context +
                       ": path: expected points on at most two assemblies "
                       "that move apart (a crane and a hook, or two trees of "
                       "hooks, loads and rigging), found " +
                       std::to_string(bodies.size()) + " (" + names +
                       "); a rope over more is not supported yet");
      }
    }
    for (size_t a = 0; a < model_.actuators.size(); ++a) {
      const Actuator& act = model_.actuators[a];
      if (act.kind != Actuator::Kind::kCylinder || !movable({act.body, act.to_body}).empty()) {
        continue;
      }
      Error(act.loc, actuator_decls_[a].context +
                         ": both ends are on the vessel or on cranes moved by their drives alone; "
                         "expected a cylinder that moves a body");
    }
  }

  void CheckEngineLimits() {
    std::vector<bool> driven(model_.cranes.size());
    for (size_t c = 0; c < model_.cranes.size(); ++c)
      driven[c] = IsDrivenCrane(static_cast<int>(c));
    CheckCranePartJoints(driven);
    CheckHangingCouplings();
    CheckRowBodies(Multibodies(driven));
  }

  Diagnostics& diag_;
  SceneModel model_;
  std::vector<BodyDecl> body_decls_;
  std::vector<ActuatorDecl> actuator_decls_;
  std::vector<RopeDecl> rope_decls_;
  std::vector<const DocNode*> crane_nodes_;
  std::vector<std::unique_ptr<MapReader>> crane_readers_;
  std::vector<std::unique_ptr<MapReader>> body_readers_;
  std::vector<DofUse> dof_users_;
  // Declared, but with an error already reported: not "unknown" when named later.
  std::vector<std::string> rejected_controllers_;
  std::vector<bool> controller_in_force_;            // per controller, while reading the plan
  std::vector<std::vector<SourceLoc>> detach_locs_;  // per plan step, per detached rope
  std::vector<std::string> rejected_bodies_;
};

MapReader::MapReader(Compiler& compiler, const DocNode* node, std::string context)
    : compiler_(compiler), node_(node), context_(std::move(context)) {
  if (node_ == nullptr) return;
  if (!node_->IsMap()) {
    compiler_.Error(node_->loc,
                    context_ + ": expected a mapping of keys, found " + node_->Describe());
    return;
  }
  valid_ = true;
}

const DocNode* MapReader::Get(const std::string& key) {
  if (!valid_) return nullptr;
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  return node_->Find(key);
}

const DocNode* MapReader::Need(const std::string& key, const std::string& expected) {
  const DocNode* n = Get(key);
  if (n == nullptr && valid_) {
    compiler_.Error(node_->loc,
                    context_ + ": missing key '" + key + "' (expected " + expected + ")");
  }
  return n;
}

void MapReader::Finish() {
  if (!valid_) return;
  for (const DocNode::Entry& e : node_->entries) {
    if (std::find(known_.begin(), known_.end(), e.key) != known_.end()) continue;
    std::vector<std::string> sorted = known_;
    std::sort(sorted.begin(), sorted.end());
    std::string list;
    for (const std::string& k : sorted) list += (list.empty() ? "" : ", ") + k;
    compiler_.Error(e.key_loc, context_ + ": unknown key '" + e.key + "'" + Suggest(e.key, known_) +
                                   " (known keys: " + list + ")");
  }
  valid_ = false;  // report once
}

}  // namespace

std::optional<SceneModel> CompileDocument(const DocNode& document, Diagnostics& diagnostics) {
  Compiler compiler(diagnostics);
  return compiler.Run(document);
}

std::optional<SceneModel> CompileScene(const std::string& path,
                                       const std::vector<Override>& overrides,
                                       Diagnostics& diagnostics) {
  std::optional<DocNode> doc = LoadDocument(path, overrides, diagnostics);
  if (!doc) return std::nullopt;
  return CompileDocument(*doc, diagnostics);
}

}  // namespace liftplan
