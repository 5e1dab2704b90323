#include "planner/operability/operability_heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/io/svg_chart.h"

namespace liftplan {
namespace {

std::string Num(double v, int decimals = 1) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

// Green (0) to amber (the limit) to red (1.5 x the limit and above).
std::string Colour(double v, double limit) {
  if (!std::isfinite(v)) return "#BBBBBB";
  const double t = std::clamp(v / limit, 0.0, 1.5);
  const auto mix = [](int a, int b, double s) {
    return static_cast<int>(std::lround(a + (b - a) * s));
  };
  int r, g, b;
  if (t <= 1.0) {  // #1A9850 -> #FDAE61
    r = mix(0x1A, 0xFD, t);
    g = mix(0x98, 0xAE, t);
    b = mix(0x50, 0x61, t);
  } else {  // #FDAE61 -> #D73027
    const double s = (t - 1.0) / 0.5;
    r = mix(0xFD, 0xD7, s);
    g = mix(0xAE, 0x30, s);
    b = mix(0x61, 0x27, s);
  }
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02X%02X%02X", r, g, b);
  return buffer;
}

// Shortest decimal text of an axis value (0.5, 10, 2.25).
std::string AxisText(double v) {
  for (int d = 0; d < 6; ++d) {
    const std::string s = Num(v, d);
    if (std::abs(std::stod(s) - v) < 1e-9 * std::max(1.0, std::abs(v))) return s;
  }
  return Num(v, 6);
}

}  // namespace

std::vector<std::vector<double>> LimitContour(const Heatmap& m) {
  std::vector<std::vector<double>> segments;
  const size_t nx = m.x.size(), ny = m.y.size();
  const auto at = [&](size_t ix, size_t iy) { return m.values[iy * nx + ix] - m.limit; };
  for (size_t iy = 0; iy + 1 < ny; ++iy) {
    for (size_t ix = 0; ix + 1 < nx; ++ix) {
      // Corners counter-clockwise from the lower left, and the crossings on the four edges.
      const double cx[4] = {m.x[ix], m.x[ix + 1], m.x[ix + 1], m.x[ix]};
      const double cy[4] = {m.y[iy], m.y[iy], m.y[iy + 1], m.y[iy + 1]};
      const double v[4] = {at(ix, iy), at(ix + 1, iy), at(ix + 1, iy + 1), at(ix, iy + 1)};
      if (!std::all_of(v, v + 4, [](double a) { return std::isfinite(a); })) continue;
      std::vector<double> px, py;
      for (int e = 0; e < 4; ++e) {
        const int f = (e + 1) % 4;
        const bool above_e = v[e] > 0.0, above_f = v[f] > 0.0;
        if (above_e == above_f) continue;
        const double s = v[e] / (v[e] - v[f]);
        px.push_back(cx[e] + s * (cx[f] - cx[e]));
        py.push_back(cy[e] + s * (cy[f] - cy[e]));
      }
      if (px.size() == 2) {
        segments.push_back({px[0], py[0], px[1], py[1]});
      } else if (px.size() == 4) {
        // A saddle: the centre's side decides which crossings join.
        const double centre = 0.25 * (v[0] + v[1] + v[2] + v[3]);
        const bool join_01 = (centre > 0.0) == (v[0] > 0.0);
        if (join_01) {
          segments.push_back({px[0], py[0], px[3], py[3]});
          segments.push_back({px[1], py[1], px[2], py[2]});
        } else {
          segments.push_back({px[0], py[0], px[1], py[1]});
          segments.push_back({px[2], py[2], px[3], py[3]});
        }
      }
    }
  }
  return segments;
}

std::string SvgHeatmap(const Heatmap& m) {
  const int left = 64, top = 34, bottom = 48, right = 110;
  const int nx = static_cast<int>(m.x.size()), ny = static_cast<int>(m.y.size());
  const int w = left + nx * m.cell_width + right, h = top + ny * m.cell_height + bottom;
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(w) +
                  "\" height=\"" + std::to_string(h) + "\" viewBox=\"0 0 " + std::to_string(w) +
                  " " + std::to_string(h) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s += "<text x=\"" + std::to_string(left) + "\" y=\"18\" font-size=\"13\" font-weight=\"bold\">" +
       EscapeXml(m.title) + "</text>\n";
  // Cell (ix, iy): Hs grows upwards.
  const auto cell_x = [&](int ix) { return left + ix * m.cell_width; };
  const auto cell_y = [&](int iy) { return top + (ny - 1 - iy) * m.cell_height; };
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const size_t k = static_cast<size_t>(iy * nx + ix);
      const double v = m.values[k];
      const bool bold = k < m.marked.size() && m.marked[k];
      s += "<rect x=\"" + std::to_string(cell_x(ix)) + "\" y=\"" + std::to_string(cell_y(iy)) +
           "\" width=\"" + std::to_string(m.cell_width) + "\" height=\"" +
           std::to_string(m.cell_height) + "\" fill=\"" + Colour(v, m.limit) +
           "\" stroke=\"#FFFFFF\">" +
           (k < m.notes.size() ? "<title>" + EscapeXml(m.notes[k]) + "</title>" : "") + "</rect>\n";
      s += "<text x=\"" + std::to_string(cell_x(ix) + m.cell_width / 2) + "\" y=\"" +
           std::to_string(cell_y(iy) + m.cell_height / 2 + 4) + "\" text-anchor=\"middle\"" +
           (bold ? " font-weight=\"bold\"" : "") + ">" + (std::isfinite(v) ? Num(v, 2) : "-") +
           "</text>\n";
    }
  }
  // Axes: a tick label per row and column, at the cell centres.
  for (int ix = 0; ix < nx; ++ix) {
    s += "<text x=\"" + std::to_string(cell_x(ix) + m.cell_width / 2) + "\" y=\"" +
         std::to_string(top + ny * m.cell_height + 14) + "\" text-anchor=\"middle\">" +
         AxisText(m.x[static_cast<size_t>(ix)]) + "</text>\n";
  }
  for (int iy = 0; iy < ny; ++iy) {
    s += "<text x=\"" + std::to_string(left - 6) + "\" y=\"" +
         std::to_string(cell_y(iy) + m.cell_height / 2 + 4) + "\" text-anchor=\"end\">" +
         AxisText(m.y[static_cast<size_t>(iy)]) + "</text>\n";
  }
  s += "<text x=\"" + std::to_string(left + nx * m.cell_width / 2) + "\" y=\"" +
       std::to_string(h - 10) + "\" text-anchor=\"middle\">" + EscapeXml(m.x_label) + "</text>\n";
  s += "<text x=\"14\" y=\"" + std::to_string(top + ny * m.cell_height / 2) +
       "\" text-anchor=\"middle\" transform=\"rotate(-90 14 " +
       std::to_string(top + ny * m.cell_height / 2) + ")\">" + EscapeXml(m.y_label) + "</text>\n";
  // The limit contour, mapped from axis units to pixels between the cell centres.
  const auto px = [&](double x) {
    if (nx == 1) return static_cast<double>(cell_x(0) + m.cell_width / 2);
    const double f = (x - m.x.front()) / (m.x.back() - m.x.front());
    return cell_x(0) + m.cell_width / 2.0 + f * (nx - 1) * m.cell_width;
  };
  const auto py = [&](double y) {
    if (ny == 1) return static_cast<double>(cell_y(0) + m.cell_height / 2);
    const double f = (y - m.y.front()) / (m.y.back() - m.y.front());
    return cell_y(0) + m.cell_height / 2.0 - f * (ny - 1) * m.cell_height;
  };
  for (const std::vector<double>& seg : LimitContour(m)) {
    s += "<line x1=\"" + Num(px(seg[0])) + "\" y1=\"" + Num(py(seg[1])) + "\" x2=\"" +
         Num(px(seg[2])) + "\" y2=\"" + Num(py(seg[3])) +
         "\" stroke=\"#000000\" stroke-width=\"2.5\"/>\n";
  }
  // Legend.
  const int lx = left + nx * m.cell_width + 16;
  const double stops[] = {0.0, 0.5, 1.0, 1.25, 1.5};
  for (int i = 0; i < 5; ++i) {
    const int y = top + i * 18;
    s += "<rect x=\"" + std::to_string(lx) + "\" y=\"" + std::to_string(y) +
         "\" width=\"14\" height=\"14\" fill=\"" + Colour(stops[i] * m.limit, m.limit) + "\"/>\n";
    s += "<text x=\"" + std::to_string(lx + 20) + "\" y=\"" + std::to_string(y + 11) + "\">" +
         Num(stops[i] * m.limit, 2) + (i == 4 ? "+" : "") + "</text>\n";
  }
  s += "<line x1=\"" + std::to_string(lx) + "\" y1=\"" + std::to_string(top + 104) + "\" x2=\"" +
       std::to_string(lx + 14) + "\" y2=\"" + std::to_string(top + 104) +
       "\" stroke=\"#000000\" stroke-width=\"2.5\"/>\n";
  s += "<text x=\"" + std::to_string(lx + 20) + "\" y=\"" + std::to_string(top + 108) + "\">" +
       Num(m.limit, 1) + "</text>\n";
  s += "</svg>\n";
  return s;
}

}  // namespace liftplan
