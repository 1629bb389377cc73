#pragma once
// A file that could not be written (a full disk, a quota, a missing permission): names the
// file and the system's reason. Distinct from a failed run, so that a study stops starting
// runs instead of failing every remaining one, and keeps what finished.
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace vesph {

class WriteError : public std::runtime_error {
 public:
  // error_number: the errno of the failure (0 when the system gave none).
  WriteError(const std::string& path, int error_number, const std::string& what = "")
      : std::runtime_error("cannot write '" + path + "'" + (what.empty() ? "" : " (" + what + ")") +
                           (error_number ? std::string(": ") + std::strerror(error_number) : std::string())),
        path_(path), detail_(what), error_number_(error_number) {}
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& detail() const { return detail_; }
  [[nodiscard]] int error_number() const { return error_number_; }

 private:
  std::string path_, detail_;
  int error_number_;
};

}  // namespace vesph
