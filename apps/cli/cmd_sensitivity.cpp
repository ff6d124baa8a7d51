// `whip sensitivity`: the authors' sensitivity study of a hitting movement
// (apps/studies/sensitivity_study.hpp; their main_whip_sensitivity.py): each
// parameter moved in steps of --step either way until the movement stops
// hitting (the hit objective, optimize/hit.hpp), at most --max-steps steps.
// Writes DIR/sensitivity.csv and, with apps/plots/plot_sensitivity.py, DIR/sensitivity.png.
#include <algorithm>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/named_params.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/plot_script.hpp"
#include "apps/cli/progress.hpp"
#include "apps/cli/sensitivity_report.hpp"
#include "apps/cli/task_options.hpp"
#include "core/io/output_file.hpp"

namespace whip::cli {
namespace {

struct SensitivityCliOptions {
  TaskCliOptions task;
  std::string params;
  std::string vary;  // NAME,NAME,...: empty means every parameter
  std::string out = "out/sensitivity";
  bool no_plot = false;
  studies::SensitivityOptions study;
  bool json = false;
  bool quiet = false;
};

std::vector<int> parameter_indices(const std::string& vary, const WhipTask& task) {
  std::vector<int> out;
  if (vary.empty()) return out;
  const std::vector<std::string>& names = task.parameter_names();
  std::size_t from = 0;
  while (from <= vary.size()) {
    const std::size_t comma = std::min(vary.find(',', from), vary.size());
    const std::string name = vary.substr(from, comma - from);
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
      throw InputError(fmt::format("--vary '{}' is not a parameter of this movement: expected one of {}", name,
                                   fmt::join(names, ",")));
    out.push_back(static_cast<int>(it - names.begin()));
    from = comma + 1;
  }
  return out;
}

void run_sensitivity_command(SensitivityCliOptions o) {
  o.task.objective = "hit";
  const ResolvedTask r = resolve_task(o.task);
  const WhipTask& task = *r.task;
  const TaskParams tp = task_params(o.params, task, o.task);
  o.study.parameters = parameter_indices(o.vary, task);
  const FlagNames flags = {{"sensitivity step", "--step"}, {"sensitivity max steps", "--max-steps"}, {"threads", "--threads"}};
  with_flags(flags, [&] { studies::check_sensitivity(task, tp.params, o.study); });  // before any output
  create_output_folder(o.out);
  const std::filesystem::path dir = o.out;
  const std::string csv = (dir / "sensitivity.csv").string();
  const std::string figure = o.no_plot ? std::string() : (dir / "sensitivity.png").string();
  const std::size_t varied = o.study.parameters.empty() ? task.parameter_names().size() : o.study.parameters.size();
  ProgressLine progress("sensitivity: evaluation (of at most)", 1 + 2L * static_cast<long>(varied) * o.study.max_steps,
                        !o.quiet);
  o.study.progress = [&](int done) { progress.update(done); };
  const studies::SensitivityResult res =
      with_flags(flags, [&] { return studies::run_sensitivity(task, tp.params, o.study); });
  progress.finish();
  studies::write_sensitivity_csv(csv, task, res);
  if (!figure.empty()) run_plot_script("plot_sensitivity.py", {csv, "--out", figure}, {figure});
  if (o.json)
    print_json(sensitivity_json(res, csv, figure));
  else
    print_sensitivity_text(task, res, csv, figure);
}

}  // namespace

void register_sensitivity(CLI::App& app) {
  auto o = std::make_shared<SensitivityCliOptions>();
  o->task.task = "spatial";  // the authors' study is of the spatial task
  CLI::App* sub = app.add_subcommand(
      "sensitivity", "The authors' sensitivity study: each parameter's interval over which the movement still hits");
  add_task_options(*sub, o->task);
  sub->add_option("--params", o->params,
                  "The hitting movement: its parameters, 'authors' (their movement for --target-index 1..6) or "
                  "'thesis' (table 8.2's, 1..3)")
      ->type_name("LIST|authors|thesis")
      ->required();
  sub->add_option("--vary", o->vary, "Only these parameters, e.g. phi_4f,D (default: every one)")->type_name("A,B,...");
  add_number_option(*sub, "--step", o->study.step, "Offset per step [rad or s] " + default_note(o->study.step))->type_name("FLOAT");
  sub->add_option("--max-steps", o->study.max_steps, "Steps per direction at most " + default_note(o->study.max_steps));
  sub->add_option("--threads", o->study.threads, "Worker threads " + default_note(o->study.threads) + "; 0: all cores");
  sub->add_option("--out", o->out, "Directory for sensitivity.csv and sensitivity.png (default out/sensitivity)")
      ->type_name("DIR");
  sub->add_flag("--no-plot", o->no_plot, "Write the table only, no figure");
  add_json_flag(*sub, o->json, "{base_hit, rows: [{parameter, base, lower, upper, down, up}], evaluations, ...}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_sensitivity_command(*o); });
}

}  // namespace whip::cli
