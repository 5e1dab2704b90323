// What the lift report shows besides the pictures, as plain data: the cover sheet's design
// basis, the governing check behind the GO / NO-GO banner, the weight and COG table, the
// rigging table of each step, actuator loads, support reactions and the dimensions drawn over
// the views. Pure functions of the model and the statics results, so tests can assert them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/compile/document.h"
#include "engine/compile/scene_model.h"
#include "planner/run/static_plan.h"

namespace liftplan {

// How a report is made beyond its scene.
struct ReportOptions {
  // The --set overrides the scene was compiled with, in command-line order (the cover sheet
  // lists them).
  std::vector<Override> overrides;
  // The date on the cover sheet, YYYY-MM-DD; empty: "not stated". Never the clock, so the same
  // scene and build give the same bytes (ResolveReportDate).
  std::string date;
};

// The report date from `--date` (YYYY-MM-DD, a real calendar day) or, when that is empty, from
// SOURCE_DATE_EPOCH (`epoch`: seconds since 1970-01-01 UTC, digits only; null or empty: not
// set). Neither: `date` is empty. False with a reason for a malformed value.
bool ResolveReportDate(const std::string& option, const char* epoch, std::string& date,
                       std::string& error);

// One line of the design basis: what, its value, and where the value comes from.
struct BasisRow {
  std::string item;
  std::string value;
  std::string basis;
};
// DAF rule, safety factors, clearance, tilt, contingency, skew load factor, environmental
// limits (heel, trim, Hs) and the DAF each lift gets at its first step.
std::vector<BasisRow> DesignBasis(const SceneModel& model, const std::vector<StepResult>& steps);

// The check that governs the plan: a failed one if any (the worst), else the one with the
// highest utilisation (clearance: margin over distance). Along a move the worst instant counts.
struct Governing {
  bool found = false;  // a check exists (or a step had no equilibrium)
  bool go = true;
  // Not go, and every check that is not ok could not be made (CheckResult::verified false):
  // the verdict is NOT VERIFIED rather than NO-GO.
  bool not_verified = false;
  int step = -1;  // index into steps
  std::string kind;
  std::string subject;
  std::string other;
  double value = 0.0;  // SI, as CheckResult
  double limit = 0.0;
  double utilisation = 0.0;
  std::string text;
  bool at_instant = false;  // the worst instant of the move, not the end of the step
  double time = 0.0;        // s into the step (at_instant)
  double fraction = 0.0;    // of the move (at_instant)
};
Governing FindGoverning(const std::vector<StepResult>& steps);
// What governs, for people: "governing check load_chart of crane.hook: ...; step 3 'hoist', at
// the end of the step" (or "failed check ...", or the step without equilibrium).
std::string GoverningDetail(const std::vector<StepResult>& steps, const Governing& g);
// "GO: " or "NO-GO: " and the detail, the banner's text.
std::string GoverningSentence(const std::vector<StepResult>& steps, const Governing& g);

// The weight and COG table of one lift.
struct WeightItem {
  std::string name;
  std::string kind;      // "load", "spreader bar", "shackle", "rigging", "sling", "grommet"
  double mass = 0.0;     // kg
  bool has_cog = false;  // bodies: COG in the body frame
  Eigen::Vector3d cog_B = Eigen::Vector3d::Zero();
  double contingency = 1.0;  // the weight contingency on this item (loads only)
  double design_mass = 0.0;  // mass x contingency
};
struct LiftWeights {
  std::string lift;
  std::vector<WeightItem> items;
  double net_mass = 0.0;      // loads, kg
  double rigging_mass = 0.0;  // kg
  double design_mass = 0.0;   // static hook load: net x contingency + rigging, kg
  double daf = 1.0;           // at the first step
  std::vector<int> hooks;
};
std::vector<LiftWeights> WeightTable(const SceneModel& model, const std::vector<LiftBasis>& lifts);

// What hangs below a hook in statics (net weights), kg: its HookLoadOf, as the load chart check
// takes it.
double StaticHookLoad(const SceneModel& model, const StaticsResult& statics, int hook);

// What the active tugger lines pull down on `bodies` (their vertical component over g), kg;
// negative when they hold up. Hooks + supports = net + rigging + this, by the force balance.
double TuggerDownPull(const SceneModel& model, const StaticsResult& statics,
                      const std::vector<int>& bodies);

// The weight of the crane ropes and tugger lines that the statics lumps onto `bodies` (half of
// each span's rope at each of its ends), kg. With it: hooks + supports - tuggers down = net +
// rigging + this.
double RopeWeightOn(const SceneModel& model, const StaticsResult& statics,
                    const std::vector<int>& bodies);

// One sling or grommet at one step.
struct RiggingRow {
  int rope = -1;
  std::string name;
  std::string lift;
  int parts = 1;
  double angle_from_vertical = 0.0;  // rad, of its span at the load (the steepest when several)
  double angle_to_load = 0.0;        // rad, between that span and the load's x-y plane
  bool has_load = false;             // a load is on its path (else angle_to_load is unset)
  double length = 0.0;               // m, stretched, all parts
  double tension = 0.0;              // N, line tension of one part
  double factor = 1.0;               // contingency x DAF x skew
  double skew = 1.0;
  double daf = 1.0;
  double design_tension = 0.0;  // N, tension x factor
  // The governing rope check of the sling (rigging_swl against SWL or rope_mbl against
  // MBL / SF): its limit (N, as a tension of one part for rope_mbl; SWL in kg for
  // rigging_swl) and utilisation.
  std::string check;  // "rigging_swl", "rope_mbl" or empty
  std::string check_text;
  double utilisation = 0.0;
  bool ok = true;
  bool slack = false;
};
std::vector<RiggingRow> RiggingTable(const SceneModel& model, const StepResult& step);

// A dimension drawn over a view: a line between two points (vessel frame) with a label.
struct ViewDimension {
  std::string kind;  // "radius", "hook_height", "boom_angle", "clearance"
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  std::string label;
  bool failed = false;
};
// Radius and hook height of one hook per crane (its first with a load chart, else its first), boom
// angle of each luff_angle controller's body, and the smallest clearance of the step with the line
// between the two nearest points of the shapes (the check's own pair).
std::vector<ViewDimension> StepDimensions(const SceneModel& model, const StepResult& step);

// The nearest points of two bodies' shapes (kVessel: the hull box) at these poses, by
// alternating projections (they converge to the nearest pair for the convex shapes the model has;
// to a common point when the shapes overlap). False when one has no shape.
bool NearestPoints(const SceneModel& model, int body_a, int body_b, const std::vector<Pose>& poses,
                   Eigen::Vector3d& on_a, Eigen::Vector3d& on_b);

}  // namespace liftplan
