#include "planner/report/report_sections.h"

#include <cmath>
#include <sstream>

#include "engine/base/numbers.h"
#include "engine/io/format.h"
#include "engine/io/svg_chart.h"
#include "planner/base/version.h"

namespace liftplan {
namespace {

std::string Fixed(double v, int decimals) { return FormatFixed(v, decimals); }
std::string Deg(double rad) { return Fixed(rad * 180.0 / kPi, 1); }

std::string StepCell(const std::vector<StepResult>& steps, size_t i) {
  return Td("<a href=\"#step-" + std::to_string(i + 1) + "\">" + std::to_string(i + 1) + " " +
            EscapeXml(steps[i].name) + "</a>");
}

std::string PassFail(bool ok) {
  return ok ? "<span class=\"ok\">pass</span>" : "<span class=\"fail\">FAIL</span>";
}

}  // namespace

std::string Td(const std::string& html, bool num) {
  return std::string(num ? "<td class=\"num\">" : "<td>") + html + "</td>";
}
std::string Th(const std::string& html) { return "<th>" + html + "</th>"; }

const char* ReportVersion() { return kVersion; }

std::string CoverSheetHtml(const SceneModel& m, const std::vector<StepResult>& steps,
                           const ReportOptions& options, const std::vector<FileHash>& inputs,
                           const WavesRun* waves) {
  std::ostringstream o;
  const Governing g = FindGoverning(steps);
  const bool in_waves = waves != nullptr && waves->ran;
  std::string waves_failure;
  const bool waves_failed = in_waves && WavesFailure(m, *waves, waves_failure);
  const bool go = g.go && !waves_failed;
  // NOT VERIFIED when what is not ok is only what could not be checked; a check that failed,
  // in statics or in the sea state, makes it NO-GO and governs the banner.
  const bool not_verified = !go && g.not_verified && !waves_failed;
  const bool statics_governs = !waves_failed || (!g.go && !g.not_verified);
  const std::string detail = statics_governs ? GoverningDetail(steps, g) : waves_failure;
  o << "<section id=\"cover\">\n<table class=\"cover\">\n";
  o << "<tr><th>Scene file</th><td id=\"scene-file\">" << EscapeXml(m.file) << "</td></tr>\n";
  o << "<tr><th>SHA-256 of the scene file</th><td id=\"scene-sha256\"><code>"
    << (inputs.empty() ? std::string() : inputs.front().sha256) << "</code></td></tr>\n";
  o << "<tr><th>Other input files (SHA-256)</th><td id=\"input-files\">";
  if (inputs.size() <= 1) o << "none";
  for (size_t i = 1; i < inputs.size(); ++i) {
    o << (i > 1 ? "<br>" : "") << inputs[i].what << " " << EscapeXml(inputs[i].path) << ": <code>"
      << inputs[i].sha256 << "</code>";
  }
  o << "</td></tr>\n";
  o << "<tr><th>Overrides (--set)</th><td id=\"overrides\">";
  if (options.overrides.empty()) {
    o << "none";
  } else {
    for (size_t i = 0; i < options.overrides.size(); ++i) {
      o << (i ? "<br>" : "") << "<code>" << EscapeXml(options.overrides[i].text) << "</code>";
    }
  }
  o << "</td></tr>\n";
  o << "<tr><th>Date</th><td id=\"report-date\">"
    << (options.date.empty() ? std::string("not stated (--date or SOURCE_DATE_EPOCH)")
                             : options.date)
    << "</td></tr>\n";
  o << "<tr><th>Made with</th><td id=\"version\">liftplan " << ReportVersion()
    << ", statics of every plan step"
    << (in_waves ? "; the plan in time in the sea state (1 ms step)" : "") << "</td></tr>\n";
  o << "<tr><th>Vessel</th><td>" << EscapeXml(m.vessel.name) << ", heel "
    << FormatAngle(m.vessel.heel) << ", trim " << FormatAngle(m.vessel.trim) << "</td></tr>\n";
  o << "<tr><th>Plan</th><td>" << steps.size() << (steps.size() == 1 ? " step" : " steps")
    << "</td></tr>\n";
  o << "<tr><th>Prepared / checked / approved</th><td class=\"sign\">&nbsp;</td></tr>\n";
  o << "</table>\n";
  o << "<div id=\"banner\" class=\"banner "
    << (go             ? "go"
        : not_verified ? "unverified"
                       : "nogo")
    << "\"><span class=\"verdict\">"
    << (go             ? "GO"
        : not_verified ? "NOT VERIFIED"
                       : "NO-GO")
    << "</span> " << EscapeXml(detail) << "</div>\n";
  o << "<h2>Design basis</h2>\n<table id=\"design-basis\">\n<tr>" << Th("Item") << Th("Value")
    << Th("Basis") << "</tr>\n";
  std::vector<BasisRow> basis = DesignBasis(m, steps);
  if (in_waves) {
    basis.push_back({"Sea state (time domain)", SeaStateText(m.environment),
                     "scene environment; statics and the tables of the steps are in calm water"});
  }
  for (const BasisRow& r : basis) {
    o << "<tr>" << Td(EscapeXml(r.item)) << Td(EscapeXml(r.value)) << Td(EscapeXml(r.basis))
      << "</tr>\n";
  }
  o << "</table>\n</section>\n";
  return o.str();
}

std::string WeightsHtml(const SceneModel& m, const std::vector<StepResult>& steps) {
  if (steps.empty()) return {};
  std::ostringstream o;
  const std::vector<LiftWeights> lifts = WeightTable(m, steps.front().lifts);
  if (lifts.empty()) return {};
  o << "<h2 id=\"weights-title\">Weights and centres of gravity</h2>\n<table id=\"weights\">\n<tr>"
    << Th("Lift") << Th("Item") << Th("Kind") << Th("Mass") << Th("COG x [m]") << Th("COG y [m]")
    << Th("COG z [m]") << Th("Contingency") << Th("Design mass") << "</tr>\n";
  for (const LiftWeights& l : lifts) {
    for (const WeightItem& it : l.items) {
      o << "<tr>" << Td(EscapeXml(l.lift)) << Td(EscapeXml(it.name)) << Td(EscapeXml(it.kind))
        << Td(FormatMass(it.mass), true);
      for (int a = 0; a < 3; ++a) o << Td(it.has_cog ? Fixed(it.cog_B[a], 3) : "-", true);
      o << Td(it.kind == "load" ? Fixed(it.contingency, 2) : "-", true)
        << Td(FormatMass(it.design_mass), true) << "</tr>\n";
    }
    o << "<tr class=\"total\">" << Td(EscapeXml(l.lift)) << Td("<b>static hook load</b>")
      << Td("net " + FormatMass(l.net_mass) + " x " + Fixed(m.checks.weight_contingency, 2) +
            " + rigging " + FormatMass(l.rigging_mass))
      << Td(FormatMass(l.net_mass + l.rigging_mass), true) << Td("") << Td("") << Td("") << Td("")
      << Td("<b>" + FormatMass(l.design_mass) + "</b>", true) << "</tr>\n";
  }
  o << "</table>\n<p class=\"meta\">COG in each body's own frame. Design mass: net mass times the "
    << "weight contingency for loads; rigging as weighed. The DAF applies to the static hook "
    << "load (design basis above).</p>\n";

  // Hook loads from statics, per step. The support planes push along the vessel's z axis.
  const double up_z = -GravityInVessel(m).normalized().z();
  o << "<table id=\"hook-loads\">\n<tr>" << Th("Step") << Th("Lift") << Th("Hook loads (statics)")
    << Th("Sum of hooks") << Th("On supports (vertical)") << Th("Tugger lines pull down")
    << Th("Crane ropes' and tuggers' weight on the lift")
    << Th("Hooks + supports - tugger pull - rope weight") << Th("Net + rigging") << "</tr>\n";
  for (size_t i = 0; i < steps.size(); ++i) {
    const StaticsResult& s = steps[i].statics;
    if (!s.converged) continue;
    for (const LiftWeights& l : lifts) {
      std::string hooks;
      double sum = 0.0;
      for (int h : l.hooks) {
        const double load = StaticHookLoad(m, s, h);
        sum += load;
        hooks +=
            (hooks.empty() ? "" : "<br>") + EscapeXml(m.bodies[h].name) + " " + FormatMass(load);
      }
      double supported = 0.0;
      std::vector<int> bodies = l.hooks;
      for (const WeightItem& it : l.items) {
        const int b = m.FindBody(it.name);
        if (b < 0) continue;
        bodies.push_back(b);
        if (b < static_cast<int>(s.support_reaction.size())) {
          supported += s.support_reaction[b] / m.gravity * up_z;
        }
      }
      const double tuggers = TuggerDownPull(m, s, bodies);
      const double ropes = RopeWeightOn(m, s, bodies);
      o << "<tr>" << StepCell(steps, i) << Td(EscapeXml(l.lift)) << Td(hooks)
        << Td(FormatMass(sum), true) << Td(FormatMass(supported), true)
        << Td(FormatMass(tuggers), true) << Td(FormatMass(ropes), true)
        << Td(FormatMass(sum + supported - tuggers - ropes), true)
        << Td(FormatMass(l.net_mass + l.rigging_mass), true) << "</tr>\n";
    }
  }
  o << "</table>\n<p class=\"meta\">Hook load: the pull of the hook's ropes along the vertical "
    << "less the hook block, net weights (no contingency, no DAF), as the load chart check takes "
    << "it; it includes the share of the hoist rope's own weight that hangs on the hook. Hooks and "
    << "supports carry net + rigging, what the tugger lines pull down and that rope weight: the "
    << "last two columns agree when the equilibrium balances.</p>\n";
  return o.str();
}

std::string RiggingHtml(const SceneModel& m, const std::vector<StepResult>& steps) {
  std::ostringstream o;
  bool any = false;
  std::ostringstream rows;
  for (size_t i = 0; i < steps.size(); ++i) {
    if (!steps[i].statics.converged) continue;
    for (const RiggingRow& r : RiggingTable(m, steps[i])) {
      any = true;
      rows << "<tr>" << StepCell(steps, i) << Td(EscapeXml(r.name))
           << Td(std::to_string(r.parts), true) << Td(Deg(r.angle_from_vertical), true)
           << Td(r.has_load ? Deg(r.angle_to_load) : "-", true) << Td(Fixed(r.length, 3), true)
           << Td(FormatForce(r.tension), true) << Td(Fixed(r.daf, 3), true)
           << Td(Fixed(r.skew, 3), true) << Td(FormatForce(r.design_tension), true)
           << Td(r.check.empty() ? "-" : EscapeXml(r.check + ": " + r.check_text))
           << Td(r.check.empty() ? "-" : Fixed(100.0 * r.utilisation, 0) + " %", true)
           << Td(r.check.empty() ? (r.slack ? "<span class=\"warn\">slack</span>" : "-")
                                 : PassFail(r.ok))
           << "</tr>\n";
    }
  }
  if (!any) return {};
  o << "<h2>Rigging</h2>\n<table id=\"rigging\">\n<tr>" << Th("Step") << Th("Sling / grommet")
    << Th("Parts") << Th("From vertical [deg]") << Th("To load [deg]") << Th("Length [m]")
    << Th("Tension per part") << Th("DAF") << Th("Skew") << Th("Design tension per part")
    << Th("Against") << Th("Utilisation") << Th("") << "</tr>\n"
    << rows.str() << "</table>\n";
  o << "<p class=\"meta\">Angles of the sling's span at the load: from the vertical, and to the "
    << "load's own x-y plane. Design tension: statics tension x weight contingency x DAF x skew "
    << "load factor, against the SWL of the whole sling (all parts) or MBL over the sling safety "
    << "factor.</p>\n";
  return o.str();
}

std::string TimesAndLoadsHtml(const SceneModel& m, const std::vector<StepResult>& steps) {
  std::ostringstream o;
  o << "<h2>Step durations</h2>\n<table id=\"durations\">\n<tr>" << Th("Step") << Th("Duration [s]")
    << Th("Governing actuator") << Th("Wait [s]") << "</tr>\n";
  double total = 0.0;
  for (size_t i = 0; i < steps.size(); ++i) {
    total += steps[i].duration;
    const int a = steps[i].governing_actuator;
    const double wait = i < m.plan.size() ? m.plan[i].wait : 0.0;
    o << "<tr>" << StepCell(steps, i) << Td(Fixed(steps[i].duration, 1), true)
      << Td(a >= 0 ? EscapeXml(m.actuators[a].name) : "-") << Td(Fixed(wait, 1), true) << "</tr>\n";
  }
  o << "<tr class=\"total\">" << Td("<b>total</b>") << Td("<b>" + Fixed(total, 1) + "</b>", true)
    << Td("") << Td("") << "</tr>\n</table>\n";
  o << "<p class=\"meta\">Every actuator of a step moves at once at its speed limit for the "
    << "larger of its loads before and after the move; plus the step's wait.</p>\n";

  if (!m.actuators.empty()) {
    o << "<h2>Actuator loads</h2>\n<table id=\"actuators\">\n<tr>" << Th("Step");
    for (const Actuator& a : m.actuators) {
      const bool rot =
          a.kind == Actuator::Kind::kSlewingGear || a.kind == Actuator::Kind::kJointDrive;
      const char* what = a.kind == Actuator::Kind::kWinch         ? "line pull"
                         : a.kind == Actuator::Kind::kCylinder    ? "force"
                         : a.kind == Actuator::Kind::kSlewingGear ? "slew moment"
                         : a.kind == Actuator::Kind::kJointDrive  ? "moment"
                                                                  : "tension";
      o << Th(EscapeXml(a.name) + "<br><span class=\"meta\">" + ActuatorKindName(a.kind) + ", " +
              what + (rot ? " / angle" : " / value") + "</span>");
    }
    o << "</tr>\n";
    for (size_t i = 0; i < steps.size(); ++i) {
      const StaticsResult& s = steps[i].statics;
      if (!s.converged) continue;
      o << "<tr>" << StepCell(steps, i);
      for (size_t k = 0; k < m.actuators.size(); ++k) {
        const Actuator& a = m.actuators[k];
        const bool rot =
            a.kind == Actuator::Kind::kSlewingGear || a.kind == Actuator::Kind::kJointDrive;
        const double load = k < s.actuator_load.size() ? s.actuator_load[k] : 0.0;
        const double value = k < s.actuator_value.size() ? s.actuator_value[k] : 0.0;
        const std::string shown_value = rot ? FormatAngle(value)
                                        : a.kind == Actuator::Kind::kTuggerWinch
                                            ? FormatForce(value)
                                            : FormatLength(value);
        o << Td((rot ? FormatMoment(load) : FormatForce(load)) + "<br><span class=\"meta\">" +
                    shown_value + "</span>",
                true);
      }
      o << "</tr>\n";
    }
    o << "</table>\n<p class=\"meta\">Winches: line pull of one part at the drum and payout; "
      << "cylinders: force (pushing positive) and length; slewing gears and joint drives: "
      << "moment and angle. Statics on net weights.</p>\n";
  }

  std::vector<int> supported;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    if (!m.bodies[b].supports.vertices.empty()) supported.push_back(static_cast<int>(b));
  }
  if (!supported.empty()) {
    o << "<h2>Support reactions</h2>\n<table id=\"supports\">\n<tr>" << Th("Step");
    for (int b : supported) o << Th(EscapeXml(m.bodies[b].name) + " [kN]");
    o << "</tr>\n";
    for (size_t i = 0; i < steps.size(); ++i) {
      const StaticsResult& s = steps[i].statics;
      if (!s.converged) continue;
      o << "<tr>" << StepCell(steps, i);
      for (int b : supported) {
        const double r =
            b < static_cast<int>(s.support_reaction.size()) ? s.support_reaction[b] : 0;
        o << Td(Fixed(r / 1e3, 1), true);
      }
      o << "</tr>\n";
    }
    o << "</table>\n<p class=\"meta\">What the support plane carries under each body's "
      << "support points (0: lifted clear).</p>\n";
  }
  return o.str();
}

std::string OverlaySvg(const std::vector<ViewDimension>& dims, const Camera& camera,
                       const Pose& X_WV, int width, int height) {
  std::ostringstream o;
  o << "<svg class=\"overlay\" viewBox=\"0 0 " << width << " " << height << "\" width=\"" << width
    << "\" height=\"" << height << "\">\n";
  for (const ViewDimension& d : dims) {
    Eigen::Vector2d a, b;
    if (!camera.Project(X_WV.Apply(d.a), width, height, a) ||
        !camera.Project(X_WV.Apply(d.b), width, height, b)) {
      continue;
    }
    // Seen end on (a hook height in the plan view): nothing to dimension.
    if ((a - b).norm() < 8.0 && !d.failed) continue;
    const char* colour = d.failed ? "#d0021b" : d.kind == "clearance" ? "#0a6b2d" : "#1d4ed8";
    o << "<g class=\"dim " << d.kind << (d.failed ? " failed" : "") << "\" data-a=\""
      << Fixed(a.x(), 1) << "," << Fixed(a.y(), 1) << "\" data-b=\"" << Fixed(b.x(), 1) << ","
      << Fixed(b.y(), 1) << "\">";
    o << "<line x1=\"" << Fixed(a.x(), 1) << "\" y1=\"" << Fixed(a.y(), 1) << "\" x2=\""
      << Fixed(b.x(), 1) << "\" y2=\"" << Fixed(b.y(), 1) << "\" stroke=\"" << colour
      << "\" stroke-width=\"2.5\"" << (d.kind == "boom_angle" ? " stroke-dasharray=\"8 5\"" : "")
      << "/>";
    for (const Eigen::Vector2d& p : {a, b}) {
      o << "<circle cx=\"" << Fixed(p.x(), 1) << "\" cy=\"" << Fixed(p.y(), 1) << "\" r=\""
        << (d.failed ? 7 : 3.5) << "\" fill=\"" << (d.failed ? "none" : colour) << "\" stroke=\""
        << colour << "\" stroke-width=\"2\"/>";
    }
    // The label at the middle of the line, towards the image's centre so that it stays inside.
    const Eigen::Vector2d mid = 0.5 * (a + b);
    const bool right = mid.x() > 0.5 * width;
    o << "<text x=\"" << Fixed(mid.x() + (right ? -6.0 : 6.0), 1) << "\" y=\""
      << Fixed(mid.y() - 6.0, 1) << "\" fill=\"" << colour << "\""
      << (right ? " text-anchor=\"end\"" : "") << ">" << EscapeXml(d.label) << "</text></g>\n";
  }
  o << "</svg>";
  return o.str();
}

}  // namespace liftplan
