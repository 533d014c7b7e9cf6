#pragma once
// Exact unit conversions used at the powertrain's rpm interfaces (SI inside).
namespace gs {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadpsPerRpm = 2.0 * kPi / 60.0;
constexpr double kRpmPerRadps = 60.0 / (2.0 * kPi);
}  // namespace gs
