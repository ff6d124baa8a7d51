// resolve_model: the model options checked, the base model (a preset, a
// model file, or the uniform whip of --nodes, --length, --mass) loaded, and
// the explicit values applied over it.
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "apps/cli/flag_names.hpp"
#include "apps/cli/model_options.hpp"
#include "core/error.hpp"
#include "core/io/model_file.hpp"
#include "core/size_budget.hpp"
#include "core/taper.hpp"

namespace whip::cli {
namespace {

void check_value(const std::optional<double>& v, const char* option, bool allow_zero) {
  if (!v) return;
  const bool ok = std::isfinite(*v) && *v <= max_model_value &&
                  (*v >= min_model_value || (allow_zero && *v == 0.0));
  if (!ok)
    throw InputError(fmt::format("{} {}: expected {}a finite number {:g} <= x <= {:g}", option, *v,
                                 allow_zero ? "0 or " : "", min_model_value, max_model_value));
}

void set_all(std::vector<double>& per_node, const std::optional<double>& v) {
  if (v) per_node.assign(per_node.size(), *v);
}

void resize_keeping_first(std::vector<double>& per_node, int nodes) {
  const double first = per_node.front();
  per_node.assign(static_cast<std::size_t>(nodes), first);
}


const FlagNames& model_file_flag_names() {
  static const FlagNames names = {{"arm_joints", "--arm-joints"}, {"strict", "--strict"}};
  return names;
}

void check_options(const ModelOptions& o) {
  if (o.preset && o.model_file) throw InputError("--whip and --model both given: expected at most one of them");
  check_value(o.length, "--length", false);
  check_value(o.mass, "--mass", false);
  check_value(o.stiffness, "--stiffness", true);
  check_value(o.damping, "--damping", true);
  check_value(o.node_radius, "--node-radius", true);
  check_value(o.taper, "--taper", false);
  if (o.taper_stiffness && !o.taper) throw InputError("--taper-stiffness without --taper: expected --taper R too");
  if (o.taper_stiffness && *o.taper_stiffness != "uniform" && *o.taper_stiffness != "mass-scaled")
    throw InputError(fmt::format("--taper-stiffness {}: expected uniform or mass-scaled", *o.taper_stiffness));
  if ((o.arm_joints || o.strict) && !o.model_file)
    throw InputError(fmt::format("{}: expected an MJCF model file (--model FILE.xml)", o.arm_joints ? "--arm-joints" : "--strict"));
}

// The preset, the model file, or the uniform whip of --nodes, --length, --mass.
ModelConfig base_model(const ModelOptions& o) {
  ModelConfig c;
  if (o.preset) {
    c = preset(*o.preset);
    c.description = fmt::format("preset '{}': {}", *o.preset, c.description);
  } else if (o.model_file) {
    const LoadedModel loaded = with_flags(model_file_flag_names(), [&] {
      return load_model(*o.model_file, ModelFileOptions{o.arm_joints, o.strict});
    });
    if (!loaded.warning.empty() && !o.file_runs_as_is) fmt::print(stderr, "{} (--strict)\n", loaded.warning);
    c = loaded.config;
  } else {
    std::vector<std::string> missing;
    if (!o.nodes) missing.emplace_back("--nodes");
    if (!o.length) missing.emplace_back("--length");
    if (!o.mass) missing.emplace_back("--mass");
    if (!missing.empty())
      throw InputError(
          fmt::format("{} missing: expected --whip NAME, --model FILE, or all of --nodes, --length and --mass",
                      fmt::join(missing, ", ")));
    c.whip = WhipSpec::uniform(*o.nodes, *o.length, *o.mass, o.stiffness.value_or(0.0), o.damping.value_or(0.0));
    c.description = "uniform whip from the command line";
  }
  return c;
}

// Explicit values over the preset's or file's; the description says which.
void apply_overrides(const ModelOptions& o, ModelConfig& c) {
  std::vector<std::string> changed;
  if (o.nodes) {
    for (auto* v : {&c.whip.mass, &c.whip.length, &c.whip.stiffness, &c.whip.damping})
      resize_keeping_first(*v, *o.nodes);
    changed.push_back(fmt::format("--nodes {}", *o.nodes));
  }
  set_all(c.whip.length, o.length);
  set_all(c.whip.mass, o.mass);
  set_all(c.whip.stiffness, o.stiffness);
  set_all(c.whip.damping, o.damping);
  if (o.length) changed.push_back(fmt::format("--length {}", *o.length));
  if (o.mass) changed.push_back(fmt::format("--mass {}", *o.mass));
  if (o.stiffness) changed.push_back(fmt::format("--stiffness {}", *o.stiffness));
  if (o.damping) changed.push_back(fmt::format("--damping {}", *o.damping));
  if (!changed.empty()) c.description += fmt::format(" (with {})", fmt::join(changed, " "));
}

}  // namespace

ModelConfig resolve_model(const ModelOptions& o) {
  check_options(o);
  const ArmKind arm_given = o.arm ? parse_arm_kind(*o.arm) : ArmKind::none;
  const bool has_base = o.preset || o.model_file;
  ModelConfig c = base_model(o);
  if (has_base) apply_overrides(o, c);
  // Arm and spatial whip: --arm overrides the model file's arm; --arm spatial implies --spatial.
  const ArmKind arm = o.arm ? arm_given : (has_base ? c.arm : ArmKind::none);
  if (is_planar_arm(arm) && o.spatial)
    throw InputError(fmt::format("--arm {} with --spatial: expected --arm spatial for a spatial whip, or no --spatial",
                                 to_string(arm)));
  if (o.node_joint) c.whip.node_joint = parse_node_joint(*o.node_joint);
  const bool direction = c.whip.node_joint == NodeJoint::direction;
  if (direction && is_planar_arm(arm))
    throw InputError(fmt::format("--node-joint direction with --arm {}: expected a spatial whip (--arm none or spatial)",
                                 to_string(arm)));
  const bool spatial = c.whip.spatial || o.spatial || (o.arm && arm == ArmKind::spatial) || direction;
  const bool became_spatial = spatial && !c.whip.spatial;
  c.whip.spatial = spatial;
  c.arm = arm;
  if (o.shoulder && arm != ArmKind::spatial)
    throw InputError(fmt::format("--shoulder {} with --arm {}: expected --arm spatial (or --task spatial)", *o.shoulder,
                                 to_string(arm)));
  if (o.shoulder) c.arm_spec.shoulder = parse_shoulder(*o.shoulder);
  if (o.node_radius)
    c.whip.node_radius = *o.node_radius;
  else if (!has_base)
    c.whip.node_radius = spatial ? default_spatial_node_radius : 0.0;
  else if (became_spatial && c.whip.node_radius == 0.0)
    c.whip.node_radius = default_spatial_node_radius;
  if (o.taper) {
    const std::string rule = o.taper_stiffness.value_or("uniform");
    c.whip = tapered_whip(c.whip, *o.taper, parse_taper_stiffness(rule));
    c.description += fmt::format(" (tapered: --taper {} --taper-stiffness {})", *o.taper, rule);
  }
  c.whip.validate();
  return c;
}

}  // namespace whip::cli
