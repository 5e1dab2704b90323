#include "tests/benchmarks/mujoco_lift.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "engine/model/rope_path.h"

namespace liftplan {
namespace {

[[noreturn]] void Refuse(const std::string& what) {
  throw std::invalid_argument("MuJoCo model: " + what);
}

bool Floating(const SceneModel& model, int b) {
  return b != kVessel && model.bodies[b].role != BodyRole::kCranePart;
}

// A pin or fixed coupling between two floating bodies.
struct Edge {
  int a = -1, b = -1;    // bodies
  int va = -1, vb = -1;  // their vertices at the joint (-1: the origin)
  bool pinned = true;    // else fixed
  bool used = false;
};

// Classifies a coupling of `child`: none (all DOF free), or an edge; refuses the rest.
void AddCoupling(const SceneModel& model, int child, const Coupling& c, std::vector<Edge>& edges) {
  const Body& body = model.bodies[child];
  bool all_free = true, translations_fixed = true, rotations_free = true, all_fixed = true;
  for (int i = 0; i < 6; ++i) {
    const DofMode::Kind k = c.dofs[i].kind;
    all_free = all_free && k == DofMode::Kind::kFree;
    all_fixed = all_fixed && k == DofMode::Kind::kFixed;
    if (i < 3) translations_fixed = translations_fixed && k == DofMode::Kind::kFixed;
    if (i >= 3) rotations_free = rotations_free && k == DofMode::Kind::kFree;
  }
  if (all_free) return;
  if (!Floating(model, c.parent)) {
    Refuse("body '" + body.name + "': a coupling to the vessel or a crane part that is not free");
  }
  if (!(all_fixed || (translations_fixed && rotations_free))) {
    Refuse("body '" + body.name + "': only pinned and fixed couplings between bodies");
  }
  Edge e;
  e.a = c.parent;
  e.va = c.parent_vertex;
  e.b = child;
  e.vb = c.child_vertex;
  e.pinned = !all_fixed;
  edges.push_back(e);
}

std::string Num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::string Vec(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

std::string Quat(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}

Eigen::Vector3d VertexOf(const Body& body, int v) {
  return v < 0 ? Eigen::Vector3d::Zero() : body.vertices[v].p_B;
}

struct Writer {
  const SceneModel& model;
  const MujocoLiftState& state;
  std::vector<std::vector<int>> children;  // per body, in the MuJoCo tree
  std::vector<int> parent;                 // per body, -1 for roots and fixed bodies
  std::vector<std::string> joint;          // per body: the joint element inside it
  std::vector<std::string> sites;          // per body: site elements
  std::string world_sites;
  int site_count = 0;

  // A site at `p` (V frame) on scene body `b` (the world when it is not floating).
  std::string Site(int b, const Eigen::Vector3d& p) {
    const std::string name = "s" + std::to_string(site_count++);
    if (!Floating(model, b)) {
      world_sites += "    <site name=\"" + name + "\" pos=\"" + Vec(p) + "\"/>\n";
    } else {
      const Pose& X = state.poses[b];
      sites[b] += "<site name=\"" + name + "\" pos=\"" + Vec(X.R.transpose() * (p - X.p)) + "\"/>";
    }
    return name;
  }

  void BodyXml(int b, std::string& out, int depth) const {
    const Body& body = model.bodies[b];
    const Pose& X = state.poses[b];
    Pose rel = X;
    if (parent[b] >= 0) {
      const Pose& P = state.poses[parent[b]];
      rel.R = P.R.transpose() * X.R;
      rel.p = P.R.transpose() * (X.p - P.p);
    }
    const std::string pad(2 * depth + 4, ' ');
    const Eigen::Matrix3d& I = body.inertia_B;
    out += pad + "<body name=\"b" + std::to_string(b) + "\" pos=\"" + Vec(rel.p) + "\" quat=\"" +
           Quat(rel.R) + "\">\n";
    out += pad + "  " + joint[b] + "\n";
    out += pad + "  <inertial pos=\"" + Vec(body.cog_B) + "\" mass=\"" + Num(body.mass) +
           "\" fullinertia=\"" + Num(I(0, 0)) + " " + Num(I(1, 1)) + " " + Num(I(2, 2)) + " " +
           Num(I(0, 1)) + " " + Num(I(0, 2)) + " " + Num(I(1, 2)) + "\"/>\n";
    if (!sites[b].empty()) out += pad + "  " + sites[b] + "\n";
    for (int c : children[b]) BodyXml(c, out, depth + 1);
    out += pad + "</body>\n";
  }
};

// Kinematic trees of the floating bodies: roots get a free joint, every other body the joint of
// the edge that reaches it first (breadth first from the root).
void BuildTrees(const SceneModel& model, Writer& w, std::vector<int>& roots) {
  const int n = static_cast<int>(model.bodies.size());
  std::vector<Edge> edges;
  for (int b = 0; b < n; ++b) {
    if (!Floating(model, b)) continue;
    const Body& body = model.bodies[b];
    if (!body.supports.vertices.empty()) Refuse("body '" + body.name + "': supports");
    AddCoupling(model, b, body.primary, edges);
    for (const Coupling& c : body.extra) AddCoupling(model, b, c, edges);
  }
  std::vector<bool> placed(n, false);
  for (int root = 0; root < n; ++root) {
    if (!Floating(model, root) || placed[root]) continue;
    roots.push_back(root);
    placed[root] = true;
    w.joint[root] = "<freejoint/>";
    std::deque<int> queue = {root};
    while (!queue.empty()) {
      const int x = queue.front();
      queue.pop_front();
      for (Edge& e : edges) {
        if (e.used || (e.a != x && e.b != x)) continue;
        e.used = true;
        const int y = e.a == x ? e.b : e.a;
        const int vy = e.a == x ? e.vb : e.va;
        if (placed[y]) Refuse("body '" + model.bodies[y].name + "': a coupling closes a loop");
        placed[y] = true;
        w.parent[y] = x;
        w.children[x].push_back(y);
        w.joint[y] =
            e.pinned ? "<joint type=\"ball\" pos=\"" + Vec(VertexOf(model.bodies[y], vy)) + "\"/>"
                     : std::string();
        queue.push_back(y);
      }
    }
  }
}

int WinchOf(const Rope& rope) {
  for (const RopePoint* p : {&rope.path.front(), &rope.path.back()}) {
    if (p->kind == RopePoint::Kind::kWinch) return p->index;
  }
  return -1;
}

MujocoLift* g_active = nullptr;

}  // namespace

MujocoLiftState MujocoLiftStateOf(const StaticsResult& r) {
  MujocoLiftState s;
  s.poses = r.poses;
  s.actuator = r.actuator_value;
  for (const RopeState& rope : r.ropes) {
    s.rope_active.push_back(rope.active);
    s.tugger_tension.push_back(rope.line_tension);
    s.touched.push_back(rope.touched);
  }
  return s;
}

MujocoLiftModel WriteMujocoLift(const SceneModel& model, const MujocoLiftState& state,
                                double time_step) {
  const int n = static_cast<int>(model.bodies.size());
  Writer w{model,
           state,
           std::vector<std::vector<int>>(n),
           std::vector<int>(n, -1),
           std::vector<std::string>(n),
           std::vector<std::string>(n),
           "",
           0};
  std::vector<int> roots;
  BuildTrees(model, w, roots);

  MujocoLiftModel out;
  const Kinematics kin(model);
  std::string tendons;
  for (size_t r = 0; r < model.ropes.size(); ++r) {
    const Rope& rope = model.ropes[r];
    if (!state.rope_active[r] || rope.path.empty()) continue;
    const RopePath path = ComputeRopePath(model, kin, rope, state.poses, state.touched[r]);
    std::vector<const RopeSpan*> moving;
    for (const RopeSpan& span : path.spans) {
      if (Floating(model, span.body_a) || Floating(model, span.body_b)) moving.push_back(&span);
    }
    if (moving.size() != 1) {
      Refuse("rope '" + rope.name + "': " + std::to_string(moving.size()) +
             " moving spans; one is supported");
    }
    const RopeSpan& span = *moving.front();
    if (rope.kind == Rope::Kind::kTugger) {
      if (Floating(model, span.body_a) == Floating(model, span.body_b)) {
        Refuse("tugger '" + rope.name + "': one end on the vessel, one on a body");
      }
      const bool a_moves = Floating(model, span.body_a);
      MujocoTugger t;
      t.rope = static_cast<int>(r);
      t.body = a_moves ? span.body_a : span.body_b;  // scene index until compiled
      t.anchor = a_moves ? span.p_b : span.p_a;
      t.tension = state.tugger_tension[r] * span.multiplicity;
      t.half_weight = 0.5 * rope.weight * span.multiplicity;
      t.site_name = w.Site(t.body, a_moves ? span.p_a : span.p_b);
      out.tuggers.push_back(t);
      continue;
    }
    MujocoTendon t;
    t.rope = static_cast<int>(r);
    t.winch = WinchOf(rope);
    t.multiplicity = span.multiplicity;
    t.fixed = path.length - span.multiplicity * span.Length();
    t.unstretched = UnstretchedLength(rope, t.winch >= 0 ? state.actuator[t.winch] : 0.0);
    t.stiffness = rope.ea / t.unstretched;
    t.body_a = span.body_a;  // scene indices until compiled
    t.body_b = span.body_b;
    t.half_weight = 0.5 * rope.weight * span.multiplicity;
    const std::string sa = w.Site(span.body_a, span.p_a);
    const std::string sb = w.Site(span.body_b, span.p_b);
    const double l0 = (t.unstretched - t.fixed) / t.multiplicity;
    const double d = MujocoLift::kImpedance;
    tendons += "    <spatial name=\"t" + std::to_string(out.tendons.size()) +
               "\" limited=\"true\" range=\"0 " + Num(l0) + "\" solimplimit=\"" + Num(d) + " " +
               Num(d) + " 0.001 0.5 2\">\n      <site site=\"" + sa + "\"/>\n      <site site=\"" +
               sb + "\"/>\n    </spatial>\n";
    out.tendons.push_back(t);
  }

  const Eigen::Vector3d g = GravityInVessel(model);
  std::string xml = "<mujoco model=\"liftplan\">\n";
  xml += "  <option timestep=\"" + Num(time_step) + "\" gravity=\"" + Vec(g) +
         "\" integrator=\"Euler\"/>\n";
  xml += "  <worldbody>\n" + w.world_sites;
  for (int root : roots) w.BodyXml(root, xml, 0);
  xml += "  </worldbody>\n  <tendon>\n" + tendons + "  </tendon>\n</mujoco>\n";
  out.xml = xml;
  return out;
}

MujocoLift::MujocoLift(const SceneModel& model, const MujocoLiftState& state, double time_step)
    : model_(model), h_(time_step), payout_(state.actuator), target_(state.actuator) {
  if (g_active != nullptr) throw std::logic_error("one MujocoLift at a time");
  lift_ = WriteMujocoLift(model, state, time_step);
  gravity_ = GravityInVessel(model);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "lift.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(lift_.xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: no room for the model in the VFS");
  }
  std::copy(lift_.xml.begin(), lift_.xml.end(), static_cast<char*>(vfs->filedata[0]));
  char error[1000] = "";
  m_ = mj_loadXML(file, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (m_ == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error + "\n" + lift_.xml);
  d_ = mj_makeData(m_);

  const auto body_id = [&](int b) {
    if (!Floating(model, b)) return 0;
    return mj_name2id(m_, mjOBJ_BODY, ("b" + std::to_string(b)).c_str());
  };
  lift_.mj_body.resize(model.bodies.size());
  for (size_t b = 0; b < model.bodies.size(); ++b) lift_.mj_body[b] = body_id(static_cast<int>(b));
  tendon_of_rope_.assign(model.ropes.size(), -1);
  for (size_t t = 0; t < lift_.tendons.size(); ++t) {
    MujocoTendon& ten = lift_.tendons[t];
    ten.body_a = body_id(ten.body_a);
    ten.body_b = body_id(ten.body_b);
    tendon_of_rope_[ten.rope] = static_cast<int>(t);
    const int adr = m_->tendon_adr[t];
    lift_.site_a.push_back(m_->wrap_objid[adr]);
    lift_.site_b.push_back(m_->wrap_objid[adr + 1]);
    SetUnstretched(t, ten.unstretched);
  }
  for (size_t i = 0; i < lift_.tuggers.size(); ++i) {
    MujocoTugger& t = lift_.tuggers[i];
    t.site = mj_name2id(m_, mjOBJ_SITE, t.site_name.c_str());
    t.body = body_id(t.body);
  }
  g_active = this;
  mjcb_passive = &MujocoLift::Passive;
  mj_forward(m_, d_);
}

MujocoLift::~MujocoLift() {
  mjcb_passive = nullptr;
  g_active = nullptr;
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void MujocoLift::SetUnstretched(size_t t, double l0) {
  MujocoTendon& ten = lift_.tendons[t];
  const Rope& rope = model_.ropes[ten.rope];
  const double m = ten.multiplicity;
  ten.unstretched = l0;
  ten.stiffness = rope.ea / l0;
  const double k_t = m * m * ten.stiffness;
  const double a0 = m_->tendon_invweight0[t];
  const double c_t = 2.0 * rope.damping * std::sqrt(k_t / a0);
  const double d = kImpedance;
  m_->tendon_range[2 * t + 1] = (l0 - ten.fixed) / m;
  m_->tendon_solref_lim[2 * t] = -(1.0 - d) * a0 * k_t;
  m_->tendon_solref_lim[2 * t + 1] = -(1.0 - d) * a0 * c_t;
}

void MujocoLift::UseDefaultSolref() {
  for (int t = 0; t < m_->ntendon; ++t) {
    m_->tendon_solref_lim[2 * t] = 0.02;
    m_->tendon_solref_lim[2 * t + 1] = 1.0;
    m_->tendon_solimp_lim[5 * t] = 0.9;
    m_->tendon_solimp_lim[5 * t + 1] = 0.95;
  }
}

void MujocoLift::Passive(const mjModel* m, mjData* d) {
  const MujocoLift* self = g_active;
  if (self == nullptr || m != self->m_) return;
  const mjtNum zero[3] = {0, 0, 0};
  const auto apply = [&](int body, const mjtNum* point, const Eigen::Vector3d& f) {
    if (body <= 0) return;
    const mjtNum force[3] = {f.x(), f.y(), f.z()};
    mj_applyFT(m, d, force, zero, point, body, d->qfrc_passive);
  };
  const MujocoLiftModel& lift = self->lift_;
  for (size_t t = 0; t < lift.tendons.size(); ++t) {
    const MujocoTendon& ten = lift.tendons[t];
    if (ten.half_weight <= 0) continue;
    const Eigen::Vector3d w = ten.half_weight * d->ten_length[t] * self->gravity_;
    apply(ten.body_a, d->site_xpos + 3 * lift.site_a[t], w);
    apply(ten.body_b, d->site_xpos + 3 * lift.site_b[t], w);
  }
  for (const MujocoTugger& t : lift.tuggers) {
    const mjtNum* q = d->site_xpos + 3 * t.site;
    const Eigen::Vector3d to_anchor = t.anchor - Eigen::Vector3d(q[0], q[1], q[2]);
    const double length = to_anchor.norm();
    if (length < 1e-9) continue;
    apply(t.body, q, t.tension / length * to_anchor + t.half_weight * length * self->gravity_);
  }
}

void MujocoLift::Step() {
  for (size_t t = 0; t < lift_.tendons.size(); ++t) {
    const int a = lift_.tendons[t].winch;
    if (a < 0 || payout_[a] == target_[a]) continue;
    const double speed = model_.actuators[a].speed.At(LineTension(lift_.tendons[t].rope));
    payout_[a] += std::clamp(target_[a] - payout_[a], -speed * h_, speed * h_);
    SetUnstretched(t, payout_[a]);
  }
  mj_step(m_, d_);
}

void MujocoLift::SetWinchTarget(int actuator, double payout) { target_[actuator] = payout; }
double MujocoLift::WinchPayout(int actuator) const { return payout_[actuator]; }

int MujocoLift::TendonOf(int rope) const {
  const int t = tendon_of_rope_.at(rope);
  if (t < 0) throw std::invalid_argument("rope " + std::to_string(rope) + " is no tendon");
  return t;
}

const MujocoTendon& MujocoLift::Tendon(int rope) const { return lift_.tendons[TendonOf(rope)]; }

double MujocoLift::LineTension(int rope) const {
  const int t = TendonOf(rope);
  for (int i = 0; i < d_->nefc; ++i) {
    if (d_->efc_type[i] == mjCNSTR_LIMIT_TENDON && d_->efc_id[i] == t) {
      return d_->efc_force[i] / lift_.tendons[t].multiplicity;
    }
  }
  return 0.0;
}

double MujocoLift::TendonLength(int rope) const { return d_->ten_length[TendonOf(rope)]; }

Eigen::Vector3d MujocoLift::BodyPosition(int body) const {
  const mjtNum* x = d_->xpos + 3 * lift_.mj_body.at(body);
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

double MujocoLift::Time() const { return d_->time; }

void MujocoLift::SetSettlingDamping(double rate_per_sec) {
  for (int i = 0; i < m_->nv; ++i) m_->dof_damping[i] = rate_per_sec * m_->dof_M0[i];
}

void MujocoLift::PushRoots(const Eigen::Vector3d& v) {
  for (int j = 0; j < m_->njnt; ++j) {
    if (m_->jnt_type[j] != mjJNT_FREE) continue;
    for (int i = 0; i < 3; ++i) d_->qvel[m_->jnt_dofadr[j] + i] = v[i];
  }
}

}  // namespace liftplan
