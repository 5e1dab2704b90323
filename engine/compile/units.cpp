#include "engine/compile/units.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "engine/base/numbers.h"

namespace liftplan {
namespace {

struct UnitDef {
  std::string_view symbol;
  Dimension dimension;
  double to_si;  // SI value of one unit
};

// Every unit the scene file knows. Aliases come after the canonical symbol.
constexpr UnitDef kUnits[] = {
    {"m", Dimension::kLength, 1.0},
    {"mm", Dimension::kLength, 1e-3},
    {"cm", Dimension::kLength, 1e-2},
    {"km", Dimension::kLength, 1e3},
    {"kg", Dimension::kMass, 1.0},
    {"t", Dimension::kMass, 1e3},
    {"N", Dimension::kForce, 1.0},
    {"kN", Dimension::kForce, 1e3},
    {"MN", Dimension::kForce, 1e6},
    {"N*m", Dimension::kMoment, 1.0},
    {"kN*m", Dimension::kMoment, 1e3},
    {"MN*m", Dimension::kMoment, 1e6},
    {"rad", Dimension::kAngle, 1.0},
    {"deg", Dimension::kAngle, kPi / 180.0},
    {"s", Dimension::kTime, 1.0},
    {"min", Dimension::kTime, 60.0},
    {"h", Dimension::kTime, 3600.0},
    {"m/s", Dimension::kSpeed, 1.0},
    {"m/min", Dimension::kSpeed, 1.0 / 60.0},
    {"mm/s", Dimension::kSpeed, 1e-3},
    {"rad/s", Dimension::kAngularSpeed, 1.0},
    {"deg/s", Dimension::kAngularSpeed, kPi / 180.0},
    {"deg/min", Dimension::kAngularSpeed, kPi / 180.0 / 60.0},
    {"rpm", Dimension::kAngularSpeed, 2.0 * kPi / 60.0},
    {"m/s^2", Dimension::kAcceleration, 1.0},
    {"rad/s^2", Dimension::kAngularAcceleration, 1.0},
    {"deg/s^2", Dimension::kAngularAcceleration, kPi / 180.0},
    {"kg/m", Dimension::kLinearDensity, 1.0},
    {"t/m", Dimension::kLinearDensity, 1e3},
    {"kg*m^2", Dimension::kInertia, 1.0},
    {"t*m^2", Dimension::kInertia, 1e3},
    {"N/m", Dimension::kStiffness, 1.0},
    {"kN/m", Dimension::kStiffness, 1e3},
    {"MN/m", Dimension::kStiffness, 1e6},
    {"W", Dimension::kPower, 1.0},
    {"kW", Dimension::kPower, 1e3},
    {"MW", Dimension::kPower, 1e6},
    {"%", Dimension::kDimensionless, 1e-2},
};

const UnitDef* FindUnit(std::string_view symbol) {
  for (const UnitDef& unit : kUnits) {
    if (unit.symbol == symbol) return &unit;
  }
  return nullptr;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string JoinUnits(Dimension dimension) {
  std::string out;
  for (std::string_view u : KnownUnits(dimension)) {
    if (!out.empty()) out += ", ";
    out += u;
  }
  return out;
}

// The unit a lift engineer most likely meant for a bare number of a dimension.
std::string_view UsualUnit(Dimension dimension) {
  switch (dimension) {
    case Dimension::kMass:
      return "t";
    case Dimension::kForce:
      return "kN";
    case Dimension::kMoment:
      return "kN*m";
    case Dimension::kAngle:
      return "deg";
    case Dimension::kAngularSpeed:
      return "deg/s";
    case Dimension::kAngularAcceleration:
      return "deg/s^2";
    case Dimension::kInertia:
      return "t*m^2";
    case Dimension::kStiffness:
      return "kN/m";
    case Dimension::kPower:
      return "kW";
    default:
      break;
  }
  for (const UnitDef& unit : kUnits) {
    if (unit.dimension == dimension) return unit.symbol;
  }
  return "";
}

}  // namespace

std::string_view DimensionNoun(Dimension dimension) {
  switch (dimension) {
    case Dimension::kDimensionless:
      return "a number";
    case Dimension::kLength:
      return "a length";
    case Dimension::kMass:
      return "a mass";
    case Dimension::kForce:
      return "a force";
    case Dimension::kMoment:
      return "a moment";
    case Dimension::kAngle:
      return "an angle";
    case Dimension::kTime:
      return "a time";
    case Dimension::kSpeed:
      return "a speed";
    case Dimension::kAngularSpeed:
      return "an angular speed";
    case Dimension::kAcceleration:
      return "an acceleration";
    case Dimension::kAngularAcceleration:
      return "an angular acceleration";
    case Dimension::kLinearDensity:
      return "a weight per metre";
    case Dimension::kInertia:
      return "a moment of inertia";
    case Dimension::kStiffness:
      return "a stiffness";
    case Dimension::kPower:
      return "a power";
  }
  return "a value";
}

std::string_view DimensionExample(Dimension dimension) {
  switch (dimension) {
    case Dimension::kDimensionless:
      return "0.5";
    case Dimension::kLength:
      return "12 m";
    case Dimension::kMass:
      return "75 t";
    case Dimension::kForce:
      return "500 kN";
    case Dimension::kMoment:
      return "2 MN*m";
    case Dimension::kAngle:
      return "45 deg";
    case Dimension::kTime:
      return "10 s";
    case Dimension::kSpeed:
      return "0.5 m/s";
    case Dimension::kAngularSpeed:
      return "1 deg/s";
    case Dimension::kAcceleration:
      return "9.81 m/s^2";
    case Dimension::kAngularAcceleration:
      return "0.5 deg/s^2";
    case Dimension::kLinearDensity:
      return "12 kg/m";
    case Dimension::kInertia:
      return "2000 t*m^2";
    case Dimension::kStiffness:
      return "50 kN/m";
    case Dimension::kPower:
      return "500 kW";
  }
  return "1";
}

double MagnitudeLimit(Dimension dimension) {
  switch (dimension) {
    case Dimension::kDimensionless:
      return 1e6;
    case Dimension::kLength:
      return 1e5;  // 100 km
    case Dimension::kMass:
      return 1e9;  // 1e6 t
    case Dimension::kForce:
      return 1e13;  // EA of the stiffest rope bundle is about 1e11 N
    case Dimension::kMoment:
      return 1e14;
    case Dimension::kAngle:
      return 200.0 * kPi;  // a hundred turns (a vessel turning on its motion series)
    case Dimension::kTime:
      return 1e6;  // about 11.6 days
    case Dimension::kSpeed:
      return 100.0;
    case Dimension::kAngularSpeed:
      return 10.0;  // about 95 rpm
    case Dimension::kAcceleration:
      return 1e3;
    case Dimension::kAngularAcceleration:
      return 1e2;
    case Dimension::kLinearDensity:
      return 1e5;  // 100 t/m
    case Dimension::kInertia:
      return 1e16;
    case Dimension::kStiffness:
      return 1e13;
    case Dimension::kPower:
      return 1e10;  // 10 GW
  }
  return 1e6;
}

std::string_view MagnitudeLimitText(Dimension dimension) {
  switch (dimension) {
    case Dimension::kDimensionless:
      return "1e6";
    case Dimension::kLength:
      return "100 km";
    case Dimension::kMass:
      return "1e6 t";
    case Dimension::kForce:
      return "1e13 N";
    case Dimension::kMoment:
      return "1e14 N*m";
    case Dimension::kAngle:
      return "36000 deg";
    case Dimension::kTime:
      return "1e6 s";
    case Dimension::kSpeed:
      return "100 m/s";
    case Dimension::kAngularSpeed:
      return "10 rad/s";
    case Dimension::kAcceleration:
      return "1000 m/s^2";
    case Dimension::kAngularAcceleration:
      return "100 rad/s^2";
    case Dimension::kLinearDensity:
      return "100 t/m";
    case Dimension::kInertia:
      return "1e16 kg*m^2";
    case Dimension::kStiffness:
      return "1e13 N/m";
    case Dimension::kPower:
      return "10 GW";
  }
  return "1e6";
}

std::vector<std::string_view> KnownUnits(Dimension dimension) {
  std::vector<std::string_view> out;
  for (const UnitDef& unit : kUnits) {
    if (unit.dimension == dimension) out.push_back(unit.symbol);
  }
  return out;
}

QuantityResult ParseQuantity(std::string_view text, Dimension dimension) {
  QuantityResult result;
  const std::string shown(Trim(text));
  auto expected = [&](std::string tail) {
    result.error = "expected " + std::string(DimensionNoun(dimension)) + " such as '" +
                   std::string(DimensionExample(dimension)) + "', got '" + shown + "'" + tail;
    return result;
  };
  if (shown.empty()) return expected("");

  // The number: strtod on a NUL-terminated copy, which also takes exponents.
  const char* begin = shown.c_str();
  char* end = nullptr;
  errno = 0;
  const double number = std::strtod(begin, &end);
  if (end == begin) return expected("");
  // strtod also accepts "nan", "inf" and hexadecimal floats; a scene file never means those.
  for (const char* c = begin; c != end; ++c) {
    if (*c == 'n' || *c == 'N' || *c == 'i' || *c == 'I' || *c == 'x' || *c == 'X') {
      return expected("");
    }
  }
  if (errno == ERANGE || !std::isfinite(number)) return expected(" (out of range)");

  const std::string_view unit = Trim(std::string_view(end));
  const auto within_limit = [&](double si) {
    if (std::abs(si) <= MagnitudeLimit(dimension)) {
      result.ok = true;
      result.value = si;
      return result;
    }
    result.error = "expected " + std::string(DimensionNoun(dimension)) + " within +/-" +
                   std::string(MagnitudeLimitText(dimension)) + ", got '" + shown + "'";
    return result;
  };
  // A dimensional value needs its unit: '90' for a slew would be 90 rad, '50' for a mass 50 kg.
  // Zero is zero in every unit, so a bare 0 stays (offsets such as [0, 0, 3 m]).
  if (unit.empty()) {
    if (dimension == Dimension::kDimensionless || number == 0.0) return within_limit(number);
    const std::string_view usual = UsualUnit(dimension);
    const std::string_view si = KnownUnits(dimension).front();
    std::string meant = "'" + shown + " " + std::string(usual) + "'";
    if (si != usual) meant += " or '" + shown + " " + std::string(si) + "'";
    result.error = "expected " + std::string(DimensionNoun(dimension)) + " with its unit, got '" +
                   shown + "' with none; did you mean " + meant + "?";
    return result;
  }
  const UnitDef* def = FindUnit(unit);
  if (def == nullptr) {
    std::string known = JoinUnits(dimension);
    result.error = "unknown unit '" + std::string(unit) + "' in '" + shown + "'; " +
                   std::string(DimensionNoun(dimension)) + " takes " +
                   (known.empty() ? std::string("no unit, only a plain number") : known);
    return result;
  }
  if (def->dimension != dimension) {
    std::string known = JoinUnits(dimension);
    return expected(" (" + std::string(DimensionNoun(def->dimension)) + "); units for " +
                    std::string(DimensionNoun(dimension)) + ": " +
                    (known.empty() ? std::string("none, give a plain number") : known));
  }
  const double si = number * def->to_si;
  if (!std::isfinite(si)) return expected(" (out of range)");
  return within_limit(si);
}

}  // namespace liftplan
