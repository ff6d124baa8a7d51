// Named presets (data/presets/*.json, embedded at build time) and the JSON
// model file format (files are read by core/io/model_file.hpp).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/builders.hpp"

namespace whip {

namespace detail {
struct EmbeddedPreset {
  const char* name;
  const char* json;
};
const std::vector<EmbeddedPreset>& embedded_presets();
}  // namespace detail

struct ModelConfig {
  WhipSpec whip;
  ArmKind arm = ArmKind::none;
  ArmSpec arm_spec;
  std::string description;
  std::optional<Vec3> target;  // a model file's target (MJCF), for tasks given no --target
  Model build() const { return build_model(whip, arm, arm_spec); }
};

std::vector<std::string> preset_names();
// Throws InputError naming the unknown preset and listing the known ones.
ModelConfig preset(const std::string& name);
// Model file: {"whip": {"nodes": N, "length": l | [l_1..l_N], "mass": …, "stiffness": …,
// "damping": …, "node_radius": r, "spatial": bool, "node_joint": "hinge2" | "direction"},
// "arm": "none" | "planar" | "planar-wrist" | "spatial"}. "node_joint": "direction" makes "spatial" default to true.
ModelConfig parse_model_json(const std::string& text, const std::string& source);

ArmKind parse_arm_kind(const std::string& name);
const char* to_string(ArmKind kind);

}  // namespace whip
