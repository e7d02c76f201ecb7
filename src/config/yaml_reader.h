// The strict YAML reader every loader uses: an unknown key, a missing key, a duplicate key, a wrong type
// and an out-of-range value are all errors, each thrown once as autopath::InputError naming the file,
// the line and the key path (e.g. "scenarios/a.yaml:14: road.lane_width_m: must be > 0, got -1").
//
// Usage: read every key of a mapping with Get/GetOr/Child/..., then call Finish(), which refuses any key
// that was not read. This is the only place in autopath that includes yaml-cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "common/range.h"

namespace autopath::config {

class YamlMap {
 public:
  // Parses `path`; throws InputError when the file is missing, is not YAML, or is not a mapping.
  static YamlMap LoadFile(const std::string& path);
  // Parses `text` as if it came from `file_label` (for tests and embedded configs).
  static YamlMap LoadString(const std::string& text, const std::string& file_label);

  bool Has(const std::string& key) const;

  double GetDouble(const std::string& key, const Range& range = Range::Any());
  double GetDoubleOr(const std::string& key, double fallback, const Range& range = Range::Any());
  int GetInt(const std::string& key, const Range& range = Range::Any());
  int GetIntOr(const std::string& key, int fallback, const Range& range = Range::Any());
  std::uint64_t GetUint64(const std::string& key);
  std::uint64_t GetUint64Or(const std::string& key, std::uint64_t fallback);
  bool GetBool(const std::string& key);
  bool GetBoolOr(const std::string& key, bool fallback);
  std::string GetString(const std::string& key);
  std::string GetStringOr(const std::string& key, const std::string& fallback);

  // A string that must be one of `choices`' keys.
  template <typename E>
  E GetEnum(const std::string& key, const std::map<std::string, E>& choices) {
    const std::string s = GetString(key);
    const auto it = choices.find(s);
    if (it == choices.end()) FailValue(key, "must be one of " + ListKeys(choices) + ", got '" + s + "'");
    return it->second;
  }
  template <typename E>
  E GetEnumOr(const std::string& key, E fallback, const std::map<std::string, E>& choices) {
    return Has(key) ? GetEnum(key, choices) : fallback;
  }

  // A nested mapping (required / optional).
  YamlMap Child(const std::string& key);
  std::optional<YamlMap> OptionalChild(const std::string& key);

  // A sequence of mappings / of scalars.
  std::vector<YamlMap> ChildList(const std::string& key);
  std::vector<double> GetDoubleList(const std::string& key, const Range& range = Range::Any());
  std::vector<int> GetIntList(const std::string& key, const Range& range = Range::Any());
  std::vector<std::string> GetStringList(const std::string& key);
  // A list of [a, b] pairs of numbers (points, intervals).
  std::vector<std::array<double, 2>> GetPairList(const std::string& key, const Range& range = Range::Any());
  // One [lo, hi] pair with lo <= hi.
  std::array<double, 2> GetInterval(const std::string& key, const Range& range = Range::Any());
  template <typename E>
  std::vector<E> GetEnumList(const std::string& key, const std::map<std::string, E>& choices) {
    std::vector<E> out;
    const std::vector<std::string> names = GetStringList(key);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto it = choices.find(names[i]);
      if (it == choices.end()) {
        FailAt(ItemLine(key, i), KeyPath(key) + "[" + std::to_string(i) + "]",
               "must be one of " + ListKeys(choices) + ", got '" + names[i] + "'");
      }
      out.push_back(it->second);
    }
    return out;
  }

  // Refuses every key of this mapping that was not read. Call once all keys have been read.
  void Finish() const;

  // Throws InputError at this mapping's key / line. For cross-field rules a loader checks itself.
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  // Throws InputError at the key of the dotted key path `key_path` below this mapping (that key's line;
  // "weights.accel"), or at this mapping when there is no such key.
  [[noreturn]] void FailAtPath(const std::string& key_path, const std::string& message) const;
  // FailAtPath at the field a config's IsValid message names (common/invalid_config.h), for a config
  // whose fields are named as the file's keys; a field that is no key of the file (a value the loader
  // derived, not read) is reported at this mapping.
  [[noreturn]] void FailInvalid(const std::string& message) const;
  const std::string& file() const { return *file_; }
  const std::string& path() const { return path_; }  // key path of this mapping, "" at the root
  int line() const;

 private:
  YamlMap(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);

  YAML::Node Required(const std::string& key);
  YAML::Node Optional(const std::string& key);
  std::string KeyPath(const std::string& key) const;
  int LineOf(const YAML::Node& node) const;
  int ItemLine(const std::string& key, std::size_t index) const;
  [[noreturn]] void FailValue(const std::string& key, const std::string& message) const;
  [[noreturn]] void FailAt(int line, const std::string& key_path, const std::string& message) const;
  template <typename T>
  T Convert(const YAML::Node& value, const std::string& key, const char* what) const;
  double CheckRange(double v, const std::string& key, const Range& range) const;
  template <typename M>
  static std::string ListKeys(const M& m) {
    std::string s;
    for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + k;
    return "{" + s + "}";
  }

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  std::set<std::string> read_;
};

// Runs a config's own IsValid on what a loader read from `m`: IsValid holds the config's rules (one
// source for every range), and this adds the file, line and key path of the value that broke one.
template <typename C>
void CheckValid(const C& config, const YamlMap& m) {
  std::string error;
  if (!config.IsValid(&error)) m.FailInvalid(error);
}

}  // namespace autopath::config
