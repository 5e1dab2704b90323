#include "static_plan.h"

namespace liftplan {

StaticPlan::StaticPlan(const SceneModel& model)
    : model_(model), solver_(model), config_(solver_.kinematics().Initial()) {
  for (const Rope& r : model.ropes) {
    rope_active_.push_back(r.initially_active);
    tugger_tension_.push_back(r.tension);
  }
}

void StaticPlan::ApplyStep(const PlanStep& step) {
  for (const PlanStep::Setting& s : step.set) {
    bool replaced = false;
    for (StaticsTarget& t : targets_) {
      if (t.controller == s.controller) {
        t.value = s.value;
        replaced = true;
      }
    }
    if (!replaced) targets_.push_back({s.controller, s.value});
  }
  for (int r : step.attach) rope_active_[r] = true;
  for (int r : step.detach) rope_active_[r] = false;
  for (const PlanStep::TuggerTension& t : step.tuggers) tugger_tension_[t.rope] = t.tension;
}

std::vector<StepResult> StaticPlan::Run(int last_step) {
  std::vector<StepResult> out;
  for (int i = 0; i <= last_step && i < static_cast<int>(model_.plan.size()); ++i) {
    const PlanStep& step = model_.plan[i];
    ApplyStep(step);
    StepResult r;
    r.name = step.name;
    r.targets = targets_;
    r.statics = solver_.Solve(config_, targets_, rope_active_, tugger_tension_, constraint_forces_);
    constraint_forces_ = r.statics.constraint_forces;
    last_name_ = step.name;
    const bool converged = r.statics.converged;
    out.push_back(std::move(r));
    if (!converged) break;
  }
  return out;
}

StepResult StaticPlan::SolveWith(const StaticsTarget& extra) {
  std::vector<StaticsTarget> targets = targets_;
  bool replaced = false;
  for (StaticsTarget& t : targets) {
    if (t.controller == extra.controller) {
      t.value = extra.value;
      replaced = true;
    }
  }
  if (!replaced) targets.push_back(extra);
  StepResult r;
  r.name = last_name_;
  r.targets = targets;
  r.statics = solver_.Solve(config_, targets, rope_active_, tugger_tension_, constraint_forces_);
  constraint_forces_ = r.statics.constraint_forces;
  return r;
}

}  // namespace liftplan
