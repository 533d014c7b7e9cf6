#pragma once
// Unit conversions at the hydraulic parameter interfaces (SI inside: Pa, m^3/s, m^3/rad, rad/s).
// Thesis formulas use bar, L/min, cc/rev and rpm; the factors below are exact.
#include "core/units.h"

namespace gs::hyd {

constexpr double kPaPerBar = 1e5;
constexpr double kM3psPerLpm = 1.0 / 60000.0;
constexpr double kLpmPerM3ps = 60000.0;
// Displacement per revolution [cc/rev] -> per radian [m^3/rad].
constexpr double ccToM3PerRad(double cc) { return cc * 1e-6 / (2.0 * kPi); }
constexpr double m3PerRadToCc(double d) { return d * 2.0 * kPi * 1e6; }
// Linear valve gain [L/min per bar] -> [m^3/s per Pa].
constexpr double lpmPerBarToSI(double g) { return g * kM3psPerLpm / kPaPerBar; }

}  // namespace gs::hyd
