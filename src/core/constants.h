#pragma once
/// Physical and numerical constants, SI units.
#include <numbers>

namespace tumbledock {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;
inline constexpr double kEarthMu = 3.986004418e14;       ///< [m^3/s^2] WGS-84 / EGM-96 GM
inline constexpr double kEarthRadius = 6378137.0;        ///< [m] equatorial radius

}  // namespace tumbledock
