#include "apps/cli/chain_options.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.hpp"

namespace whip::cli {
namespace {

void refuse(bool given, const char* option, const std::string& command) {
  if (given)
    throw InputError(fmt::format("{} with {}: expected a uniform planar chain of point masses on a fixed pivot "
                                 "(the study's case)",
                                 option, command));
}

bool uniform(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [&](double x) { return x == v.front(); });
}

}  // namespace

ChainValues chain_values(const ModelOptions& o, const std::string& command) {
  refuse(o.spatial, "--spatial", command);
  refuse(o.node_joint.has_value(), "--node-joint", command);
  refuse(o.arm && *o.arm != "none", "--arm", command);
  refuse(o.shoulder.has_value(), "--shoulder", command);
  refuse(o.node_radius && *o.node_radius != 0.0, "--node-radius", command);
  refuse(o.taper.has_value(), "--taper", command);
  refuse(o.taper_stiffness.has_value(), "--taper-stiffness", command);
  ChainValues c{o.nodes, o.length, o.mass, o.stiffness, o.damping};
  if (!o.preset && !o.model_file) {
    refuse(o.arm_joints.has_value(), "--arm-joints", command);
    return c;
  }
  const ModelConfig config = resolve_model(o);
  const WhipSpec& w = config.whip;
  const char* source = o.preset ? "--whip" : "--model";
  refuse(config.arm != ArmKind::none, source, command);
  refuse(w.spatial || w.node_radius != 0.0, source, command);
  if (!uniform(w.length) || !uniform(w.mass) || !uniform(w.stiffness) || !uniform(w.damping))
    throw InputError(fmt::format("{} {} with {}: expected a uniform whip (every node the same l, m, k, b)", source,
                                 o.preset ? *o.preset : *o.model_file, command));
  c.nodes = w.nodes();
  c.length = w.length.front();
  c.mass = w.mass.front();
  c.stiffness = w.stiffness.front();
  c.damping = w.damping.front();
  return c;
}

}  // namespace whip::cli
