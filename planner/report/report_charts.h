// The report's plots, as inline SVG (engine/io/svg_chart.h). Plan steps are discrete states:
// over the steps they are drawn as points, which nothing joins. Along a move the path is
// continuous: against time it is drawn as lines, from the instants the path checks solved
// (path_checks.h).
#pragma once

#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "planner/run/static_plan.h"

namespace liftplan {

// Over the plan steps: the line tension of every active rope (kN), and the force (kN) and moment
// (kN*m) components of every crane base reaction.
std::string StepTensionChart(const SceneModel& model, const std::vector<StepResult>& steps);
// The highest utilisation per kind of check (load chart, rope MBL, tilt) over the steps, with
// the 100 % line; empty when no step has such a check.
std::string StepUtilisationChart(const std::vector<StepResult>& steps);
std::string StepReactionCharts(const SceneModel& model, const std::vector<StepResult>& steps);

// Every rope's line tension (kN) against time over the whole plan: each step starts when the
// one before ends (its duration: move and wait), its move drawn through every solved instant of
// its path, its wait flat; the start of every step marked and named. Empty when no step moves.
std::string PlanTensionTimeChart(const SceneModel& model, const std::vector<StepResult>& steps);

// One plot per load chart: the SWL against the radius (at the scene's Hs for a sea-state chart)
// and each step's operating point (radius, the hook load the check compares, with the DAF and
// contingency it applies), labelled with the step's number.
std::string LoadChartPlots(const SceneModel& model, const std::vector<StepResult>& steps);

// Inline SVG charts of a sweep: every crane base reaction (force components in kN, moment
// components in kN*m) against the varied controller's value (deg for angles, m for lengths).
// `values` (SI) and `points` run in parallel; points that did not converge leave gaps.
std::string SweepReactionCharts(const SceneModel& model, int controller,
                                const std::vector<double>& values,
                                const std::vector<StepResult>& points);

}  // namespace liftplan
