// Mathematical constants used across the library (one definition each).
#pragma once

namespace rice {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace rice
