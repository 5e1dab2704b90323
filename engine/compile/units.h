// Quantities at the scene-file boundary: "150 t", "45 deg", "0.5 m/s". A dimensional value needs
// its unit (a plain number only for a dimensionless value, or zero).
// Everything inside liftplan is SI (m, kg, s, N, rad); units exist only here and in reports.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace liftplan {

// The physical dimension a scene value must have.
enum class Dimension {
  kDimensionless,
  kLength,               // m
  kMass,                 // kg
  kForce,                // N
  kMoment,               // N*m
  kAngle,                // rad
  kTime,                 // s
  kSpeed,                // m/s
  kAngularSpeed,         // rad/s
  kAcceleration,         // m/s^2
  kAngularAcceleration,  // rad/s^2
  kLinearDensity,        // kg/m
  kInertia,              // kg*m^2
  kStiffness,            // N/m
  kPower,                // W
};

// A word for messages: "a length", "a mass".
std::string_view DimensionNoun(Dimension dimension);
// An example value for messages: "12 m", "75 t".
std::string_view DimensionExample(Dimension dimension);
// The units the scene file accepts for a dimension, in the order the reference lists them.
std::vector<std::string_view> KnownUnits(Dimension dimension);

struct QuantityResult {
  bool ok = false;
  double value = 0.0;  // the value in SI units when ok
  std::string error;   // "expected a mass such as '75 t', got '5 m' (a length)" when not ok
};

// The largest magnitude a value of a dimension may have, SI (MagnitudeLimit) and for people
// (MagnitudeLimitText, "100 km"). Each is far beyond any lift (a coordinate within 100 km, a
// mass up to 1e6 t, EA up to 1e13 N); they keep absurd values such as 1e308 m, whose squares
// overflow, out of the solvers.
double MagnitudeLimit(Dimension dimension);
std::string_view MagnitudeLimitText(Dimension dimension);

// Parses "150 t", "150t", "-3.5e2 kN*m", and a plain number only for kDimensionless or zero
// ("0"). Rejects a dimensional number without its unit ("did you mean '90 deg'?"), NaN,
// infinities, unknown units, units of another dimension and values beyond MagnitudeLimit. The
// message does not include a location: the caller adds it.
QuantityResult ParseQuantity(std::string_view text, Dimension dimension);

}  // namespace liftplan
