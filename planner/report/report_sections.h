// The HTML sections of the lift report (report.cpp puts them together): the cover sheet with
// its GO / NO-GO banner, the weight and COG table, the rigging, time, actuator and support
// tables, and the SVG dimension overlay of a view. Each returns an HTML fragment; every table
// has an id so a reader (or a test) can find it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/compile/scene_model.h"
#include "engine/model/kinematics.h"
#include "planner/output/sha256.h"
#include "planner/report/report_data.h"
#include "planner/report/report_waves.h"
#include "planner/run/static_plan.h"
#include "render/camera.h"

namespace liftplan {

// Table cells of the report pages: <td> (class "num": right-aligned figures) and <th>, the text
// given as HTML.
std::string Td(const std::string& html, bool num = false);
std::string Th(const std::string& html);

// The version written on the cover sheet.
const char* ReportVersion();

// <section id="cover">: title, scene file and its SHA-256 (`inputs` front), every other input
// file with its SHA-256 (includes, motion file, meshes: <td id="input-files">), the --set
// overrides, the date, the liftplan version, the banner (<div id="banner">) and the design basis
// (<table id="design-basis">). With `waves` (a scene in a sea state, report_waves.h) the banner
// counts the time domain's checks too (statics first: a failed statics check governs), and the
// design basis names the sea state.
std::string CoverSheetHtml(const SceneModel& model, const std::vector<StepResult>& steps,
                           const ReportOptions& options, const std::vector<FileHash>& inputs,
                           const WavesRun* waves = nullptr);

// <table id="weights">: per lift its loads and rigging with mass, COG and contingency, the
// static hook load they add up to; and <table id="hook-loads">: per step the statics hook load
// of every hook of the lift, their sum, what the supports carry, and the total against
// net + rigging weight.
std::string WeightsHtml(const SceneModel& model, const std::vector<StepResult>& steps);

// <table id="rigging">: per step every sling and grommet (rigging.h RiggingTable).
std::string RiggingHtml(const SceneModel& model, const std::vector<StepResult>& steps);

// <table id="durations">: each step's duration and governing actuator, and the total;
// <table id="actuators">: every actuator's value and load per step; <table id="supports">: what
// each supported body's plane carries per step (only when a body has supports).
std::string TimesAndLoadsHtml(const SceneModel& model, const std::vector<StepResult>& steps);

// An <svg class="overlay"> of `width` x `height` with the dimensions drawn as lines between the
// projections of their points (vessel frame, turned into the world by X_WV) through `camera`,
// labelled; a failed one in red with both ends marked.
std::string OverlaySvg(const std::vector<ViewDimension>& dims, const Camera& camera,
                       const Pose& X_WV, int width, int height);

}  // namespace liftplan
