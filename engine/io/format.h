// Numbers for people: the units an engineer reads (t, deg, kN, m) with sensible precision.
// The inverse of the scene file's unit parser; used by every text table, report and label.
#pragma once

#include <string>

namespace liftplan {

std::string FormatFixed(double value, int decimals);
std::string FormatMass(double kg);                 // "160 t", "5.25 t", "750 kg"
std::string FormatLength(double m);                // "20.00 m"
std::string FormatAngle(double rad);               // "45.0 deg"
std::string FormatForce(double n);                 // "1.57 MN", "49.0 kN", "120 N"
std::string FormatMoment(double nm);               // "23.4 MN*m"
std::string FormatSpeed(double m_per_s);           // "0.50 m/s"
std::string FormatAngularSpeed(double rad_per_s);  // "1.00 deg/s"

}  // namespace liftplan
