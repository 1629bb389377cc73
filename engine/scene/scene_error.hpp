#pragma once
#include <stdexcept>
#include <string>

namespace vesph {

// A scene or study file that cannot be accepted; `key` is the dotted path of
// the offending entry ("fluid.polymer.viscosity"), empty for whole-file errors.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string key, const std::string& message)
      : std::runtime_error(key.empty() ? message : "'" + key + "': " + message),
        key_(std::move(key)) {}
  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace vesph
