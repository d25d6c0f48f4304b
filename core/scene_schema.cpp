#include "core/scene_schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <toml.hpp>

#include "core/error.hpp"

namespace wallforce {
namespace {

std::string number_text(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string type_name(KeyType type) {
  switch (type) {
    case KeyType::real: return "number";
    case KeyType::integer: return "integer";
    case KeyType::text: return "text";
    case KeyType::boolean: return "true/false";
    case KeyType::real_list: return "list of numbers";
  }
  return "value";
}

// Flattens nested TOML tables into "a.b.c" leaves; arrays are leaves.
void flatten(const toml::value& table, const std::string& prefix, std::map<std::string, toml::value>& out) {
  for (const auto& [key, value] : table.as_table()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (value.is_table())
      flatten(value, path, out);
    else
      out[path] = value;
  }
}

std::optional<SceneValue> convert(const toml::value& v, KeyType type) {
  switch (type) {
    case KeyType::real:
      if (v.is_floating()) return SceneValue(v.as_floating());
      if (v.is_integer()) return SceneValue(static_cast<double>(v.as_integer()));
      return std::nullopt;
    case KeyType::integer:
      if (v.is_integer()) return SceneValue(static_cast<long long>(v.as_integer()));
      return std::nullopt;
    case KeyType::text:
      if (v.is_string()) return SceneValue(v.as_string().str);
      return std::nullopt;
    case KeyType::boolean:
      if (v.is_boolean()) return SceneValue(v.as_boolean());
      return std::nullopt;
    case KeyType::real_list: {
      if (!v.is_array()) return std::nullopt;
      std::vector<double> list;
      for (const auto& e : v.as_array()) {
        if (e.is_floating())
          list.push_back(e.as_floating());
        else if (e.is_integer())
          list.push_back(static_cast<double>(e.as_integer()));
        else
          return std::nullopt;
      }
      return SceneValue(std::move(list));
    }
  }
  return std::nullopt;
}

toml::value parse_override_value(const std::string& text) {
  std::istringstream in("v = " + text);
  try {
    const toml::value doc = toml::parse(in, "--set");
    return doc.as_table().at("v");
  } catch (const std::exception&) {
    return toml::value(text);  // a bare word: text
  }
}

std::string keys_of_table(const SceneSchema& schema, const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string table = dot == std::string::npos ? std::string() : path.substr(0, dot + 1);
  std::vector<std::string> names;
  for (const auto& k : schema.keys())
    if (!table.empty() && k.path.rfind(table, 0) == 0) names.push_back(k.path.substr(table.size()));
  if (names.empty()) {
    std::vector<std::string> tables;
    for (const auto& k : schema.keys()) {
      const std::string t = k.path.substr(0, k.path.find('.'));
      if (std::find(tables.begin(), tables.end(), t) == tables.end()) tables.push_back(t);
    }
    return "known tables: " + fmt::format("{}", fmt::join(tables, ", "));
  }
  return "keys of [" + table.substr(0, table.size() - 1) + "]: " + fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace

bool Range::contains(double x) const {
  if (std::isnan(x)) return false;
  const bool above = min_open ? x > min : x >= min;
  const bool below = max_open ? x < max : x <= max;
  return above && below;
}

std::string Range::describe() const {
  const bool no_min = std::isinf(min);
  const bool no_max = std::isinf(max);
  if (no_min && no_max) return "any finite number";
  if (no_max) return (min_open ? "> " : ">= ") + number_text(min);
  if (no_min) return (max_open ? "< " : "<= ") + number_text(max);
  return std::string(min_open ? "(" : "[") + number_text(min) + ", " + number_text(max) + (max_open ? ")" : "]");
}

std::string format_scene_value(const SceneValue& value) {
  struct Visitor {
    std::string operator()(double x) const { return number_text(x); }
    std::string operator()(long long x) const { return std::to_string(x); }
    std::string operator()(const std::string& s) const { return toml::format(toml::value(s)); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::vector<double>& list) const {
      std::string s = "[";
      for (std::size_t i = 0; i < list.size(); ++i) s += (i ? ", " : "") + number_text(list[i]);
      return s + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

SceneSchema& SceneSchema::add(KeySpec spec) {
  if (find(spec.path)) throw std::logic_error("scene key declared twice: " + spec.path);
  keys_.push_back(std::move(spec));
  return *this;
}

SceneSchema& SceneSchema::declare(KeySpec spec) { return add(std::move(spec)); }

SceneSchema& SceneSchema::real(std::string path, std::string unit, std::optional<double> default_value,
                               Range range, std::string doc) {
  return add({std::move(path), KeyType::real, std::move(unit), std::move(doc),
              default_value ? Presence::defaulted : Presence::required, default_value.value_or(0.0), range, {}});
}

SceneSchema& SceneSchema::optional_real(std::string path, std::string unit, Range range, std::string doc) {
  return add({std::move(path), KeyType::real, std::move(unit), std::move(doc), Presence::optional, 0.0, range, {}});
}

SceneSchema& SceneSchema::integer(std::string path, std::optional<long long> default_value, Range range,
                                  std::string doc) {
  return add({std::move(path), KeyType::integer, "1", std::move(doc),
              default_value ? Presence::defaulted : Presence::required, default_value.value_or(0), range, {}});
}

SceneSchema& SceneSchema::text(std::string path, std::optional<std::string> default_value,
                               std::vector<std::string> choices, std::string doc) {
  return add({std::move(path), KeyType::text, "", std::move(doc),
              default_value ? Presence::defaulted : Presence::required, default_value.value_or(""), Range::any(),
              std::move(choices)});
}

SceneSchema& SceneSchema::optional_text(std::string path, std::string doc) {
  return add({std::move(path), KeyType::text, "", std::move(doc), Presence::optional, std::string(), Range::any(), {}});
}

SceneSchema& SceneSchema::boolean(std::string path, bool default_value, std::string doc) {
  return add({std::move(path), KeyType::boolean, "", std::move(doc), Presence::defaulted, default_value,
              Range::any(), {}});
}

SceneSchema& SceneSchema::optional_real_list(std::string path, std::string unit, Range range, std::string doc) {
  return add({std::move(path), KeyType::real_list, std::move(unit), std::move(doc), Presence::optional,
              std::vector<double>{}, range, {}});
}

const KeySpec* SceneSchema::find(const std::string& path) const {
  for (const auto& k : keys_)
    if (k.path == path) return &k;
  return nullptr;
}

std::string SceneSchema::reference_markdown() const {
  std::string out = "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : keys_) {
    std::string def = k.presence == Presence::required   ? "required"
                      : k.presence == Presence::optional ? "optional"
                                                         : format_scene_value(k.default_value);
    std::string allowed;
    if (!k.choices.empty())
      allowed = fmt::format("{}", fmt::join(k.choices, " \\| "));
    else if (k.type == KeyType::real || k.type == KeyType::integer || k.type == KeyType::real_list)
      allowed = k.range.describe();
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.path, type_name(k.type), k.unit, def, allowed, k.doc);
  }
  return out;
}

Scene Scene::load(const SceneSchema& schema, const std::optional<std::filesystem::path>& file,
                  const std::vector<std::string>& overrides) {
  Scene scene;
  scene.schema_ = &schema;
  std::map<std::string, toml::value> raw;
  std::map<std::string, std::string> origin;  // where each raw value came from, for messages
  if (file) {
    scene.source_ = file->string();
    scene.folder_ = file->parent_path();
    if (!std::filesystem::exists(*file)) throw InputError("scene file '" + file->string() + "' does not exist");
    if (!std::filesystem::is_regular_file(*file))
      throw InputError("scene file '" + file->string() + "' is not a file (a folder?): give a .toml scene");
    toml::value doc;
    try {
      doc = toml::parse(file->string());
    } catch (const std::exception& e) {
      throw InputError("scene file '" + file->string() + "' is not valid TOML:\n" + e.what());
    }
    flatten(doc, "", raw);
    for (const auto& [path, v] : raw) origin[path] = file->string();
  } else {
    scene.source_ = "command line";
    scene.folder_ = std::filesystem::current_path();
  }
  for (const std::string& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set '" + item + "': expected key=value, e.g. slope.theta_deg=22");
    const std::string path = item.substr(0, eq);
    raw[path] = parse_override_value(item.substr(eq + 1));
    origin[path] = "--set";
  }

  for (const auto& [path, v] : raw) {
    const KeySpec* spec = schema.find(path);
    if (!spec)
      throw InputError(origin[path] + ": unknown key '" + path + "' (" + keys_of_table(schema, path) + ")");
    const std::optional<SceneValue> value = convert(v, spec->type);
    if (!value)
      throw InputError(origin[path] + ": key '" + path + "' must be a " + type_name(spec->type) +
                       (spec->unit.empty() || spec->unit == "1" ? "" : " in " + spec->unit));
    const std::string where = origin[path] + ": key '" + path + "' = " + format_scene_value(*value);
    if (spec->type == KeyType::real || spec->type == KeyType::integer) {
      const double x = spec->type == KeyType::real ? std::get<double>(*value)
                                                   : static_cast<double>(std::get<long long>(*value));
      if (!std::isfinite(x) || !spec->range.contains(x))
        throw InputError(where + " is outside the allowed range " + spec->range.describe() +
                         (spec->unit.empty() || spec->unit == "1" ? "" : " " + spec->unit));
    }
    if (spec->type == KeyType::real_list)
      for (double x : std::get<std::vector<double>>(*value))
        if (!std::isfinite(x) || !spec->range.contains(x))
          throw InputError(where + ": element " + number_text(x) + " is outside the allowed range " +
                           spec->range.describe() + " " + spec->unit);
    if (spec->type == KeyType::text && !spec->choices.empty()) {
      const auto& s = std::get<std::string>(*value);
      if (std::find(spec->choices.begin(), spec->choices.end(), s) == spec->choices.end())
        throw InputError(where + " is not one of: " + fmt::format("{}", fmt::join(spec->choices, ", ")));
    }
    scene.values_[path] = *value;
    scene.given_[path] = true;
  }
  for (const auto& spec : schema.keys()) {
    if (scene.values_.count(spec.path)) continue;
    if (spec.presence == Presence::required)
      throw InputError(scene.source_ + ": required key '" + spec.path + "' is missing (" + spec.doc + ", " +
                       (spec.choices.empty() ? spec.range.describe() : fmt::format("{}", fmt::join(spec.choices, ", "))) +
                       (spec.unit.empty() || spec.unit == "1" ? "" : " " + spec.unit) + ")");
    if (spec.presence == Presence::defaulted) scene.values_[spec.path] = spec.default_value;
  }
  return scene;
}

bool Scene::has(const std::string& path) const { return values_.count(path) > 0; }

std::optional<SceneValue> Scene::value_of(const std::string& path) const {
  const auto it = values_.find(path);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::map<std::string, SceneValue> scene_values_in(const SceneSchema& schema, const std::string& toml_text,
                                                  const std::string& source) {
  std::istringstream in(toml_text);
  toml::value doc;
  try {
    doc = toml::parse(in, source);
  } catch (const std::exception& e) {
    throw InputError(source + ": the recorded scene is not valid TOML:\n" + e.what());
  }
  std::map<std::string, toml::value> raw;
  flatten(doc, "", raw);
  std::map<std::string, SceneValue> out;
  for (const auto& [path, v] : raw)
    if (const KeySpec* spec = schema.find(path))
      if (std::optional<SceneValue> value = convert(v, spec->type)) out[path] = *value;
  return out;
}
bool Scene::given(const std::string& path) const { return given_.count(path) > 0; }

const SceneValue& Scene::value(const std::string& path, KeyType type) const {
  const KeySpec* spec = schema_->find(path);
  if (!spec || spec->type != type) throw std::logic_error("scene key not declared with this type: " + path);
  const auto it = values_.find(path);
  if (it == values_.end()) fail(path, "no value given and no default (" + spec->doc + ")");
  return it->second;
}

double Scene::real(const std::string& path) const { return std::get<double>(value(path, KeyType::real)); }
long long Scene::integer(const std::string& path) const {
  return std::get<long long>(value(path, KeyType::integer));
}
const std::string& Scene::text(const std::string& path) const {
  return std::get<std::string>(value(path, KeyType::text));
}
bool Scene::boolean(const std::string& path) const { return std::get<bool>(value(path, KeyType::boolean)); }
const std::vector<double>& Scene::real_list(const std::string& path) const {
  return std::get<std::vector<double>>(value(path, KeyType::real_list));
}
std::optional<double> Scene::optional_real(const std::string& path) const {
  if (!has(path)) return std::nullopt;
  return real(path);
}

std::string Scene::resolved_toml() const {
  // Tables in the order they are first declared, each written once with all of its keys.
  std::vector<std::string> tables;
  std::map<std::string, std::string> body;
  for (const auto& spec : schema_->keys()) {
    const auto it = values_.find(spec.path);
    if (it == values_.end()) continue;
    const auto dot = spec.path.rfind('.');
    const std::string table = spec.path.substr(0, dot);
    if (!body.count(table)) tables.push_back(table);
    body[table] += spec.path.substr(dot + 1) + " = " + format_scene_value(it->second) + "\n";
  }
  std::string out;
  for (const auto& table : tables) out += (out.empty() ? "[" : "\n[") + table + "]\n" + body[table];
  return out;
}

void Scene::fail(const std::string& path, const std::string& message) const {
  throw InputError(source_ + ": key '" + path + "': " + message);
}

}  // namespace wallforce
