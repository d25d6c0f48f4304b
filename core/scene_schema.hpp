#pragma once
// Typed scene configuration. Every key a scene file may hold is declared once, with its type, unit,
// default (or "required"/"optional"), allowed range and a one-line meaning; the declarations document
// the format (`wallforce keys`) and check every file: unknown keys, wrong types and out-of-range
// values are errors that name the file, the key and what is allowed. Command-line overrides
// (`--set key=value`) go through the same checks. Units are SI; angles are degrees in files.
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace wallforce {

enum class KeyType { real, integer, text, boolean, real_list };

/// Interval of allowed values for a numeric key (or for every element of a list).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range at_least(double a) { return {a, std::numeric_limits<double>::infinity(), false, false}; }
  static Range open(double a, double b) { return {a, b, true, true}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range left_open(double a, double b) { return {a, b, true, false}; }
  bool contains(double x) const;
  std::string describe() const;  // "(0, 90]"
};

/// One scene value: a number, integer, text, flag or list of numbers.
using SceneValue = std::variant<double, long long, std::string, bool, std::vector<double>>;

enum class Presence { required, defaulted, optional };

struct KeySpec {
  std::string path;  // "table.key"
  KeyType type = KeyType::real;
  std::string unit;  // "m", "deg", "kg/m^3", "1" for dimensionless, "" for text
  std::string doc;
  Presence presence = Presence::defaulted;
  SceneValue default_value = 0.0;
  Range range;
  std::vector<std::string> choices;  // allowed texts; empty = any text
};

class SceneSchema {
 public:
  SceneSchema& real(std::string path, std::string unit, std::optional<double> default_value, Range range,
                    std::string doc);
  SceneSchema& optional_real(std::string path, std::string unit, Range range, std::string doc);
  SceneSchema& integer(std::string path, std::optional<long long> default_value, Range range, std::string doc);
  SceneSchema& text(std::string path, std::optional<std::string> default_value, std::vector<std::string> choices,
                    std::string doc);
  SceneSchema& optional_text(std::string path, std::string doc);
  SceneSchema& boolean(std::string path, bool default_value, std::string doc);
  SceneSchema& optional_real_list(std::string path, std::string unit, Range range, std::string doc);
  /// Any key, as a parameter table declares it (core/parameter_table.hpp); a key declared twice is a
  /// programming error (std::logic_error).
  SceneSchema& declare(KeySpec spec);

  const KeySpec* find(const std::string& path) const;
  const std::vector<KeySpec>& keys() const { return keys_; }
  /// Markdown reference of every key: path, unit, default, range, meaning.
  std::string reference_markdown() const;

 private:
  SceneSchema& add(KeySpec spec);
  std::vector<KeySpec> keys_;
};

/// A scene resolved against its schema: values from the file, overrides, then defaults.
class Scene {
 public:
  /// Reads `file` (none: an empty scene made of defaults and overrides) and applies `overrides`
  /// ("table.key=value", value in TOML syntax, bare words taken as text).
  static Scene load(const SceneSchema& schema, const std::optional<std::filesystem::path>& file,
                    const std::vector<std::string>& overrides);

  bool has(const std::string& path) const;          // given, overridden or defaulted
  std::optional<SceneValue> value_of(const std::string& path) const;  // any type; none if no value
  bool given(const std::string& path) const;        // given in the file or on the command line
  double real(const std::string& path) const;
  long long integer(const std::string& path) const;
  const std::string& text(const std::string& path) const;
  bool boolean(const std::string& path) const;
  const std::vector<double>& real_list(const std::string& path) const;
  std::optional<double> optional_real(const std::string& path) const;

  /// Where this scene came from, for messages ("examples/x.toml" or "command line").
  const std::string& source() const { return source_; }
  const std::filesystem::path& folder() const { return folder_; }
  /// The resolved scene as TOML: every declared key that has a value, in schema order.
  std::string resolved_toml() const;
  /// Throws InputError "<source>: key '<path>': <message>".
  [[noreturn]] void fail(const std::string& path, const std::string& message) const;

 private:
  const SceneValue& value(const std::string& path, KeyType type) const;
  const SceneSchema* schema_ = nullptr;
  std::map<std::string, SceneValue> values_;
  std::map<std::string, bool> given_;
  std::string source_;
  std::filesystem::path folder_;
};

/// The values that a resolved scene text (Scene::resolved_toml, as stored in every output's provenance)
/// gives the keys `schema` declares, typed as declared; keys the schema no longer declares, or whose
/// value no longer converts, are left out. InputError naming `source` if the text is not TOML.
std::map<std::string, SceneValue> scene_values_in(const SceneSchema& schema, const std::string& toml_text,
                                                  const std::string& source);

/// Format of a value as it would stand in a TOML file.
std::string format_scene_value(const SceneValue& value);

}  // namespace wallforce
