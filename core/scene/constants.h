// The SLF_ constants (spec sections 4.1 and 11.1): one table, used by the scene
// builder to read bare flag words and by the Tcl embedding to export globals.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace slv::scene {

struct Constant {
  std::string_view name;
  double value;
};

// Every SLF_ constant with a numeric value (SLF_NULL, a string, is not in the table).
std::span<const Constant> all_constants();

// Looks up "SLF_NAME" (or "$SLF_NAME").
std::optional<double> constant_value(std::string_view name);

inline constexpr double kInfinity = 1e30;          // SLF_INFINITY
inline constexpr double kInfiniteSharpness = 10.0; // sharpness >= 10 never decays
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace slv::scene
