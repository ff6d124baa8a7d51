#include "apps/cli/model_options.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/cli/list_parse.hpp"
#include "apps/cli/number_option.hpp"
#include "core/size_budget.hpp"

namespace whip::cli {

void add_model_options(CLI::App& app, ModelOptions& o) {
  const std::string group = "Model (a preset, a model file, or --nodes, --length and --mass)";
  const auto text = [&](const char* name, std::optional<std::string>& out, const char* type, const char* help) {
    app.add_option_function<std::string>(
           name, [&out](const std::string& v) { out = v; }, help)
        ->type_name(type)
        ->group(group);
  };
  // Values are parsed here, not by CLI11, for one-line errors that say what was expected.
  const auto number = [&](const char* name, std::optional<double>& out, const std::string& help) {
    add_number_option(app, name, out, help)->group(group);
  };
  text("--whip", o.preset, "NAME", "Whip preset: short, medium, long (table 7.1) or fitted (table 6.1)");
  text("--model", o.model_file, "FILE", "Model file: JSON (see docs/models.md) or MJCF (told apart by the content, docs/mjcf-import.md); not with --whip");
  app.add_option_function<std::string>(
         "--arm-joints", [&o](const std::string& v) { o.arm_joints = parse_integer(v, "--arm-joints"); },
         "MJCF: the hinges before the whip (0, 2 or 4; default: those of bodies named like an arm)")
      ->type_name("K")
      ->group(group);
  app.add_flag("--strict", o.strict, "MJCF: contacts in the file are an error, not a warning")->group(group);
  app.add_option_function<std::string>(
         "--nodes", [&o](const std::string& v) { o.nodes = checked_node_count(v, "--nodes"); }, "Number of whip nodes N")
      ->type_name("N")
      ->group(group);
  number("--length", o.length, "Link length l of every node [m]");
  number("--mass", o.mass, "Point mass m of every node [kg]");
  number("--stiffness", o.stiffness, "Joint spring k of every node [N m/rad] (default: the preset's; none with --nodes)");
  number("--damping", o.damping, "Joint damper b of every node [N m s/rad] (default: the preset's; none with --nodes)");
  app.add_flag("--spatial", o.spatial, "Spatial whip: two hinges per node, (1,0,0) then (0,-1,0)")->group(group);
  text("--node-joint", o.node_joint, "KIND",
       "Spatial node: hinge2 (two hinges, default) or direction (a unit quaternion per node, no gimbal singularity; "
       "implies --spatial)");
  number("--taper", o.taper,
         "Tapered whip: the tip node's mass over the handle node's, masses geometric in between at the same total "
         "mass (core/taper.hpp)");
  text("--taper-stiffness", o.taper_stiffness, "RULE",
       "With --taper: uniform (k and b kept at every node, default) or mass-scaled (k and b scaled with each "
       "node's mass)");
  number("--node-radius", o.node_radius, fmt::format("Node sphere radius [m] (default 0 planar, {} spatial)", default_spatial_node_radius));
  text("--arm", o.arm, "KIND",
       "none (fixed pivot, first joint sprung; default), planar, planar-wrist (planar + wrist and hand, "
       "docs/wrist.md), or spatial (implies --spatial)");
  text("--shoulder", o.shoulder, "KIND",
       "The spatial arm's shoulder: angles (the thesis's J1-J3, default) or ball (a unit quaternion, no gimbal; "
       "docs/spatial-task.md)");
}

}  // namespace whip::cli
