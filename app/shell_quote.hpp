#pragma once
// A string as one word of a POSIX shell command line: in single quotes, each ' written '\''.
#include <string>

namespace vesph::cli {

[[nodiscard]] inline std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace vesph::cli
