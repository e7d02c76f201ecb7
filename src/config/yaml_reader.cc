#include "config/yaml_reader.h"

#include <cmath>
#include <sstream>

#include "common/invalid_config.h"
#include "common/text_file.h"

namespace autopath::config {
namespace {

std::string FormatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The node at the dotted key path `path` below `node` ("weights.accel"), if there is one. (Recursive,
// since assigning a YAML::Node assigns the node it refers to.)
std::optional<YAML::Node> Find(const YAML::Node& node, const std::string& path) {
  const std::size_t dot = path.find('.');
  if (!node.IsMap()) return std::nullopt;
  const YAML::Node child = node[path.substr(0, dot)];
  if (!child) return std::nullopt;
  if (dot == std::string::npos) return child;
  return Find(child, path.substr(dot + 1));
}

}  // namespace

YamlMap YamlMap::LoadFile(const std::string& path) { return LoadString(ReadTextFile(path), path); }

YamlMap YamlMap::LoadString(const std::string& text, const std::string& file_label) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file_label, e.mark.is_null() ? 0 : e.mark.line + 1, "", "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(file_label, 1, "", "the document must be a mapping of keys to values");
  return YamlMap(root, std::make_shared<const std::string>(file_label), "");
}

YamlMap::YamlMap(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  // yaml-cpp keeps the last of duplicate keys without a word: refuse them here.
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) FailAt(LineOf(kv.first), path_, "keys must be plain strings");
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) FailAt(LineOf(kv.first), KeyPath(key), "duplicate key");
  }
}

int YamlMap::LineOf(const YAML::Node& node) const {
  const YAML::Mark m = node.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

int YamlMap::line() const { return LineOf(node_); }

std::string YamlMap::KeyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void YamlMap::FailAt(int line, const std::string& key_path, const std::string& message) const {
  throw InputError(*file_, line, key_path, message);
}

void YamlMap::Fail(const std::string& key, const std::string& message) const {
  const YAML::Node& c = node_;
  const YAML::Node value = c[key];
  FailAt(value ? LineOf(value) : line(), KeyPath(key), message);
}

void YamlMap::FailAtPath(const std::string& key_path, const std::string& message) const {
  const std::optional<YAML::Node> value = key_path.empty() ? std::nullopt : Find(node_, key_path);
  if (value) FailAt(LineOf(*value), KeyPath(key_path), message);
  FailAt(line(), path_, message);
}

void YamlMap::FailInvalid(const std::string& message) const { FailAtPath(InvalidField(message), message); }

void YamlMap::FailValue(const std::string& key, const std::string& message) const { Fail(key, message); }

bool YamlMap::Has(const std::string& key) const {
  const YAML::Node& c = node_;
  return static_cast<bool>(c[key]);
}

YAML::Node YamlMap::Required(const std::string& key) {
  const YAML::Node& c = node_;
  YAML::Node value = c[key];
  if (!value) FailAt(line(), KeyPath(key), "missing required key");
  read_.insert(key);
  return value;
}

YAML::Node YamlMap::Optional(const std::string& key) {
  const YAML::Node& c = node_;
  YAML::Node value = c[key];
  if (value) read_.insert(key);
  return value;
}

template <typename T>
T YamlMap::Convert(const YAML::Node& value, const std::string& key, const char* what) const {
  if (!value.IsScalar()) FailAt(LineOf(value), KeyPath(key), std::string("expected ") + what);
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    FailAt(LineOf(value), KeyPath(key), std::string("expected ") + what + ", got '" + value.Scalar() + "'");
  }
}

double YamlMap::CheckRange(double v, const std::string& key, const Range& range) const {
  if (!std::isfinite(v) || !range.Contains(v)) {
    Fail(key, "must be " + range.Describe() + ", got " + FormatNumber(v));
  }
  return v;
}

double YamlMap::GetDouble(const std::string& key, const Range& range) {
  return CheckRange(Convert<double>(Required(key), key, "a number"), key, range);
}

double YamlMap::GetDoubleOr(const std::string& key, double fallback, const Range& range) {
  return Has(key) ? GetDouble(key, range) : fallback;
}

int YamlMap::GetInt(const std::string& key, const Range& range) {
  const int v = Convert<int>(Required(key), key, "an integer");
  CheckRange(v, key, range);
  return v;
}

int YamlMap::GetIntOr(const std::string& key, int fallback, const Range& range) {
  return Has(key) ? GetInt(key, range) : fallback;
}

std::uint64_t YamlMap::GetUint64(const std::string& key) {
  const YAML::Node value = Required(key);
  if (value.IsScalar() && !value.Scalar().empty() && value.Scalar()[0] == '-') {
    FailAt(LineOf(value), KeyPath(key), "expected a non-negative integer, got '" + value.Scalar() + "'");
  }
  return Convert<std::uint64_t>(value, key, "a non-negative integer");
}

std::uint64_t YamlMap::GetUint64Or(const std::string& key, std::uint64_t fallback) {
  return Has(key) ? GetUint64(key) : fallback;
}

bool YamlMap::GetBool(const std::string& key) { return Convert<bool>(Required(key), key, "true or false"); }

bool YamlMap::GetBoolOr(const std::string& key, bool fallback) { return Has(key) ? GetBool(key) : fallback; }

std::string YamlMap::GetString(const std::string& key) {
  return Convert<std::string>(Required(key), key, "a string");
}

std::string YamlMap::GetStringOr(const std::string& key, const std::string& fallback) {
  return Has(key) ? GetString(key) : fallback;
}

YamlMap YamlMap::Child(const std::string& key) {
  const YAML::Node value = Required(key);
  if (!value.IsMap()) FailAt(LineOf(value), KeyPath(key), "expected a mapping of keys to values");
  return YamlMap(value, file_, KeyPath(key));
}

std::optional<YamlMap> YamlMap::OptionalChild(const std::string& key) {
  if (!Has(key)) return std::nullopt;
  return Child(key);
}

std::vector<YamlMap> YamlMap::ChildList(const std::string& key) {
  const YAML::Node value = Required(key);
  if (!value.IsSequence()) FailAt(LineOf(value), KeyPath(key), "expected a list");
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string item_path = KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!value[i].IsMap()) FailAt(LineOf(value[i]), item_path, "expected a mapping of keys to values");
    out.push_back(YamlMap(value[i], file_, item_path));
  }
  return out;
}

int YamlMap::ItemLine(const std::string& key, std::size_t index) const {
  const YAML::Node& c = node_;
  return LineOf(c[key][index]);
}

std::vector<double> YamlMap::GetDoubleList(const std::string& key, const Range& range) {
  const YAML::Node value = Required(key);
  if (!value.IsSequence()) FailAt(LineOf(value), KeyPath(key), "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    const double v = Convert<double>(value[i], item, "a number");
    if (!std::isfinite(v) || !range.Contains(v)) {
      FailAt(LineOf(value[i]), KeyPath(item), "must be " + range.Describe() + ", got " + FormatNumber(v));
    }
    out.push_back(v);
  }
  return out;
}

std::vector<int> YamlMap::GetIntList(const std::string& key, const Range& range) {
  const YAML::Node value = Required(key);
  if (!value.IsSequence()) FailAt(LineOf(value), KeyPath(key), "expected a list of integers");
  std::vector<int> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    const int v = Convert<int>(value[i], item, "an integer");
    if (!range.Contains(v)) {
      FailAt(LineOf(value[i]), KeyPath(item), "must be " + range.Describe() + ", got " + std::to_string(v));
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> YamlMap::GetStringList(const std::string& key) {
  const YAML::Node value = Required(key);
  if (!value.IsSequence()) FailAt(LineOf(value), KeyPath(key), "expected a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(Convert<std::string>(value[i], key + "[" + std::to_string(i) + "]", "a string"));
  }
  return out;
}

std::vector<std::array<double, 2>> YamlMap::GetPairList(const std::string& key, const Range& range) {
  const YAML::Node value = Required(key);
  if (!value.IsSequence()) FailAt(LineOf(value), KeyPath(key), "expected a list of [a, b] pairs of numbers");
  std::vector<std::array<double, 2>> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!value[i].IsSequence() || value[i].size() != 2) FailAt(LineOf(value[i]), KeyPath(item), "expected a pair [a, b] of numbers");
    std::array<double, 2> pair{};
    for (std::size_t k = 0; k < 2; ++k) {
      const double v = Convert<double>(value[i][k], item, "a number");
      if (!std::isfinite(v) || !range.Contains(v)) {
        FailAt(LineOf(value[i][k]), KeyPath(item), "must be " + range.Describe() + ", got " + FormatNumber(v));
      }
      pair[k] = v;
    }
    out.push_back(pair);
  }
  return out;
}

std::array<double, 2> YamlMap::GetInterval(const std::string& key, const Range& range) {
  const std::vector<double> v = GetDoubleList(key, range);
  if (v.size() != 2) Fail(key, "expected an interval [lo, hi], got " + std::to_string(v.size()) + " numbers");
  if (v[0] > v[1]) Fail(key, "expected lo <= hi, got [" + FormatNumber(v[0]) + ", " + FormatNumber(v[1]) + "]");
  return {v[0], v[1]};
}

void YamlMap::Finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!read_.count(key)) FailAt(LineOf(kv.first), KeyPath(key), "unknown key");
  }
}

}  // namespace autopath::config
