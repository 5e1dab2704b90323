// StaticsSolver: one solve as named stages over the problem of problem.h (set up the warm
// start, solve directly with the rope-weight fixed point, continue the references in parts
// when that stalls, then once more with friction by return mapping where there are supports,
// diagnose a failure, then the loads at every coupling and crane base).
#include "engine/statics/statics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "engine/model/rope_path.h"
#include "engine/statics/diagnosis.h"
#include "engine/statics/problem.h"
#include "engine/statics/solver.h"

namespace liftplan {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using statics_detail::Evaluation;
using statics_detail::Newton;
using statics_detail::NewtonOutcome;
using statics_detail::Problem;
using statics_detail::State;

// Newton until the rope-weight lumps agree with the converged geometry: each pass solves with
// the lumps fixed (a conservative load), then takes the lumps of its answer.
NewtonOutcome SolveWithLumps(Problem& problem, Newton& newton, const StaticsResult& tol,
                             State& state, Evaluation& eval, int max_iterations) {
  NewtonOutcome total;
  statics_detail::RopeLumps lumps = problem.LumpsFor(eval);
  for (int pass = 0; pass < 16; ++pass) {
    NewtonOutcome out = newton.Run(state, eval, max_iterations - total.iterations);
    out.iterations += total.iterations;
    total = out;
    if (!out.converged) return total;
    const statics_detail::RopeLumps next = problem.LumpsFor(eval);
    const bool slipped = !problem.return_mapping() && problem.UpdateSlip(eval);
    const bool lumps_moved = problem.LumpChange(next, lumps) > 0.1 * tol.force_tolerance;
    if (!slipped && !lumps_moved) return total;
    lumps = next;
    problem.SetLumps(lumps);
    problem.Evaluate(state, eval);
  }
  return total;
}

// The references moved from the warm start's values to the targets in `parts` equal parts,
// each solved from the last.
NewtonOutcome Continue(Problem& problem, Newton& newton, const StaticsResult& tol, State& state,
                       Evaluation& eval, const std::vector<double>& from, int parts,
                       int max_iterations) {
  NewtonOutcome total;
  for (int k = 1; k <= parts; ++k) {
    problem.SetReferences(from, static_cast<double>(k) / parts);
    problem.Evaluate(state, eval);
    NewtonOutcome out = SolveWithLumps(problem, newton, tol, state, eval, max_iterations);
    out.iterations += total.iterations;
    total = out;
    if (!out.converged) break;
  }
  problem.SetReferences(from, 1.0);
  return total;
}

// The solve again from the warm start with friction by return mapping (statics_detail::ReturnMap):
// the last resort of a solve whose support points did not settle on stick or slip with the
// active set. The friction force then never exceeds mu N, so it vanishes with the normal force
// as a point lifts off or lands and follows the way the point slides. On success `state` and
// `eval` are its answer; else the problem is left as it was (the active set's friction and
// lumps, for the diagnosis of the last iterate).
NewtonOutcome ReturnMapped(Problem& problem, Newton& newton, const StaticsResult& tol,
                           const State& start, int max_iterations, State& state, Evaluation& eval) {
  const statics_detail::RopeLumps lumps = problem.lumps();
  problem.SetReturnMapping(true);
  State trial = start;
  Evaluation trial_eval;
  problem.Evaluate(trial, trial_eval);
  problem.SetLumps(problem.LumpsFor(trial_eval));
  problem.Evaluate(trial, trial_eval);
  const NewtonOutcome out = SolveWithLumps(problem, newton, tol, trial, trial_eval, max_iterations);
  if (out.converged) {
    state = std::move(trial);
    eval = std::move(trial_eval);
  } else {
    problem.SetReturnMapping(false);
    problem.SetLumps(lumps);
  }
  return out;
}

// Loads: rope states, and the wrench at every coupling from the leaves to the vessel.
void Loads(const SceneModel& model, const Kinematics& kin, const Problem& problem,
           const State& state, const Evaluation& eval, StaticsResult& result) {
  const Configuration& config = state.config;
  result.poses = eval.poses;
  result.ropes = eval.ropes;
  result.support_reaction = eval.support_reaction;
  const size_t nb = model.bodies.size();
  std::vector<Vector3d> f(nb, Vector3d::Zero()), m(nb, Vector3d::Zero()), o(nb);
  for (size_t b = 0; b < nb; ++b) o[b] = kin.CouplingPoint(eval.poses, config, static_cast<int>(b));
  for (const statics_detail::AppliedForce& af : eval.forces) {
    if (af.body == kVessel) continue;
    f[af.body] += af.force;
    m[af.body] += (af.point - o[af.body]).cross(af.force) + af.moment;
  }
  const std::vector<int>& order = kin.order();
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int b = *it;
    const int p = model.bodies[b].primary.parent;
    if (p != kVessel) {
      f[p] += f[b];
      m[p] += m[b] + (o[b] - o[p]).cross(f[b]);
    }
  }
  result.couplings.resize(nb);
  for (size_t b = 0; b < nb; ++b) result.couplings[b] = Wrench{-f[b], -m[b], o[b]};
  int row = 0;
  for (size_t b = 0; b < nb; ++b) {
    for (size_t e = 0; e < model.bodies[b].extra.size(); ++e) {
      Wrench w;
      const Coupling& c = model.bodies[b].extra[e];
      const Pose& X_b = eval.poses[b];
      w.point = X_b.Apply(c.child_vertex >= 0 ? model.bodies[b].vertices[c.child_vertex].p_B
                                              : Vector3d::Zero());
      const Pose X_t = c.parent == kVessel ? Pose{} : eval.poses[c.parent];
      for (int d = 0; d < 6; ++d) {
        if (!c.dofs[d].Suppressed()) continue;
        const double lambda = state.lambda[row++];
        if (d < 3)
          w.force += lambda * X_t.R.col(d);
        else
          w.moment += lambda * (X_t.R * RotationZYX(c.rotation)).col(d - 3);
      }
      result.extra_couplings.push_back(w);
    }
  }
  result.bases.resize(model.cranes.size());
  for (size_t k = 0; k < model.cranes.size(); ++k) {
    Wrench& w = result.bases[k];
    w.point = model.cranes[k].base;
    for (int b : model.cranes[k].bodies) {
      if (model.bodies[b].primary.parent != kVessel) continue;
      w.force += -f[b];
      w.moment += -(m[b] + (o[b] - w.point).cross(f[b]));
    }
  }
  result.actuator_value = config.actuator;
  result.constraint_forces.assign(state.lambda.data(), state.lambda.data() + state.lambda.size());
  result.actuator_load.assign(model.actuators.size(), 0.0);
  for (size_t b = 0; b < nb; ++b) {
    const Coupling& c = model.bodies[b].primary;
    const Matrix3d R_P = kin.ParentAxes(eval.poses, static_cast<int>(b));
    const Vector3d& a = config.angles[b];
    for (int d = 0; d < 6; ++d) {
      if (c.dofs[d].kind != DofMode::Kind::kActuated) continue;
      Vector3d axis;
      if (d < 3)
        axis = R_P.col(d);
      else if (d == 5)
        axis = R_P * Vector3d::UnitZ();
      else if (d == 4)
        axis = R_P * Eigen::AngleAxisd(a.z(), Vector3d::UnitZ()).toRotationMatrix() *
               Vector3d::UnitY();
      else
        axis = R_P *
               (Eigen::AngleAxisd(a.z(), Vector3d::UnitZ()) *
                Eigen::AngleAxisd(a.y(), Vector3d::UnitY()))
                   .toRotationMatrix() *
               Vector3d::UnitX();
      const Wrench& w = result.couplings[b];
      result.actuator_load[c.dofs[d].actuator] = d < 3 ? w.force.dot(axis) : w.moment.dot(axis);
    }
  }
  for (size_t r = 0; r < model.ropes.size(); ++r) {
    const Rope& rope = model.ropes[r];
    if (!rope.path.empty() && rope.path.front().kind == RopePoint::Kind::kWinch) {
      result.actuator_load[rope.path.front().index] = result.ropes[r].line_tension;
    }
  }
  for (int i = 0; i < problem.row_count(); ++i) {
    const statics_detail::ConstraintRow& cr = problem.rows()[i];
    if (cr.kind == statics_detail::ConstraintRow::Kind::kCylinder)
      result.actuator_load[cr.actuator] = state.lambda[i];
  }
  for (size_t a = 0; a < model.actuators.size(); ++a) {
    const Actuator& act = model.actuators[a];
    if (act.kind == Actuator::Kind::kTuggerWinch) {
      result.actuator_load[a] = result.ropes[act.rope].line_tension;
    }
  }
}

}  // namespace

StaticsSolver::StaticsSolver(const SceneModel& model, const StaticsSettings& settings)
    : model_(model), kin_(model), settings_(settings), cache_(std::make_unique<JacobianCache>()) {
  // The scene's initial actuator values, the origin of the offsets that several actuators of
  // one controller keep: as written, winch payouts and cylinder lengths from the geometry.
  Configuration c = kin_.Initial();
  InitializeWinchPayouts(model_, kin_, c);
  std::vector<Pose> poses;
  kin_.ApplyActuators(c);
  kin_.Poses(c, poses);
  for (size_t a = 0; a < model_.actuators.size(); ++a) {
    const Actuator& act = model_.actuators[a];
    if (act.kind == Actuator::Kind::kCylinder && !(c.actuator[a] > 0.0)) {
      c.actuator[a] = (kin_.VertexPosition(poses, act.to_body, act.to_vertex) -
                       kin_.VertexPosition(poses, act.body, act.vertex))
                          .norm();
    }
  }
  initial_actuator_ = c.actuator;
}

StaticsSolver::~StaticsSolver() = default;

// A warm start that had to be assembled and then failed is solved once more as it was given:
// assembly only adds equilibria (a spreader bar's second lug metres from its hook), and a start
// that the bare solve already met keeps its answer to the bit.
StaticsResult StaticsSolver::Solve(Configuration& config, const std::vector<StaticsTarget>& targets,
                                   const std::vector<bool>& rope_active,
                                   const std::vector<double>& tugger_tension,
                                   const std::vector<double>& constraint_forces,
                                   const std::vector<double>& support_height) const {
  const Configuration given = config;
  bool assembled = false;
  StaticsResult r = SolveFrom(config, targets, rope_active, tugger_tension, constraint_forces,
                              support_height, true, assembled);
  if (r.converged || !assembled) return r;
  config = given;
  const int tried = r.iterations;
  r = SolveFrom(config, targets, rope_active, tugger_tension, constraint_forces, support_height,
                false, assembled);
  r.iterations += tried;
  return r;
}

StaticsResult StaticsSolver::SolveFrom(Configuration& config,
                                       const std::vector<StaticsTarget>& targets,
                                       const std::vector<bool>& rope_active,
                                       const std::vector<double>& tugger_tension,
                                       const std::vector<double>& constraint_forces,
                                       const std::vector<double>& support_height, bool assemble,
                                       bool& assembled) const {
  Problem problem(model_, kin_, settings_, targets, rope_active, tugger_tension, support_height);
  StaticsResult result;
  result.force_tolerance = settings_.force_tolerance * problem.weight();
  result.moment_tolerance = settings_.force_tolerance * problem.weight() * 1.0;

  // Stage 1: the warm start on the rule.
  State start;
  start.config = config;
  problem.ApplyDirect(start.config);
  InitializeWinchPayouts(model_, kin_, start.config);
  problem.Synchronise(start.config, initial_actuator_);
  assembled = assemble && problem.AssembleCouplings(start.config);
  problem.AnchorSupports(start.config);
  start.lambda = VectorXd::Zero(problem.row_count());
  if (static_cast<int>(constraint_forces.size()) == problem.row_count()) {
    for (int i = 0; i < problem.row_count(); ++i) start.lambda[i] = constraint_forces[i];
  }
  start.touched.assign(model_.ropes.size(), {});
  Evaluation eval;
  problem.Evaluate(start, eval);
  for (size_t r = 0; r < model_.ropes.size(); ++r) start.touched[r] = eval.ropes[r].touched;
  problem.SetLumps(problem.LumpsFor(eval));
  problem.Evaluate(start, eval);

  // Stage 2: the direct solve.
  Newton newton(problem, settings_, result, *cache_);
  State state = start;
  NewtonOutcome outcome =
      SolveWithLumps(problem, newton, result, state, eval, settings_.max_iterations);

  // Stage 3: continuation of the references from where the warm start has them.
  // References that the warm start already meets have no way there to follow: their parts
  // would each repeat the direct solve.
  const std::vector<double> from = problem.ControllerValues(start);
  if (!outcome.converged && !outcome.nonfinite && !outcome.runaway &&
      problem.equation_count() > 0 && problem.ReferencesMove(from)) {
    for (int parts : settings_.continuation_parts) {
      State trial = start;
      Evaluation trial_eval;
      problem.ClearSlip();
      problem.Evaluate(trial, trial_eval);
      NewtonOutcome o = Continue(problem, newton, result, trial, trial_eval, from, parts,
                                 settings_.max_iterations);
      o.iterations += outcome.iterations;
      if (o.converged) {
        result.continuation_parts = parts;
        state = std::move(trial);
        eval = std::move(trial_eval);
        outcome = o;
        break;
      }
      outcome.iterations = o.iterations;
    }
  }
  // Stage 3b: where the active set of the friction did not settle, friction by return mapping.
  if (!outcome.converged && !outcome.nonfinite && !outcome.runaway && problem.has_supports()) {
    NewtonOutcome o =
        ReturnMapped(problem, newton, result, start, settings_.max_iterations, state, eval);
    o.iterations += outcome.iterations;
    if (o.converged) {
      outcome = o;
    } else {
      outcome.iterations = o.iterations;
    }
  }
  if (!outcome.converged) problem.Evaluate(state, eval);

  // Stage 4: what the answer means.
  result.converged = outcome.converged;
  result.iterations = outcome.iterations;
  if (result.converged) {
    result.failure = problem.Infeasible(state.config);
    if (!result.failure.empty()) {
      result.converged = false;
      result.infeasible = true;
    }
  }
  problem.Measure(eval.residual, result);
  if (!outcome.converged) {
    statics_detail::Diagnose(problem, kin_, settings_, start, state, eval, outcome.failure, result);
    result.failure += problem.TuggerHint(state.config);
    // A body that runs away has no equilibrium to find in smaller parts.
    if (outcome.runaway) result.infeasible = true;
  }
  if (!result.converged) cache_->valid = false;

  // Stage 5: the loads.
  kin_.ApplyActuators(state.config);
  config = state.config;
  Loads(model_, kin_, problem, state, eval, result);
  return result;
}

StaticsSolver::Potential StaticsSolver::EvaluatePotential(
    const Configuration& config, const std::vector<StaticsTarget>& targets,
    const std::vector<double>& dq, const std::vector<bool>& rope_active,
    const std::vector<double>& tugger_tension, const std::vector<double>& support_height) const {
  Problem problem(model_, kin_, settings_, targets, rope_active, tugger_tension, support_height);
  State state;
  state.config = config;
  problem.ApplyDirect(state.config);
  InitializeWinchPayouts(model_, kin_, state.config);
  problem.Synchronise(state.config, initial_actuator_);
  problem.AnchorSupports(state.config);
  state.lambda = VectorXd::Zero(problem.row_count());
  state.touched.assign(model_.ropes.size(), {});
  Evaluation eval;
  problem.Evaluate(state, eval);
  for (size_t r = 0; r < model_.ropes.size(); ++r) state.touched[r] = eval.ropes[r].touched;
  problem.SetLumps(problem.LumpsFor(eval));
  VectorXd dx = VectorXd::Zero(problem.size());
  for (int j = 0; j < problem.coordinate_count() && j < static_cast<int>(dq.size()); ++j) {
    dx[j] = dq[j];
  }
  problem.Step(state, dx);
  problem.Evaluate(state, eval);
  Potential p;
  p.energy = eval.energy;
  for (int j = 0; j < problem.coordinate_count(); ++j) {
    p.forces.push_back(eval.residual[j]);
    p.rotation.push_back(problem.IsRotation(j));
  }
  return p;
}

}  // namespace liftplan
