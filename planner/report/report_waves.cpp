#include "planner/report/report_waves.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/base/numbers.h"
#include "engine/io/format.h"
#include "engine/io/svg_chart.h"
#include "planner/report/report_sections.h"

namespace liftplan {
namespace {

std::string Fixed(double v, int decimals) { return FormatFixed(v, decimals); }

std::string StepTitle(const std::vector<SimulatedStep>& steps, size_t i) {
  return "step " + std::to_string(i + 1) + " '" + steps[i].name + "'";
}

constexpr size_t kBuckets = 600;

// The samples of every step one after the other, per series (hooks or motions), with the step a
// sample belongs to.
struct Joined {
  std::vector<double> t;
  std::vector<size_t> step;
  std::vector<std::vector<double>> y;
};

Joined Join(const std::vector<SimulatedStep>& steps, bool hooks) {
  Joined j;
  for (size_t i = 0; i < steps.size(); ++i) {
    const StepDynamics& d = steps[i].dynamics;
    const std::vector<std::vector<double>>& s = hooks ? d.hook_load_samples : d.heave_samples;
    if (j.y.empty()) j.y.assign(s.size(), {});
    if (s.size() != j.y.size()) continue;
    for (size_t k = 0; k < d.sample_times.size(); ++k) {
      j.t.push_back(d.sample_times[k]);
      j.step.push_back(i);
      for (size_t n = 0; n < s.size(); ++n) j.y[n].push_back(s[n][k]);
    }
  }
  return j;
}

}  // namespace

ReducedSeries ReduceForPlot(const std::vector<double>& t, const std::vector<std::vector<double>>& y,
                            size_t buckets) {
  ReducedSeries out;
  out.y.assign(y.size(), {});
  if (t.empty() || buckets == 0) return out;
  const double t0 = t.front(), t1 = t.back();
  const double width = t1 > t0 ? (t1 - t0) / static_cast<double>(buckets) : 1.0;
  size_t i = 0;
  while (i < t.size()) {
    const size_t b = std::min(buckets - 1, static_cast<size_t>((t[i] - t0) / width));
    size_t j = i;
    while (j < t.size() && std::min(buckets - 1, static_cast<size_t>((t[j] - t0) / width)) == b)
      ++j;
    // The samples of [i, j): per series its smallest and largest; the union of their indices in
    // time order.
    std::vector<size_t> keep;
    for (const std::vector<double>& s : y) {
      size_t lo = i, hi = i;
      for (size_t k = i; k < j; ++k) {
        if (s[k] < s[lo]) lo = k;
        if (s[k] > s[hi]) hi = k;
      }
      keep.push_back(lo);
      keep.push_back(hi);
    }
    std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    for (size_t k : keep) {
      out.x.push_back(t[k]);
      for (size_t s = 0; s < y.size(); ++s) out.y[s].push_back(y[s][k]);
    }
    i = j;
  }
  return out;
}

int RunReportWaves(const SceneModel& model, const std::vector<StepResult>& statics, WavesRun& run,
                   std::ostream& err) {
  run = WavesRun{};
  if (!model.environment.present) return 0;
  SimulateOptions options;
  options.statics_plan = &statics;
  run.code = SimulatePlan(model, options, run.steps, nullptr, err);
  run.ran = true;
  return run.code;
}

bool WavesFailure(const SceneModel& model, const WavesRun& run, std::string& detail) {
  double worst = -1.0;
  bool failed = false;
  for (size_t i = 0; i < run.steps.size(); ++i) {
    for (const CheckResult& c : run.steps[i].checks) {
      if (c.ok) continue;
      const double u = std::isfinite(c.worst.utilisation) ? c.worst.utilisation : 0.0;
      if (failed && u <= worst) continue;
      failed = true;
      worst = u;
      detail = "failed check " + c.kind + " of " + c.subject + " in the sea state (" +
               SeaStateText(model.environment) + "): " + c.worst.text + "; " +
               StepTitle(run.steps, i) + ", at t = " + Fixed(c.worst.time, 1) + " s into the step";
    }
  }
  return failed;
}

std::string SeaStateText(const Environment& e) {
  std::string s;
  if (e.waves == Environment::Waves::kRegular) {
    s = "regular wave H " + FormatLength(e.height) + ", T " + Fixed(e.period, 2) + " s";
  } else {
    s = "JONSWAP Hs " + FormatLength(e.hs) + ", Tp " + Fixed(e.tp, 2) + " s, gamma " +
        Fixed(e.gamma, 2);
    if (e.spreading > 0.0) s += ", cos-2s spreading s = " + Fixed(e.spreading, 1);
  }
  s += ", heading " + FormatAngle(e.heading) + ", seed " + std::to_string(e.seed) + ", " +
       Fixed(e.duration, 1) + " s; RAOs: ";
  switch (e.rao) {
    case Environment::RaoSource::kBoxBarge:
      s += "box barge";
      break;
    case Environment::RaoSource::kWamit4:
      s += "WAMIT .4 file";
      break;
    case Environment::RaoSource::kCsv:
      s += "CSV file";
      break;
  }
  return s;
}

std::string WavesHtml(const SceneModel& m, const WavesRun& run) {
  if (!run.ran) return {};
  std::ostringstream o;
  o << "<h2 id=\"waves\">In waves (time domain)</h2>\n";
  o << "<p class=\"meta\">Sea state: " << EscapeXml(SeaStateText(m.environment))
    << ". The plan run in time (1 ms step) with the vessel moving on its RAOs; the tables above "
    << "are statics in calm water. Hook load: the pull of the ropes that end at the hook; static: "
    << "calm water; DAF: the largest over the static; MPM: the most probable maximum over the "
    << "sea state's duration (Rayleigh). Heights in earth axes (the vessel's mean axes). "
    << "Residual heave: the height less the planned one. Swing: the largest horizontal offset "
    << "from the crane tip, about its mean.</p>\n";
  if (run.code != 0 && run.code != 1) {
    o << "<p class=\"fail\">The time domain stopped (exit " << run.code
      << "); see the messages of <code>liftplan simulate</code>.</p>\n";
  }
  // Hook loads.
  o << "<table id=\"waves-hooks\">\n<tr>" << Th("Step") << Th("Hook") << Th("Static") << Th("Min")
    << Th("Max") << Th("MPM") << Th("DAF (max)") << Th("DAF (MPM)") << "</tr>\n";
  for (size_t i = 0; i < run.steps.size(); ++i) {
    for (const HookLoadResult& h : run.steps[i].dynamics.hooks) {
      o << "<tr>" << Td(EscapeXml(StepTitle(run.steps, i)))
        << Td(EscapeXml(m.bodies[static_cast<size_t>(h.hook)].name))
        << Td(FormatForce(h.static_load), true) << Td(FormatForce(h.min), true)
        << Td(FormatForce(h.max), true) << Td(FormatForce(h.stats.mpm), true)
        << Td(Fixed(h.daf, 3), true) << Td(Fixed(h.daf_mpm, 3), true) << "</tr>\n";
    }
  }
  o << "</table>\n";
  // Motions.
  o << "<table id=\"waves-motion\">\n<tr>" << Th("Step") << Th("Hook, load or crane tip")
    << Th("Heave amplitude") << Th("Heave sigma") << Th("Residual heave sigma")
    << Th("Residual heave max") << Th("Swing") << "</tr>\n";
  for (size_t i = 0; i < run.steps.size(); ++i) {
    for (const MotionResult& mr : run.steps[i].dynamics.motions) {
      o << "<tr>" << Td(EscapeXml(StepTitle(run.steps, i))) << Td(EscapeXml(mr.name))
        << Td(FormatLength(mr.heave_amplitude), true) << Td(FormatLength(mr.heave.sigma), true)
        << Td(mr.has_residual ? FormatLength(mr.residual_sigma) : "-", true)
        << Td(mr.has_residual ? FormatLength(mr.residual_max) : "-", true)
        << Td(mr.swing >= 0.0 ? FormatLength(mr.swing) : "-", true) << "</tr>\n";
    }
  }
  o << "</table>\n";
  // Slack and snap, saturation.
  std::ostringstream events;
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const StepDynamics& d = run.steps[i].dynamics;
    for (const SlackResult& s : d.slack) {
      events << "<tr>" << Td(EscapeXml(StepTitle(run.steps, i)))
             << Td("slack: " + EscapeXml(m.ropes[static_cast<size_t>(s.rope)].name))
             << Td(Fixed(s.event.start, 2) + " to " + Fixed(s.event.end, 2) + " s", true)
             << Td(s.event.retensioned ? "snap " + FormatForce(s.event.snap_tension) + " at " +
                                             Fixed(s.event.snap_time, 2) + " s"
                                       : "not taut again")
             << "</tr>\n";
    }
    for (const CompensationSaturation& c : d.saturation) {
      std::string limits;
      if (c.span.speed) limits += "speed";
      if (c.span.accel) limits += std::string(limits.empty() ? "" : ", ") + "acceleration";
      if (c.span.power) limits += std::string(limits.empty() ? "" : ", ") + "power";
      events << "<tr>" << Td(EscapeXml(StepTitle(run.steps, i)))
             << Td("saturated: " + EscapeXml(c.controller))
             << Td(Fixed(c.span.start, 2) + " to " + Fixed(c.span.end, 2) + " s", true)
             << Td("held back by " + limits + ", shortfall up to " + Fixed(c.span.max_shortfall, 3))
             << "</tr>\n";
    }
  }
  o << "<table id=\"waves-events\">\n<tr>" << Th("Step") << Th("Event") << Th("Time of the run")
    << Th("") << "</tr>\n";
  const std::string rows = events.str();
  o << (rows.empty()
            ? "<tr><td colspan=\"4\">no slack line and no saturated compensator</td></tr>\n"
            : rows);
  o << "</table>\n";
  // Checks over the time series.
  o << "<table id=\"waves-checks\">\n<tr>" << Th("Step") << Th("Check") << Th("Subject")
    << Th("Worst instant") << Th("Utilisation") << Th("") << "</tr>\n";
  for (size_t i = 0; i < run.steps.size(); ++i) {
    for (const CheckResult& c : run.steps[i].checks) {
      const double u = c.worst.utilisation;
      o << "<tr>" << Td(EscapeXml(StepTitle(run.steps, i))) << Td(EscapeXml(c.kind))
        << Td(EscapeXml(c.subject))
        << Td("t = " + Fixed(c.worst.time, 1) + " s into the step: " + EscapeXml(c.worst.text))
        << Td(u > 0.0 && std::isfinite(u) ? Fixed(100.0 * u, 0) + " %" : "-", true)
        << Td(c.ok ? "<span class=\"ok\">pass</span>" : "<span class=\"fail\">FAIL</span>")
        << "</tr>\n";
    }
  }
  o << "</table>\n";
  o << "<div class=\"charts\">\n" << WavesCharts(m, run) << "</div>\n";
  return o.str();
}

std::string WavesCharts(const SceneModel& m, const WavesRun& run) {
  if (!run.ran || run.steps.empty()) return {};
  std::string out;
  std::vector<LineChart::Mark> marks;
  for (size_t i = 0; i < run.steps.size(); ++i) {
    marks.push_back({run.steps[i].start_sec, std::to_string(i + 1)});
  }
  const std::vector<HookLoadResult>& first = run.steps.front().dynamics.hooks;
  const Joined loads = Join(run.steps, true);
  if (!loads.t.empty() && loads.y.size() == first.size()) {
    const ReducedSeries r = ReduceForPlot(loads.t, loads.y, kBuckets);
    LineChart c;
    c.title = "Hook loads in the sea state (dashed: static, calm water; numbers: plan steps)";
    c.x_label = "time of the run [s]";
    c.y_label = "hook load [kN]";
    c.x = r.x;
    c.marks = marks;
    for (size_t h = 0; h < first.size(); ++h) {
      const std::string name = m.bodies[static_cast<size_t>(first[h].hook)].name;
      ChartSeries load;
      load.name = name;
      load.style = ChartSeries::Style::kLine;
      for (double v : r.y[h]) load.y.push_back(v / 1e3);
      ChartSeries stat;
      stat.name = name + " static";
      stat.style = ChartSeries::Style::kLine;
      stat.dashed = true;
      for (double x : r.x) {
        // The static load of the step the instant belongs to.
        size_t step = 0;
        for (size_t i = 0; i < run.steps.size(); ++i) {
          if (x >= run.steps[i].start_sec) step = i;
        }
        const std::vector<HookLoadResult>& hooks = run.steps[step].dynamics.hooks;
        stat.y.push_back(h < hooks.size() ? hooks[h].static_load / 1e3 : NAN);
      }
      c.series.push_back(load);
      c.series.push_back(stat);
    }
    c.width = 960;
    c.height = 360;
    out += SvgLineChart(c);
  }
  const std::vector<MotionResult>& motions = run.steps.front().dynamics.motions;
  const Joined heights = Join(run.steps, false);
  if (!heights.t.empty() && heights.y.size() == motions.size()) {
    // Loads and crane tips (hooks hang with their loads; the tip shows the waves' part).
    std::vector<std::vector<double>> picked;
    std::vector<std::string> names;
    for (size_t k = 0; k < motions.size(); ++k) {
      const int b = m.FindBody(motions[k].name);
      const bool hook = b >= 0 && m.bodies[static_cast<size_t>(b)].role == BodyRole::kHook;
      if (hook) continue;
      picked.push_back(heights.y[k]);
      names.push_back(motions[k].name);
    }
    if (!picked.empty()) {
      const ReducedSeries r = ReduceForPlot(heights.t, picked, kBuckets);
      LineChart c;
      c.title = "Heights in earth axes: loads and crane tips (numbers: plan steps)";
      c.x_label = "time of the run [s]";
      c.y_label = "height [m]";
      c.x = r.x;
      c.marks = marks;
      for (size_t k = 0; k < picked.size(); ++k) {
        ChartSeries s;
        s.name = names[k];
        s.style = ChartSeries::Style::kLine;
        s.dashed = m.FindBody(names[k]) < 0;  // a crane tip
        s.y = r.y[k];
        c.series.push_back(s);
      }
      c.width = 960;
      c.height = 360;
      out += SvgLineChart(c);
    }
  }
  return out;
}

}  // namespace liftplan
