#include "fitting/data/units.hpp"

#include <map>

#include "fitting/data/csv_table.hpp"

namespace vesph::fitting {

double to_si(const std::string& unit, Dimension dimension, const std::string& what) {
  static const std::map<std::string, double> rate = {{"", 1.0}, {"1/s", 1.0}, {"s^-1", 1.0}, {"Hz", 1.0},
                                                     {"1/min", 1.0 / 60.0}};
  static const std::map<std::string, double> stress = {{"", 1.0}, {"Pa", 1.0}, {"mPa", 1e-3}, {"kPa", 1e3},
                                                       {"dyn/cm2", 0.1}, {"dyn/cm^2", 0.1}};
  static const std::map<std::string, double> viscosity = {{"", 1.0},      {"Pa.s", 1.0}, {"Pa s", 1.0},
                                                          {"Pa·s", 1.0},  {"mPa.s", 1e-3}, {"mPa s", 1e-3},
                                                          {"mPa·s", 1e-3}, {"cP", 1e-3},  {"P", 0.1}};
  static const std::map<std::string, double> time = {{"", 1.0}, {"s", 1.0}, {"ms", 1e-3}, {"min", 60.0}};
  const auto& table = dimension == Dimension::rate     ? rate
                      : dimension == Dimension::stress ? stress
                      : dimension == Dimension::time   ? time
                                                       : viscosity;
  const auto it = table.find(unit);
  if (it == table.end()) {
    std::string list;
    for (const auto& [name, f] : table)
      if (!name.empty()) list += (list.empty() ? "" : ", ") + name;
    throw DataError(what + ": unknown unit '" + unit + "' (known: " + list + ")");
  }
  return it->second;
}

}  // namespace vesph::fitting
