// `whip info`: what a model is (DOF, nodes, masses, lengths).
#include <algorithm>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/cli/output_flags.hpp"

namespace whip::cli {
namespace {

struct InfoOptions {
  ModelOptions model;
  bool json = false;
  bool quiet = false;
};

// A per-node vector as the model file writes it: one number when uniform.
nlohmann::json per_node_json(const std::vector<double>& v) {
  if (std::all_of(v.begin(), v.end(), [&](double x) { return x == v.front(); })) return v.front();
  return v;
}

std::string per_node_text(const std::vector<double>& v, const char* unit) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  if (*lo == *hi) return fmt::format("{:.6g} {} (every node)", *lo, unit);
  return fmt::format("{:.6g} .. {:.6g} {}", *lo, *hi, unit);
}

void run_info(const InfoOptions& o) {
  const ModelConfig config = resolve_model(o.model);
  const Model model = config.build();
  const ModelSummary& s = model.summary;
  const WhipSpec& w = config.whip;
  const double total_mass = s.whip_mass + s.arm_mass;

  if (o.json) {
    nlohmann::json whip_json = {{"nodes", w.nodes()},
                                {"length", per_node_json(w.length)},
                                {"mass", per_node_json(w.mass)},
                                {"stiffness", per_node_json(w.stiffness)},
                                {"damping", per_node_json(w.damping)},
                                {"node_radius", w.node_radius},
                                {"spatial", w.spatial}};
    if (w.spatial) whip_json["node_joint"] = to_string(w.node_joint);
    nlohmann::json j = {
        {"description", config.description},
        {"dof", model.nv},
        {"nq", model.nq},
        {"node_joint", s.spatial_whip ? to_string(w.node_joint) : "hinge"},
        {"nodes", s.whip_nodes},
        {"spatial", s.spatial_whip},
        {"arm", to_string(config.arm)},
        {"arm_dof", s.arm_dof},
        {"first_whip_joint", s.first_whip_joint},
        {"node_radius", s.node_radius},
        {"whip_mass", s.whip_mass},
        {"whip_length", s.whip_length},
        {"arm_mass", s.arm_mass},
        {"total_mass", total_mass},
        {"joints", model.joint_names},
        {"model", {{"description", config.description}, {"whip", whip_json}, {"arm", to_string(config.arm)}}}};
    if (s.ball_shoulder) j["shoulder"] = "ball";  // angle shoulders keep the recorded keys
    print_json(j, 2);
    return;
  }
  const auto row = [](const char* key, const std::string& value) { fmt::print("{:<13}{}\n", key, value); };
  row("model", config.description);
  row("DOF", fmt::format("{}", model.nv) + (model.nq != model.nv ? fmt::format(" (nq = {})", model.nq) : ""));
  row("arm", fmt::format("{} ({} DOF)", to_string(config.arm), s.arm_dof));
  if (config.arm == ArmKind::spatial)
    row("shoulder", s.ball_shoulder ? "ball (unit quaternion, nq = 4 and nv = 3: the body rates)" : "angles (J1-J3)");
  row("nodes", fmt::format("{}", s.whip_nodes));
  row("whip", fmt::format("{} ({} DOF per node)", s.spatial_whip ? "spatial" : "planar", s.spatial_whip ? 2 : 1));
  if (s.spatial_whip)
    row("node joint", w.node_joint == NodeJoint::direction ? "direction (unit quaternion, nq = 4 and nv = 2 per node)"
                                        : "hinge2 ((1,0,0) then (0,-1,0))");
  row("node radius", fmt::format("{:.6g} m", s.node_radius));
  row("node length", per_node_text(w.length, "m"));
  row("node mass", per_node_text(w.mass, "kg"));
  row("stiffness", per_node_text(w.stiffness, "N m/rad") + (config.arm == ArmKind::none ? "" : ", handle joint free"));
  row("damping", per_node_text(w.damping, "N m s/rad"));
  row("whip mass", fmt::format("{:.6g} kg", s.whip_mass));
  row("whip length", fmt::format("{:.6g} m", s.whip_length));
  row("arm mass", fmt::format("{:.6g} kg", s.arm_mass));
  row("total mass", fmt::format("{:.6g} kg", total_mass));
}

}  // namespace

void register_info(CLI::App& app) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand("info", "Describe a model: DOF, nodes, masses and lengths");
  add_model_options(*sub, o->model);
  add_json_flag(*sub, o->json, "{dof, nodes, model, ...}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_info(*o); });
}

}  // namespace whip::cli
