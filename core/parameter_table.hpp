#pragma once
// Each parameter declared once, beside the struct it configures (the deal.II ParameterAcceptor idea):
// one entry holds the scene key, its unit, allowed range, one-line meaning and the member it sets; the
// default is that member's initialiser, read from a default-constructed struct, so it too is written
// once. From one table come the scene schema (and so `wallforce keys` and docs/scene_keys.md), the
// reading of a scene into the struct, and the range check of a struct built in code, whose message
// names the scene key a user would set.
//
// A table may include another one for a part of its struct (a wall run's control-flow cell is a chute);
// the included table is declared by its own owner, so declare() writes only a table's own entries while
// read() and check() cover everything. An external entry reads a key that another part of the
// application declares (e.g. the slope of the scene) without declaring or checking it again.
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/scene_schema.hpp"

namespace wallforce {

template <class Config>
class ParameterTable {
 public:
  struct Entry {
    KeySpec spec;
    bool own = true;                                        // declared by this table (not included, not external)
    bool checked = true;                                    // range-checked by check()
    std::function<void(Config&, const SceneValue&)> assign;
    std::function<SceneValue(const Config&)> get;
  };

  /// A real key. `member` maps a Config (const or not) to the member, e.g.
  /// `[](auto& c) -> auto& { return c.material.diameter; }`.
  template <class Member>
  ParameterTable& real(std::string path, std::string unit, Member member, Range range, std::string doc) {
    return add({std::move(path), KeyType::real, std::move(unit), std::move(doc), Presence::defaulted, 0.0, range, {}},
               [member](Config& c, const SceneValue& v) { member(c) = std::get<double>(v); },
               [member](const Config& c) -> SceneValue { return static_cast<double>(member(c)); });
  }

  template <class Member>
  ParameterTable& integer(std::string path, Member member, Range range, std::string doc) {
    return add({std::move(path), KeyType::integer, "1", std::move(doc), Presence::defaulted, 0LL, range, {}},
               [member](Config& c, const SceneValue& v) {
                 using T = std::remove_reference_t<decltype(member(c))>;
                 member(c) = static_cast<T>(std::get<long long>(v));
               },
               [member](const Config& c) -> SceneValue { return static_cast<long long>(member(c)); });
  }

  template <class Member>
  ParameterTable& boolean(std::string path, Member member, std::string doc) {
    return add({std::move(path), KeyType::boolean, "", std::move(doc), Presence::defaulted, false, Range::any(), {}},
               [member](Config& c, const SceneValue& v) { member(c) = std::get<bool>(v); },
               [member](const Config& c) -> SceneValue { return static_cast<bool>(member(c)); });
  }

  /// A text key naming one value of an enum; `choices` pairs each allowed text with its value.
  template <class Member, class Enum>
  ParameterTable& choice(std::string path, Member member, std::vector<std::pair<std::string, Enum>> choices,
                         std::string doc) {
    std::vector<std::string> names;
    for (const auto& [name, value] : choices) names.push_back(name);
    return add({std::move(path), KeyType::text, "", std::move(doc), Presence::defaulted, std::string(), Range::any(),
                std::move(names)},
               [member, choices](Config& c, const SceneValue& v) {
                 for (const auto& [name, value] : choices)
                   if (name == std::get<std::string>(v)) member(c) = value;
               },
               [member, choices](const Config& c) -> SceneValue {
                 for (const auto& [name, value] : choices)
                   if (value == member(c)) return name;
                 throw std::logic_error("enum value without a scene name");
               });
  }

  /// A real key declared elsewhere in the application: read into `member`, neither declared nor checked here.
  template <class Member>
  ParameterTable& external_real(std::string path, Member member) {
    real(std::move(path), "", member, Range::any(), "");
    entries_.back().own = false;
    entries_.back().checked = false;
    return *this;
  }

  /// Every entry of `sub`, applied to the part of Config that `part` gives (`[](auto& c) -> auto& {...}`).
  template <class Sub, class Part>
  ParameterTable& include(const ParameterTable<Sub>& sub, Part part) {
    for (const auto& e : sub.entries())
      entries_.push_back({e.spec, false, e.checked,
                          [assign = e.assign, part](Config& c, const SceneValue& v) { assign(part(c), v); },
                          [get = e.get, part](const Config& c) { return get(part(c)); }});
    return *this;
  }

  /// Declares this table's own keys, each with the default of a default-constructed Config.
  void declare(SceneSchema& schema) const {
    const Config defaults{};
    for (const Entry& e : entries_) {
      if (!e.own) continue;
      KeySpec k = e.spec;
      k.default_value = e.get(defaults);
      schema.declare(std::move(k));
    }
  }

  /// `config` with every key of the table (own, included, external) set from the scene.
  Config read(const Scene& scene, Config config = {}) const {
    for (const Entry& e : entries_) {
      if (!scene.has(e.spec.path)) continue;
      switch (e.spec.type) {
        case KeyType::real: e.assign(config, scene.real(e.spec.path)); break;
        case KeyType::integer: e.assign(config, scene.integer(e.spec.path)); break;
        case KeyType::boolean: e.assign(config, scene.boolean(e.spec.path)); break;
        case KeyType::text: e.assign(config, scene.text(e.spec.path)); break;
        case KeyType::real_list: break;
      }
    }
    return config;
  }

  /// Throws std::invalid_argument naming the first key whose value is outside its declared range
  /// (a struct built in code rather than read from a scene is held to the same ranges).
  void check(const Config& config) const {
    for (const Entry& e : entries_) {
      if (!e.checked || (e.spec.type != KeyType::real && e.spec.type != KeyType::integer)) continue;
      const SceneValue v = e.get(config);
      const double x = e.spec.type == KeyType::real ? std::get<double>(v) : static_cast<double>(std::get<long long>(v));
      if (!std::isfinite(x) || !e.spec.range.contains(x))
        throw std::invalid_argument("key '" + e.spec.path + "' = " + format_scene_value(v) +
                                    " is outside the allowed range " + e.spec.range.describe() +
                                    (e.spec.unit.empty() || e.spec.unit == "1" ? "" : " " + e.spec.unit));
    }
  }

  const std::vector<Entry>& entries() const { return entries_; }

 private:
  ParameterTable& add(KeySpec spec, std::function<void(Config&, const SceneValue&)> assign,
                      std::function<SceneValue(const Config&)> get) {
    entries_.push_back({std::move(spec), true, true, std::move(assign), std::move(get)});
    return *this;
  }
  std::vector<Entry> entries_;
};

}  // namespace wallforce
