#pragma once

#include <cmath>

namespace psoloc {

constexpr double kPi = 3.14159265358979323846;

constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
inline double normalize_angle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * kPi);  // in [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// Smallest signed difference a - b, in (-pi, pi].
inline double angle_diff(double a_rad, double b_rad) { return normalize_angle(a_rad - b_rad); }

}  // namespace psoloc
