#include "engine/waves/rao.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include "engine/base/numbers.h"

namespace liftplan {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr std::uintmax_t kMaxRaoFileBytes = 16u << 20;
const char* const kDofNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

struct Token {
  std::string text;
  int column = 0;  // 1-based
};

std::vector<Token> Split(const std::string& line, char separator) {
  std::vector<Token> out;
  size_t i = 0;
  while (i <= line.size()) {
    if (separator == ' ') {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i >= line.size()) break;
      size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
      out.push_back({line.substr(i, j - i), static_cast<int>(i) + 1});
      i = j;
    } else {
      size_t j = line.find(separator, i);
      if (j == std::string::npos) j = line.size();
      size_t a = i, b = j;
      while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
      while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t' || line[b - 1] == '\r')) --b;
      out.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
      i = j + 1;
    }
  }
  return out;
}

// A finite number taking the whole token (Fortran's E notation included), or nullopt.
std::optional<double> Number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::string Show(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// The grid being read: per (period, heading) the six DOF, and where each was given.
struct Grid {
  std::map<std::pair<double, double>, std::array<std::optional<std::complex<double>>, 6>> cells;
  std::vector<double> periods, headings;
  void Note(double period, double heading) {
    if (std::find(periods.begin(), periods.end(), period) == periods.end())
      periods.push_back(period);
    if (std::find(headings.begin(), headings.end(), heading) == headings.end()) {
      headings.push_back(heading);
    }
  }
};

bool Finish(Grid& grid, const std::string& file, RaoTable& table, Diagnostics& diag) {
  if (grid.cells.empty()) {
    diag.Error({file, 0, 0}, "expected RAO rows, found none");
    return false;
  }
  std::sort(grid.periods.begin(), grid.periods.end());
  std::sort(grid.headings.begin(), grid.headings.end());
  table = RaoTable{};
  table.file = file;
  table.periods = grid.periods;
  for (double h : grid.headings) table.headings.push_back(h * kDeg);
  const size_t np = grid.periods.size();
  for (auto& v : table.values) v.assign(np * grid.headings.size(), {});
  for (size_t h = 0; h < grid.headings.size(); ++h) {
    for (size_t p = 0; p < np; ++p) {
      const auto it = grid.cells.find({grid.periods[p], grid.headings[h]});
      for (int d = 0; d < 6; ++d) {
        if (it == grid.cells.end() || !it->second[d]) {
          diag.Error({file, 0, 0},
                     "expected every DOF at every period and heading (a full grid), "
                     "found no " +
                         std::string(kDofNames[d]) + " at period " + Show(grid.periods[p]) +
                         " s, heading " + Show(grid.headings[h]) + " deg");
          return false;
        }
        table.values[d][h * np + p] = *it->second[d];
      }
    }
  }
  return true;
}

bool ReadWhole(const std::string& path, std::string& text, Diagnostics& diag) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::is_regular_file(status)) {
    diag.Error({path, 0, 0}, "cannot read RAO file '" + path +
                                 "': expected a regular file, found " +
                                 (ec ? "nothing there" : "no regular file"));
    return false;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxRaoFileBytes) {
    diag.Error({path, 0, 0}, "cannot read RAO file '" + path + "': expected at most 16 MiB");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream all;
  all << in.rdbuf();
  if (!in) {
    diag.Error({path, 0, 0}, "cannot read RAO file '" + path + "'");
    return false;
  }
  text = all.str();
  return true;
}

std::complex<double> Lerp(const std::complex<double>& a, const std::complex<double>& b, double f) {
  const double mod = (1.0 - f) * std::abs(a) + f * std::abs(b);
  double d = std::arg(b) - std::arg(a);
  d -= 2.0 * kPi * std::round(d / (2.0 * kPi));
  return std::polar(mod, std::arg(a) + f * d);
}

// Index i and weight f with x between xs[i] and xs[i + 1]; held at the ends.
void Bracket(const std::vector<double>& xs, double x, size_t& i, double& f) {
  if (xs.size() == 1 || x <= xs.front()) {
    i = 0;
    f = 0.0;
    return;
  }
  if (x >= xs.back()) {
    i = xs.size() - 2;
    f = 1.0;
    return;
  }
  i = static_cast<size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) - 1;
  f = (x - xs[i]) / (xs[i + 1] - xs[i]);
}

}  // namespace

bool ParseWamit4(const std::string& text, const std::string& file, double ulen, RaoTable& table,
                 Diagnostics& diag) {
  if (!(ulen > 0.0)) {
    diag.Error({file, 0, 0}, "expected a WAMIT length scale ULEN > 0 m, got " + Show(ulen));
    return false;
  }
  Grid grid;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<Token> t = Split(line, ' ');
    if (t.empty()) continue;
    if (t.size() != 7) {
      diag.Error({file, n, t.front().column},
                 "expected 7 numbers (PER BETA I MOD PHA RE IM), found " +
                     std::to_string(t.size()) + " fields");
      return false;
    }
    double v[7];
    for (int k = 0; k < 7; ++k) {
      const std::optional<double> x = Number(t[k].text);
      if (!x) {
        diag.Error({file, n, t[k].column}, "expected a number, found '" + t[k].text + "'");
        return false;
      }
      v[k] = *x;
    }
    if (!(v[0] > 0.0)) {
      diag.Error({file, n, t[0].column},
                 "expected a wave period > 0 s, found " + t[0].text +
                     " (zero and infinite periods belong to WAMIT's added mass, not to RAOs)");
      return false;
    }
    if (v[2] != std::floor(v[2]) || v[2] < 1 || v[2] > 6) {
      diag.Error({file, n, t[2].column}, "expected a DOF number 1 to 6, found " + t[2].text);
      return false;
    }
    if (v[3] < 0.0) {
      diag.Error({file, n, t[3].column}, "expected a modulus >= 0, found " + t[3].text);
      return false;
    }
    const std::complex<double> polar = std::polar(v[3], v[4] * kDeg), parts(v[5], v[6]);
    if (std::abs(polar - parts) > 1e-3 * v[3] + 1e-6) {
      diag.Error(
          {file, n, t[5].column},
          "expected RE and IM to agree with MOD and PHA, found |MOD e^(i PHA) - (RE + i IM)| "
          "= " +
              Show(std::abs(polar - parts)));
      return false;
    }
    const int dof = static_cast<int>(v[2]) - 1;
    auto& cell = grid.cells[{v[0], v[1]}];
    if (cell[dof]) {
      diag.Error({file, n, t[0].column},
                 "expected one row per period, heading and DOF, found a "
                 "second " +
                     std::string(kDofNames[dof]) + " at period " + t[0].text + " s, heading " +
                     t[1].text + " deg");
      return false;
    }
    cell[dof] = polar / (dof >= 3 ? ulen : 1.0);
    grid.Note(v[0], v[1]);
  }
  return Finish(grid, file, table, diag);
}

bool ParseRaoCsv(const std::string& text, const std::string& file, RaoTable& table,
                 Diagnostics& diag) {
  static const char* const kHeader[14] = {
      "period_s",       "heading_deg",     "surge",           "surge_phase_deg", "sway",
      "sway_phase_deg", "heave",           "heave_phase_deg", "roll_deg",        "roll_phase_deg",
      "pitch_deg",      "pitch_phase_deg", "yaw_deg",         "yaw_phase_deg"};
  Grid grid;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos ||
        line[line.find_first_not_of(" \t")] == '#') {
      continue;
    }
    const std::vector<Token> t = Split(line, ',');
    if (!header) {
      for (size_t k = 0; k < 14; ++k) {
        if (k >= t.size() || t[k].text != kHeader[k]) {
          diag.Error({file, n, k < t.size() ? t[k].column : static_cast<int>(line.size()) + 1},
                     std::string("expected the RAO header column '") + kHeader[k] + "', found '" +
                         (k < t.size() ? t[k].text : "") + "'");
          return false;
        }
      }
      if (t.size() != 14) {
        diag.Error({file, n, t[14].column},
                   "expected 14 header columns, found " + std::to_string(t.size()));
        return false;
      }
      header = true;
      continue;
    }
    if (t.size() != 14) {
      diag.Error({file, n, 1}, "expected 14 values, found " + std::to_string(t.size()));
      return false;
    }
    double v[14];
    for (int k = 0; k < 14; ++k) {
      const std::optional<double> x = Number(t[k].text);
      if (!x) {
        diag.Error({file, n, t[k].column}, std::string("expected a number for ") + kHeader[k] +
                                               ", found '" + t[k].text + "'");
        return false;
      }
      v[k] = *x;
    }
    if (!(v[0] > 0.0)) {
      diag.Error({file, n, t[0].column}, "expected a wave period > 0 s, found " + t[0].text);
      return false;
    }
    auto& cell = grid.cells[{v[0], v[1]}];
    if (cell[0]) {
      diag.Error({file, n, t[0].column},
                 "expected one row per period and heading, found a second "
                 "at period " +
                     t[0].text + " s, heading " + t[1].text + " deg");
      return false;
    }
    for (int d = 0; d < 6; ++d) {
      const double mod = v[2 + 2 * d];
      if (mod < 0.0) {
        diag.Error({file, n, t[2 + 2 * d].column},
                   "expected an amplitude >= 0, found " + t[2 + 2 * d].text);
        return false;
      }
      cell[d] = std::polar(mod * (d >= 3 ? kDeg : 1.0), v[3 + 2 * d] * kDeg);
    }
    grid.Note(v[0], v[1]);
  }
  if (!header) {
    diag.Error({file, 0, 0}, "expected a header row, found an empty file");
    return false;
  }
  return Finish(grid, file, table, diag);
}

bool ReadWamit4(const std::string& path, double ulen, RaoTable& table, Diagnostics& diag) {
  std::string text;
  return ReadWhole(path, text, diag) && ParseWamit4(text, path, ulen, table, diag);
}

bool ReadRaoCsv(const std::string& path, RaoTable& table, Diagnostics& diag) {
  std::string text;
  return ReadWhole(path, text, diag) && ParseRaoCsv(text, path, table, diag);
}

namespace {
// The table's headings on the circle: whether they wrap around, and whether they are the half
// circle 0 to 180 deg of a symmetric vessel.
bool Cyclic(const std::vector<double>& h) {
  if (h.size() < 2) return false;
  double gap = 0.0;
  for (size_t i = 1; i < h.size(); ++i) gap = std::max(gap, h[i] - h[i - 1]);
  return h.front() + 2.0 * kPi - h.back() <= gap + 1e-9;
}
bool HalfCircle(const std::vector<double>& h) {
  return h.size() >= 2 && std::abs(h.front()) < 1e-9 && std::abs(h.back() - kPi) < 1e-9;
}
}  // namespace

bool RaoTable::CoversHeading(double heading) const {
  if (headings.empty()) return false;
  if (Cyclic(headings) || HalfCircle(headings)) return true;
  double b = heading - 2.0 * kPi * std::floor((heading - headings.front()) / (2.0 * kPi));
  return b <= headings.back() + 1e-9;
}

std::complex<double> RaoTable::At(int dof, double period, double heading) const {
  const size_t np = periods.size();
  size_t ip = 0;
  double fp = 0.0;
  Bracket(periods, period, ip, fp);
  const auto at = [&](size_t h) {
    const std::complex<double>& a = values[static_cast<size_t>(dof)][h * np + ip];
    if (np == 1) return a;
    return Lerp(a, values[static_cast<size_t>(dof)][h * np + ip + 1], fp);
  };
  // The heading within [h0, h0 + 2 pi).
  double b = heading - 2.0 * kPi * std::floor((heading - headings.front()) / (2.0 * kPi));
  double sign = 1.0;
  if (!Cyclic(headings) && HalfCircle(headings) && b > kPi) {
    b = 2.0 * kPi - b;  // the mirror image, y -> -y
    if (dof == 1 || dof == 3 || dof == 5) sign = -1.0;
  }
  if (headings.size() == 1) return sign * at(0);
  if (b > headings.back() && Cyclic(headings)) {
    const double f = (b - headings.back()) / (headings.front() + 2.0 * kPi - headings.back());
    return sign * Lerp(at(headings.size() - 1), at(0), f);
  }
  size_t ih = 0;
  double fh = 0.0;
  Bracket(headings, b, ih, fh);
  return sign * Lerp(at(ih), at(ih + 1), fh);
}

}  // namespace liftplan
