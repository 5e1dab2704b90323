// A heatmap as inline SVG for the operability page: a grid of cells over two numeric axes,
// coloured by a value (green at 0, amber at the limit 1, red from 1.5 up; grey for a cell without
// a value), each cell labelled with its value, and the contour where the value crosses the limit
// drawn through the cell centres (marching squares with linear interpolation). Pure text output.
#pragma once

#include <string>
#include <vector>

namespace liftplan {

struct Heatmap {
  std::string title;
  std::string x_label, y_label;  // with their units
  std::vector<double> x, y;      // cell centres, increasing
  // values[iy * x.size() + ix]; a non-finite value is a cell without a value.
  std::vector<double> values;
  std::vector<bool> marked;        // optional, per cell: drawn with a bold label (NO-GO)
  std::vector<std::string> notes;  // optional, per cell: its tooltip (the governing criterion)
  double limit = 1.0;
  int cell_width = 44, cell_height = 26;  // px
};

// The heatmap as an <svg> element (no scripts, no external references).
std::string SvgHeatmap(const Heatmap& map);

// The contour's segments where the values cross `limit`, in the axes' units: {x0, y0, x1, y1}
// per segment, squares of four finite values only.
std::vector<std::vector<double>> LimitContour(const Heatmap& map);

}  // namespace liftplan
