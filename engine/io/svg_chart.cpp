#include "engine/io/svg_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace liftplan {
namespace {

// A palette that stays distinguishable in print (Okabe-Ito, without yellow).
constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                    "#56B4E9", "#E69F00", "#000000", "#8C564B"};

std::string Num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

std::string TickText(double v, double step) {
  char buffer[32];
  int decimals = 0;
  while (decimals < 6 && std::abs(step * std::pow(10.0, decimals) -
                                  std::round(step * std::pow(10.0, decimals))) > 1e-6) {
    ++decimals;
  }
  if (std::abs(v) < 0.5 * step * 1e-6) v = 0.0;
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

}  // namespace

std::string EscapeXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<double> NiceTicks(double& lo, double& hi, int target_count) {
  if (!(hi > lo)) {
    const double pad = std::max(1.0, std::abs(lo) * 0.1);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(1, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  lo = std::floor(lo / step + 1e-9) * step;
  hi = std::ceil(hi / step - 1e-9) * step;
  std::vector<double> ticks;
  for (double t = lo; t <= hi + 0.5 * step; t += step) ticks.push_back(t);
  return ticks;
}

namespace {

// A legend entry at (lx, ly): the series' line or point, and its name.
std::string LegendEntry(const ChartSeries& s, const std::string& colour, double lx, double ly) {
  std::string o;
  if (s.style == ChartSeries::Style::kPoints) {
    o += "<circle cx=\"" + Num(lx + 11) + "\" cy=\"" + Num(ly - 4) + "\" r=\"4.5\" fill=\"" +
         colour + "\"/>\n";
  } else {
    o += "<line x1=\"" + Num(lx) + "\" y1=\"" + Num(ly - 4) + "\" x2=\"" + Num(lx + 22) +
         "\" y2=\"" + Num(ly - 4) + "\" stroke=\"" + colour + "\" stroke-width=\"2\"" +
         (s.dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
  }
  o += "<text x=\"" + Num(lx + 28) + "\" y=\"" + Num(ly) + "\">" + EscapeXml(s.name) + "</text>\n";
  return o;
}

// A point's label, 11 px text, as the box it covers: [x0, x1] x [y0, y1], y down.
struct LabelBox {
  double x0, x1, y0, y1;
};

// The baseline y for a label of `chars` characters at (x, y): moved up a line at a time while
// it would cover one placed before (two steps at nearly the same point of a load chart), or,
// when that leaves the plot's top, down from where it was.
double PlaceLabel(std::vector<LabelBox>& placed, double x, double y, size_t chars, double top) {
  const double w = 6.5 * static_cast<double>(chars), h = 11.0, line = 12.0;
  const auto free_at = [&](double baseline) {
    for (const LabelBox& b : placed) {
      if (x < b.x1 && x + w > b.x0 && baseline - h < b.y1 && baseline > b.y0) return false;
    }
    return true;
  };
  double at = y;
  while (!free_at(at) && at - line - h >= top) at -= line;
  if (!free_at(at)) {
    at = y;
    for (int i = 0; i < 50 && !free_at(at); ++i) at += line;
  }
  placed.push_back({x, x + w, at - h, at});
  return at;
}

// Marks at the same x (a step of no duration and the next) share one line, their labels joined
// by commas.
std::vector<LineChart::Mark> MergedMarks(const std::vector<LineChart::Mark>& in) {
  std::vector<LineChart::Mark> marks;
  for (const LineChart::Mark& mark : in) {
    if (!marks.empty() && marks.back().x == mark.x) {
      marks.back().label += "," + mark.label;
    } else {
      marks.push_back(mark);
    }
  }
  return marks;
}

}  // namespace

std::string SvgLineChart(const LineChart& c) {
  const double left = 78, right = 16, top = 34, bottom = 52;
  // The legend's rows of three, below the x axis's title (which sits 16 px above c.height).
  const double legend_h = 20.0 * ((c.series.size() + 2) / 3) + 8.0;
  const double w = c.width, h = c.height + legend_h;
  const double plot_w = w - left - right, plot_h = c.height - top - bottom;
  const bool numeric = !c.x.empty();
  const size_t n = numeric ? c.x.size() : c.categories.size();

  // Ranges.
  double x_lo = 0.0, x_hi = std::max<double>(1.0, static_cast<double>(n) - 1.0);
  if (numeric) {
    x_lo = *std::min_element(c.x.begin(), c.x.end());
    x_hi = *std::max_element(c.x.begin(), c.x.end());
  }
  double y_lo = 1e300, y_hi = -1e300;
  for (const ChartSeries& s : c.series) {
    for (double v : s.y) {
      if (!std::isfinite(v)) continue;
      y_lo = std::min(y_lo, v);
      y_hi = std::max(y_hi, v);
    }
  }
  if (y_lo > y_hi) y_lo = y_hi = 0.0;
  y_lo = std::min(y_lo, 0.0);  // forces and tensions read against zero
  y_hi = std::max(y_hi, 0.0);
  const std::vector<double> y_ticks = NiceTicks(y_lo, y_hi, 5);
  // Numeric x: the axis spans the data exactly, with ticks at round values inside it.
  std::vector<double> x_ticks;
  if (numeric) {
    if (!(x_hi > x_lo)) {
      x_lo -= 1.0;
      x_hi += 1.0;
    }
    double lo = x_lo, hi = x_hi;
    std::vector<double> nice = NiceTicks(lo, hi, 8);
    double step = nice.size() > 1 ? nice[1] - nice[0] : (x_hi - x_lo);
    if (c.x_degrees && x_hi - x_lo >= 60.0) {
      for (double d : {15.0, 30.0, 45.0, 90.0}) {
        step = d;
        if ((x_hi - x_lo) / d <= 12.0) break;
      }
    }
    for (double t = std::ceil(x_lo / step - 1e-9) * step; t <= x_hi + 1e-9 * step; t += step) {
      x_ticks.push_back(t);
    }
  }
  const double x_pad = numeric ? 0.0 : 0.5;
  const auto X = [&](double x) {
    return left + (x - x_lo + x_pad) / (x_hi - x_lo + 2.0 * x_pad) * plot_w;
  };
  const auto Y = [&](double y) { return top + (y_hi - y) / (y_hi - y_lo) * plot_h; };

  std::string o;
  o += "<svg width=\"" + Num(w) + "\" height=\"" + Num(h) + "\" viewBox=\"0 0 " + Num(w) + " " +
       Num(h) +
       "\" font-family=\"DejaVu Sans, Verdana, sans-serif\" font-size=\"12\" role=\"img\">\n";
  o += "<title>" + EscapeXml(c.title) + "</title>\n";
  o += "<rect x=\"0\" y=\"0\" width=\"" + Num(w) + "\" height=\"" + Num(h) +
       "\" fill=\"#ffffff\"/>\n";
  o += "<text x=\"" + Num(left) + "\" y=\"20\" font-size=\"14\" font-weight=\"bold\">" +
       EscapeXml(c.title) + "</text>\n";
  // Grid and y ticks.
  for (double t : y_ticks) {
    const double y = Y(t);
    o += "<line x1=\"" + Num(left) + "\" y1=\"" + Num(y) + "\" x2=\"" + Num(left + plot_w) +
         "\" y2=\"" + Num(y) + "\" stroke=\"" + (std::abs(t) < 1e-12 ? "#888" : "#e2e2e2") +
         "\"/>\n";
    o += "<text x=\"" + Num(left - 6) + "\" y=\"" + Num(y + 4) + "\" text-anchor=\"end\">" +
         TickText(t, y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0) + "</text>\n";
  }
  // x ticks.
  if (numeric) {
    for (double t : x_ticks) {
      const double x = X(t);
      o += "<line x1=\"" + Num(x) + "\" y1=\"" + Num(top) + "\" x2=\"" + Num(x) + "\" y2=\"" +
           Num(top + plot_h) + "\" stroke=\"#f0f0f0\"/>\n";
      o += "<text x=\"" + Num(x) + "\" y=\"" + Num(top + plot_h + 16) +
           "\" text-anchor=\"middle\">" +
           TickText(t, x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : x_hi - x_lo) + "</text>\n";
    }
    for (const LineChart::Mark& mark : MergedMarks(c.marks)) {
      if (!(mark.x >= x_lo && mark.x <= x_hi)) continue;
      const double x = X(mark.x);
      o += "<line x1=\"" + Num(x) + "\" y1=\"" + Num(top) + "\" x2=\"" + Num(x) + "\" y2=\"" +
           Num(top + plot_h) + "\" stroke=\"#999\" stroke-dasharray=\"2 3\"/>\n";
      o += "<text x=\"" + Num(x + 3) + "\" y=\"" + Num(top + 11) +
           "\" font-size=\"10\" fill=\"#555\">" + EscapeXml(mark.label) + "</text>\n";
    }
  } else {
    for (size_t i = 0; i < n; ++i) {
      o += "<text x=\"" + Num(X(static_cast<double>(i))) + "\" y=\"" + Num(top + plot_h + 16) +
           "\" text-anchor=\"middle\">" + EscapeXml(c.categories[i]) + "</text>\n";
    }
  }
  o += "<rect x=\"" + Num(left) + "\" y=\"" + Num(top) + "\" width=\"" + Num(plot_w) +
       "\" height=\"" + Num(plot_h) + "\" fill=\"none\" stroke=\"#444\"/>\n";
  o += "<text x=\"" + Num(left + 0.5 * plot_w) + "\" y=\"" + Num(top + plot_h + 36) +
       "\" text-anchor=\"middle\">" + EscapeXml(c.x_label) + "</text>\n";
  o += "<text transform=\"translate(16 " + Num(top + 0.5 * plot_h) +
       ") rotate(-90)\" text-anchor=\"middle\">" + EscapeXml(c.y_label) + "</text>\n";

  // Series.
  std::vector<LabelBox> labels;
  for (size_t k = 0; k < c.series.size(); ++k) {
    const ChartSeries& s = c.series[k];
    const std::string colour = kColours[k % (sizeof kColours / sizeof kColours[0])];
    std::string path;
    bool pen_down = false;
    for (size_t i = 0; i < n && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) {
        pen_down = false;
        continue;
      }
      const double xv = numeric ? c.x[i] : static_cast<double>(i);
      path += (pen_down ? " L" : " M") + Num(X(xv)) + " " + Num(Y(s.y[i]));
      pen_down = true;
    }
    const bool line = s.style != ChartSeries::Style::kPoints;
    const bool points = s.style == ChartSeries::Style::kPoints ||
                        (s.style == ChartSeries::Style::kLineAndPoints && n <= 40);
    if (line && !path.empty()) {
      o += "<path d=\"" + path.substr(1) + "\" fill=\"none\" stroke=\"" + colour +
           "\" stroke-width=\"2\"" + (s.dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
    }
    for (size_t i = 0; i < n && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      const double xv = numeric ? c.x[i] : static_cast<double>(i);
      if (points) {
        o += "<circle cx=\"" + Num(X(xv)) + "\" cy=\"" + Num(Y(s.y[i])) + "\" r=\"" +
             (s.style == ChartSeries::Style::kPoints ? "4.5" : "3.5") + "\" fill=\"" + colour +
             "\"/>\n";
      }
      if (i < s.labels.size() && !s.labels[i].empty()) {
        const double ly = PlaceLabel(labels, X(xv) + 6, Y(s.y[i]) - 6, s.labels[i].size(), top);
        o += "<text x=\"" + Num(X(xv) + 6) + "\" y=\"" + Num(ly) + "\" font-size=\"11\" fill=\"" +
             colour + "\">" + EscapeXml(s.labels[i]) + "</text>\n";
      }
    }
    // Legend: three entries a row below the plot.
    const double lx = left + (k % 3) * (plot_w / 3.0);
    const double ly = c.height + 20.0 * (k / 3) + 10.0;
    o += LegendEntry(s, colour, lx, ly);
  }
  o += "</svg>\n";
  return o;
}

}  // namespace liftplan
