#pragma once
// Exact unit conversions, one place for all (SI inside; rpm, degrees at the interfaces).
namespace gs {
constexpr double kPi = 3.14159265358979323846;  // = M_PI, without depending on _GNU_SOURCE
constexpr double kRadpsPerRpm = 2.0 * kPi / 60.0;
constexpr double kRpmPerRadps = 60.0 / (2.0 * kPi);
}  // namespace gs
