// Line charts as inline SVG for the HTML reports: one or more series over a numeric or
// categorical x axis, with axis ticks at round numbers, a legend and a title. Pure text output.
#pragma once

#include <string>
#include <vector>

namespace liftplan {

struct ChartSeries {
  // Lines and points (up to 40 points on the x axis), a line alone (a limit, a curve), or points
  // alone (discrete states such as plan steps, which nothing joins).
  enum class Style { kLineAndPoints, kLine, kPoints };
  std::string name;
  std::vector<double> y;  // one value per x; a non-finite value leaves a gap
  bool dashed = false;
  Style style = Style::kLineAndPoints;
  std::vector<std::string> labels;  // optional, one per x: drawn beside the point
};

struct LineChart {
  std::string title;
  std::string x_label;  // with its unit: "slew angle [deg]"
  std::string y_label;  // with its unit: "tension [kN]"
  // Numeric x values, or (when empty) the categories below, evenly spaced.
  std::vector<double> x;
  bool x_degrees = false;  // ticks at 15, 30, 45 or 90 deg steps
  std::vector<std::string> categories;
  // Numeric x: vertical marks with a label at the top (the start of each plan step on a time
  // axis).
  struct Mark {
    double x = 0.0;
    std::string label;
  };
  std::vector<Mark> marks;
  std::vector<ChartSeries> series;
  int width = 640;  // px
  int height = 320;
};

// The chart as an <svg> element (no scripts, no external references).
std::string SvgLineChart(const LineChart& chart);

// Tick values at round numbers (1, 2, 2.5, 5 x 10^n) covering [lo, hi]; widens lo/hi to them.
std::vector<double> NiceTicks(double& lo, double& hi, int target_count);

// Text with &, <, >, " escaped for HTML and SVG.
std::string EscapeXml(const std::string& text);

}  // namespace liftplan
