#pragma once
// Option checks whose messages say what is wrong in words (CLI11's own ranges print
// "not in range 0 to 1.797…e308").
#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace vesph::cli {

inline CLI::Validator number_check(bool allow_zero) {
  return CLI::Validator(
      [allow_zero](std::string& text) -> std::string {
        std::size_t used = 0;
        double x = 0.0;
        try {
          x = std::stod(text, &used);
        } catch (const std::exception&) {
          return "expected a number, got '" + text + "'";
        }
        if (used != text.size() || !std::isfinite(x)) return "expected a finite number, got '" + text + "'";
        if (allow_zero ? x < 0.0 : !(x > 0.0))
          return std::string(allow_zero ? "must not be negative" : "must be positive") + ", got " + text;
        return "";
      },
      allow_zero ? "NON-NEGATIVE" : "POSITIVE");
}
inline const CLI::Validator kPositive = number_check(false);
inline const CLI::Validator kNonNegative = number_check(true);

}  // namespace vesph::cli
