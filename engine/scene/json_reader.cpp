#include "engine/scene/json_reader.hpp"

#include <cstdio>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace vesph {

JsonReader::JsonReader(const nlohmann::json& object, std::string path)
    : json_(object), path_(std::move(path)) {
  if (!json_.is_object()) throw SceneError(path_, "expected a JSON object");
}

bool JsonReader::has(const std::string& key) const { return json_.contains(key); }

std::string JsonReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

const nlohmann::json& JsonReader::lookup(const std::string& key) {
  if (!json_.contains(key)) throw SceneError(key_path(key), "required key is missing");
  consumed_.insert(key);
  return json_.at(key);
}

namespace {
// Every scene quantity is computed with in double precision, with products of several of
// them (c_s²ρ, η/h², …): a magnitude beyond 1e15 in the scene's own units overflows on the
// way (1e308 for a viscosity gave "about inf steps", then "unstable: velocity -nan" at step
// 1), and a scale (a positive quantity: dx, a viscosity, a time) below 1e-15 underflows; no
// physical scene needs either, rescaling the units does. Signed values (coordinates,
// velocities) may be as small as they like: 5.6e-17 for a computed 0 is fine.
constexpr double kLargest = 1e15, kSmallest = 1e-15;
void check_magnitude(const std::string& where, double x, bool scale = false) {
  if (!std::isfinite(x)) throw SceneError(where, "must be finite");
  const double m = std::abs(x);
  if (m > kLargest || (scale && m > 0.0 && m < kSmallest)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "%g is outside the range vesph computes in (1e-15 to 1e15 in magnitude, in the scene's units); "
                  "choose units in which it is nearer 1",
                  x);
    throw SceneError(where, text);
  }
}
}  // namespace

double JsonReader::number(const std::string& key) {
  const auto& v = lookup(key);
  if (!v.is_number()) throw SceneError(key_path(key), "expected a number, got " + v.dump());
  const double x = v.get<double>();
  check_magnitude(key_path(key), x);
  return x;
}

std::optional<double> JsonReader::optional_number(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return number(key);
}

double JsonReader::positive(const std::string& key) {
  const double x = number(key);
  if (!(x > 0.0)) throw SceneError(key_path(key), "must be positive, got " + std::to_string(x));
  check_magnitude(key_path(key), x, true);
  return x;
}

double JsonReader::non_negative(const std::string& key) {
  const double x = number(key);
  if (x < 0.0) throw SceneError(key_path(key), "must not be negative, got " + std::to_string(x));
  check_magnitude(key_path(key), x, true);
  return x;
}

std::optional<double> JsonReader::optional_positive(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return positive(key);
}

std::string JsonReader::string(const std::string& key) {
  const auto& v = lookup(key);
  if (!v.is_string()) throw SceneError(key_path(key), "expected a string, got " + v.dump());
  return v.get<std::string>();
}

std::optional<std::string> JsonReader::optional_string(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return string(key);
}

std::string JsonReader::choice(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& fallback) {
  if (!has(key)) return fallback;
  const std::string s = string(key);
  for (const auto& a : allowed)
    if (a == s) return s;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  throw SceneError(key_path(key), "unknown value \"" + s + "\"; expected one of " + list);
}

std::vector<double> JsonReader::numbers(const std::string& key, std::size_t count) {
  const auto& v = lookup(key);
  if (!v.is_array() || v.size() != count)
    throw SceneError(key_path(key),
                     "expected an array of " + std::to_string(count) + " numbers, got " + v.dump());
  std::vector<double> out;
  for (const auto& e : v) {
    if (!e.is_number()) throw SceneError(key_path(key), "expected numbers, got " + e.dump());
    check_magnitude(key_path(key), e.get<double>());
    out.push_back(e.get<double>());
  }
  return out;
}

std::vector<std::vector<double>> JsonReader::number_rows(const std::string& key, std::size_t row_length) {
  const auto& v = lookup(key);
  if (!v.is_array() || v.empty())
    throw SceneError(key_path(key), "expected a non-empty array of arrays, got " + v.dump());
  std::vector<std::vector<double>> rows;
  for (const auto& row : v) {
    if (!row.is_array() || row.size() != row_length)
      throw SceneError(key_path(key), "every entry must be an array of " + std::to_string(row_length) +
                                          " numbers, got " + row.dump());
    std::vector<double>& out = rows.emplace_back();
    for (const auto& e : row) {
      if (!e.is_number()) throw SceneError(key_path(key), "expected finite numbers, got " + e.dump());
      check_magnitude(key_path(key), e.get<double>());
      out.push_back(e.get<double>());
    }
  }
  return rows;
}

bool JsonReader::boolean(const std::string& key) {
  const auto& v = lookup(key);
  if (!v.is_boolean()) throw SceneError(key_path(key), "expected true or false, got " + v.dump());
  return v.get<bool>();
}

std::uint64_t JsonReader::unsigned_integer(const std::string& key) {
  const auto& v = lookup(key);
  if (!v.is_number_integer() || (v.is_number_integer() && v.get<std::int64_t>() < 0 && !v.is_number_unsigned()))
    throw SceneError(key_path(key), "expected a non-negative integer, got " + v.dump());
  return v.get<std::uint64_t>();
}

JsonReader JsonReader::object(const std::string& key) {
  const auto& v = lookup(key);
  if (!v.is_object()) throw SceneError(key_path(key), "expected an object, got " + v.dump());
  return JsonReader(v, key_path(key));
}

std::optional<JsonReader> JsonReader::optional_object(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return object(key);
}

void JsonReader::finish() const {
  for (auto it = json_.begin(); it != json_.end(); ++it)
    if (!consumed_.count(it.key())) throw SceneError(key_path(it.key()), "unknown key");
}

nlohmann::json parse_json_strictly(const std::string& text, const std::string& source) {
  // Per open object: its keys so far and the one being read, for duplicates and the path.
  struct Frame {
    std::set<std::string> keys;
    std::string key;
  };
  std::vector<Frame> frames;
  auto path = [&](const std::string& last) {
    std::string p;
    for (const Frame& f : frames)
      if (&f != &frames.back() && !f.key.empty()) p += f.key + ".";
    return p + last;
  };
  const nlohmann::json::parser_callback_t check = [&](int depth, nlohmann::json::parse_event_t event,
                                                      nlohmann::json& parsed) {
    using event_t = nlohmann::json::parse_event_t;
    if ((event == event_t::object_start || event == event_t::array_start) && depth >= kMaxJsonDepth)
      throw SceneError("", source + " nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    if (event == event_t::object_start) frames.emplace_back();
    if (event == event_t::object_end && !frames.empty()) frames.pop_back();
    if (event == event_t::key && !frames.empty()) {
      const std::string key = parsed.get<std::string>();
      if (!frames.back().keys.insert(key).second)
        throw SceneError(path(key), "appears twice in " + source + " (a JSON object's keys must be unique)");
      frames.back().key = key;
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, check);
  } catch (const nlohmann::json::parse_error& e) {
    throw SceneError("", source + " is not valid JSON: " + e.what());
  }
}

nlohmann::json read_json_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw SceneError("", "cannot open file '" + file + "'");
  std::stringstream text;
  text << in.rdbuf();
  return parse_json_strictly(text.str(), "'" + file + "'");
}

}  // namespace vesph
