#pragma once
// Factors converting the units a rheometer file may use into SI (1/s, Pa, Pa·s).
#include <string>

namespace vesph::fitting {

enum class Dimension { rate, stress, viscosity, time };

// Factor f such that value_in_SI = f · value_in_unit; DataError for an unknown unit.
// An empty unit means SI.
double to_si(const std::string& unit, Dimension dimension, const std::string& what);

}  // namespace vesph::fitting
