// Numbers every layer uses, defined once. Header only, no dependencies (target liftplan_base).
#pragma once

namespace liftplan {

// pi to double precision (C++17 has no std::numbers::pi). Degrees convert as kPi / 180.0.
inline constexpr double kPi = 3.14159265358979323846;

// Standard gravity, m/s^2 (the waves' dispersion relation and hydrostatics).
inline constexpr double kStandardGravity = 9.80665;

}  // namespace liftplan
