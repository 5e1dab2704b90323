// The limit checks of a lift step: load charts with the dynamic amplification factor, rope
// tension against MBL and a safety factor, slack ropes, clearance, load tilt, actuator ranges.
#pragma once

#include <string>
#include <vector>

#include "compile/scene_model.h"
#include "model/kinematics.h"
#include "physics/clearance.h"
#include "statics/statics.h"

namespace liftplan {

struct CheckResult {
  std::string kind;     // load_chart, rope_mbl, slack_rope, clearance, load_tilt, actuator_range
  std::string subject;  // qualified name of what is checked ("crane.main_hook")
  double value = 0.0;   // SI: kg for load charts, N, m, rad
  double limit = 0.0;   // same unit as value
  bool ok = true;
  double utilisation = 0.0;  // value / limit where that means something, else 0
  std::string text;          // one line for people
};

// DAF of the offshore rule (GL Noble Denton 0027/ND rev. 11.2) for a static hook load in kg:
// 1 + 0.25 sqrt(100 t / SHL) up to 100 t (SHL taken as at least 3 t), 1.25 to 300 t, 1.20 to
// 1000 t, 1.15 to 2500 t, 1.10 above.
double OffshoreDaf(double static_hook_load_kg);

// SWL (kg) at a radius (m), linear between chart points and, for sea-state charts, between wave
// heights (clamped to the chart's range of Hs). `inside` tells whether the radius lies within the
// chart; outside it the SWL is 0.
double ChartSwl(const LoadChart& chart, double radius, double hs, bool& inside);

class StepChecker {
 public:
  explicit StepChecker(const SceneModel& model);
  std::vector<CheckResult> Check(const StaticsResult& statics) const;

 private:
  const SceneModel& model_;
  Kinematics kin_;
  ClearanceQuery clearance_;
};

}  // namespace liftplan
