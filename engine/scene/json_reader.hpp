#pragma once
// Strict reading of a JSON object: every key must be consumed, every value has
// the right type and range, and each error names the dotted path of the key.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/scene/scene_error.hpp"

namespace vesph {

class JsonReader {
 public:
  JsonReader(const nlohmann::json& object, std::string path);

  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] std::string key_path(const std::string& key) const;

  double number(const std::string& key);
  std::optional<double> optional_number(const std::string& key);
  double positive(const std::string& key);
  double non_negative(const std::string& key);
  std::optional<double> optional_positive(const std::string& key);
  std::string string(const std::string& key);
  std::optional<std::string> optional_string(const std::string& key);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback);
  std::vector<double> numbers(const std::string& key, std::size_t count);
  // An array of arrays, each of `row_length` numbers ([[x, y, z], ...]).
  std::vector<std::vector<double>> number_rows(const std::string& key, std::size_t row_length);
  bool boolean(const std::string& key);
  std::uint64_t unsigned_integer(const std::string& key);
  JsonReader object(const std::string& key);
  std::optional<JsonReader> optional_object(const std::string& key);

  // Throws for any key present in the object that nobody asked for.
  void finish() const;

 private:
  const nlohmann::json& lookup(const std::string& key);

  const nlohmann::json& json_;
  std::string path_;
  std::set<std::string> consumed_;
};

// Scene, study and results files nest no deeper than this: far beyond any real file, and
// well inside what the recursive parts of the JSON library (dump, for error messages) survive.
inline constexpr int kMaxJsonDepth = 64;

// Parses a user's JSON text strictly: a duplicate key (the library would keep the last one)
// and nesting deeper than kMaxJsonDepth are SceneErrors naming the key or `source`.
nlohmann::json parse_json_strictly(const std::string& text, const std::string& source);

nlohmann::json read_json_file(const std::string& file);

}  // namespace vesph
