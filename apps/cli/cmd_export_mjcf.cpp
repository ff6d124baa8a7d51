// `whip export-mjcf`: writes the model as MJCF, for MuJoCo (core/io/mjcf.hpp).
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "core/error.hpp"
#include "core/io/mjcf.hpp"
#include "core/io/output_file.hpp"
#include "optimize/whip_task.hpp"

namespace whip::cli {
namespace {

struct ExportOptions {
  ModelOptions model;
  std::string out, target;
  std::optional<double> dt;
  std::optional<int> target_index;  // spatial arm only; default 1
  bool no_geoms = false;
  bool json = false;
  bool quiet = false;
};

// The task's target with an arm; 0.01 m beyond the straight whip along +x on a fixed pivot.
Vec3 default_export_target(const Model& model, int target_index) {
  const ModelSummary& s = model.summary;
  if (s.arm_dof == 0) return Vec3(s.whip_length + 0.01, 0.0, 0.0);
  return default_target(model, s.arm_dof == 4 ? TaskKind::spatial : TaskKind::planar, target_index);
}

void run_export(const ExportOptions& o) {
  const ModelConfig config = resolve_model(o.model);
  const Model model = config.build();
  MjcfOptions mo;
  mo.timestep = o.dt.value_or(MjcfOptions{}.timestep);
  if (!(mo.timestep > 0.0 && mo.timestep <= 1.0))
    throw InputError(fmt::format("--dt {}: expected a timestep 0 < h <= 1 s", mo.timestep));
  if (o.target_index && (model.summary.arm_dof != 4 || !o.target.empty()))
    throw InputError(fmt::format("--target-index {}: expected it only for a spatial arm and without --target (it picks "
                                 "table 8.2's target)",
                                 *o.target_index));
  mo.visual_geoms = !o.no_geoms;
  mo.description = config.description;
  mo.target = o.target.empty() ? default_export_target(model, o.target_index.value_or(1))
                               : Vec3(parse_vector(o.target, "--target", 3, "X,Y,Z"));
  const std::string xml = write_mjcf(model, mo);
  if (!o.out.empty()) write_file(o.out, xml);
  if (o.json) {
    nlohmann::json j = {{"description", config.description},
                        {"dof", model.nv},
                        {"target", {mo.target->x(), mo.target->y(), mo.target->z()}},
                        {"timestep", mo.timestep},
                        {"out", o.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.out)},
                        {"bytes", xml.size()}};
    if (o.out.empty()) j["xml"] = xml;
    print_json(j);
  } else if (o.out.empty()) {
    fmt::print("{}", xml);
  }
}

}  // namespace

void register_export_mjcf(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand("export-mjcf", "Write the model as MuJoCo MJCF (XML), with tip and target sites");
  add_model_options(*sub, o->model);
  sub->add_option("--out", o->out, "Write the MJCF here (default: standard output)")->type_name("FILE.xml");
  sub->add_option_function<std::string>(
         "--dt", [o](const std::string& v) { o->dt = parse_number(v, "--dt"); }, "MuJoCo timestep h [s] " + default_note(MjcfOptions{}.timestep))
      ->type_name("H");
  sub->add_option("--target", o->target, "Target site X,Y,Z [m] (default: the task's target, see README)")
      ->type_name("X,Y,Z");
  sub->add_option_function<std::string>(
         "--target-index", [o](const std::string& v) { o->target_index = parse_integer(v, "--target-index"); },
         "Spatial target 1, 2 or 3 (table 8.2), or the authors' 4, 5, 6, for the default target")
      ->type_name("INT");
  sub->add_flag("--no-geoms", o->no_geoms, "Leave out the visual capsules and spheres (sites only)");
  add_json_flag(*sub, o->json, "{description, dof, target, timestep, out, bytes} (and xml without --out)");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_export(*o); });
}

}  // namespace whip::cli
