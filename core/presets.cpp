#include "core/presets.hpp"

#include <algorithm>
#include <cstdint>
#include <set>
#include <type_traits>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/size_budget.hpp"

namespace whip {
namespace {

using nlohmann::json;

std::vector<double> per_node(const json& w, const char* key, int nodes, const std::string& source, bool required,
                             double fallback) {
  if (!w.contains(key)) {
    if (required) throw InputError(fmt::format("{}: whip.{} is missing: expected a number or a list of {}", source, key, nodes));
    return std::vector<double>(static_cast<std::size_t>(nodes), fallback);
  }
  const json& v = w.at(key);
  if (v.is_number()) return std::vector<double>(static_cast<std::size_t>(nodes), v.get<double>());
  if (v.is_array() && static_cast<int>(v.size()) == nodes) {
    std::vector<double> out;
    for (const json& x : v) {
      if (!x.is_number()) throw InputError(fmt::format("{}: whip.{} holds {}: expected numbers", source, key, x.dump()));
      out.push_back(x.get<double>());
    }
    return out;
  }
  throw InputError(fmt::format("{}: whip.{} = {}: expected a number or a list of {} numbers", source, key, v.dump(), nodes));
}

// j[key] as T, or `fallback` when absent; a value of another type is named.
template <class T>
T typed_value(const json& j, const char* prefix, const char* key, const T& fallback, const char* expected,
              const std::string& source) {
  if (!j.contains(key)) return fallback;
  const json& v = j.at(key);
  const bool ok = std::is_same_v<T, bool> ? v.is_boolean() : std::is_same_v<T, std::string> ? v.is_string() : v.is_number();
  if (!ok) throw InputError(fmt::format("{}: {}{} = {}: expected {}", source, prefix, key, v.dump(), expected));
  return v.get<T>();
}

// A key given twice in one object (JSON keeps the last silently): the parser's callback sees each key once.
json parse_without_duplicate_keys(const std::string& text, const std::string& source) {
  std::vector<std::set<std::string>> open;  // the keys of each object being read
  const json::parser_callback_t cb = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) open.emplace_back();
    if (event == json::parse_event_t::object_end && !open.empty()) open.pop_back();
    if (event == json::parse_event_t::key && !open.empty() && !open.back().insert(parsed.get<std::string>()).second)
      throw InputError(fmt::format("{}: the key \"{}\" is given twice in one object: expected each key once", source,
                                   parsed.get<std::string>()));
    return true;
  };
  return json::parse(text, cb);
}

// A key the format does not know (a misspelt "stifness" would silently be k = 0).
void check_keys(const json& j, const std::vector<std::string>& known, const char* prefix, const std::string& source) {
  for (const auto& [key, value] : j.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw InputError(fmt::format("{}: unknown key \"{}{}\": expected one of {}", source, prefix, key,
                                   fmt::join(known, ", ")));
}

}  // namespace

const char* to_string(ArmKind kind) {
  switch (kind) {
    case ArmKind::planar: return "planar";
    case ArmKind::spatial: return "spatial";
    case ArmKind::planar_wrist: return "planar-wrist";
    default: return "none";
  }
}

ArmKind parse_arm_kind(const std::string& name) {
  if (name == "none") return ArmKind::none;
  if (name == "planar") return ArmKind::planar;
  if (name == "spatial") return ArmKind::spatial;
  if (name == "planar-wrist") return ArmKind::planar_wrist;
  throw InputError(fmt::format("arm '{}' is unknown: expected none, planar, planar-wrist or spatial", name));
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& p : detail::embedded_presets()) names.emplace_back(p.name);
  return names;
}

ModelConfig preset(const std::string& name) {
  for (const auto& p : detail::embedded_presets())
    if (name == p.name) return parse_model_json(p.json, fmt::format("preset '{}'", name));
  throw InputError(fmt::format("whip preset '{}' is unknown: expected one of {}", name, fmt::join(preset_names(), ", ")));
}

ModelConfig parse_model_json(const std::string& text, const std::string& source) {
  json j;
  try {
    j = parse_without_duplicate_keys(text, source);
  } catch (const json::exception& e) {  // a syntax error, or a number out of range (2e308)
    throw InputError(fmt::format("{}: not valid JSON ({})", source, e.what()));
  }
  if (!j.is_object() || !j.contains("whip") || !j.at("whip").is_object())
    throw InputError(fmt::format("{}: expected an object with a \"whip\" object", source));
  const json& w = j.at("whip");
  check_keys(j, {"whip", "arm", "description"}, "", source);
  check_keys(w, {"nodes", "length", "mass", "stiffness", "damping", "node_radius", "spatial", "node_joint"}, "whip.",
             source);
  ModelConfig c;
  try {
    if (!w.contains("nodes") || !w.at("nodes").is_number_integer())
      throw InputError(fmt::format("{}: whip.nodes is missing or not an integer", source));
    const int n = checked_node_count(w.at("nodes").dump(), fmt::format("{}: whip.nodes =", source));
    c.whip.length = per_node(w, "length", n, source, true, 0.0);
    c.whip.mass = per_node(w, "mass", n, source, true, 0.0);
    c.whip.stiffness = per_node(w, "stiffness", n, source, false, 0.0);
    c.whip.damping = per_node(w, "damping", n, source, false, 0.0);
    const std::string joint = typed_value(w, "whip.", "node_joint", std::string("hinge2"), "\"hinge2\" or \"direction\"", source);
    if (joint != "hinge2" && joint != "direction")
      throw InputError(fmt::format("{}: whip.node_joint = \"{}\": expected \"hinge2\" or \"direction\"", source, joint));
    c.whip.node_joint = parse_node_joint(joint);
    // A direction node is spatial: "spatial" defaults to true with it.
    c.whip.spatial = typed_value(w, "whip.", "spatial", c.whip.node_joint == NodeJoint::direction, "true or false", source);
    c.whip.node_radius = typed_value(w, "whip.", "node_radius", c.whip.spatial ? default_spatial_node_radius : 0.0,
                                     "a number", source);
    c.arm = parse_arm_kind(typed_value(j, "", "arm", std::string("none"), "\"none\", \"planar\", \"planar-wrist\" or \"spatial\"", source));
    c.description = typed_value(j, "", "description", std::string(), "a string", source);
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}: {}", source, e.what()));
  }
  c.whip.validate();
  return c;
}

}  // namespace whip
