#include "engine/io/format.h"

#include <cmath>
#include <cstdio>

#include "engine/base/numbers.h"

namespace liftplan {
namespace {

// Three significant figures at least, never an exponent, never "-0".
std::string Scaled(double value, double scale, const char* unit) {
  const double v = value / scale;
  const double a = std::abs(v);
  const int decimals = a >= 100.0 ? 0 : a >= 10.0 ? 1 : 2;
  return FormatFixed(v, decimals) + " " + unit;
}
}  // namespace

std::string FormatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string s(buffer);
  // "-0.00" reads as a sign error to a person.
  bool all_zero = true;
  for (char c : s) all_zero = all_zero && (c == '-' || c == '0' || c == '.');
  if (all_zero && !s.empty() && s[0] == '-') s.erase(0, 1);
  return s;
}

std::string FormatMass(double kg) {
  return std::abs(kg) >= 1000.0 ? Scaled(kg, 1000.0, "t") : Scaled(kg, 1.0, "kg");
}

std::string FormatLength(double m) { return FormatFixed(m, 2) + " m"; }

std::string FormatAngle(double rad) { return FormatFixed(rad * 180.0 / kPi, 1) + " deg"; }

std::string FormatForce(double n) {
  const double a = std::abs(n);
  if (a >= 1e6) return Scaled(n, 1e6, "MN");
  if (a >= 1e3) return Scaled(n, 1e3, "kN");
  return Scaled(n, 1.0, "N");
}

std::string FormatMoment(double nm) {
  const double a = std::abs(nm);
  if (a >= 1e6) return Scaled(nm, 1e6, "MN*m");
  if (a >= 1e3) return Scaled(nm, 1e3, "kN*m");
  return Scaled(nm, 1.0, "N*m");
}

std::string FormatSpeed(double m_per_s) { return FormatFixed(m_per_s, 2) + " m/s"; }

std::string FormatAngularSpeed(double rad_per_s) {
  return FormatFixed(rad_per_s * 180.0 / kPi, 2) + " deg/s";
}

}  // namespace liftplan
