// `whip landscape`: the robustness analysis of thesis §7.5
// (apps/studies/landscape_study.hpp). From an optimisation's evaluations.csv
// (or table 7.4, embedded), the statistics of table 7.4 for the samples with
// L < 0.05 m; then L* on the 2-D grid over the two most dispersed parameters
// (figure 7-12), optionally for several whip dampings (figure 7-13). Or a
// slice through a point of any task: --around LIST|thesis --vary NAME,NAME.
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/cli/commands.hpp"
#include "apps/cli/landscape_options.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/landscape_report.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/progress.hpp"
#include "apps/cli/task_options.hpp"
#include "core/error.hpp"

namespace whip::cli {
namespace {

void run_landscape(LandscapeCliOptions o) {
  const TaskKind kind = parse_task_kind(o.task.task);
  const bool slice = !o.around.empty();
  // Table 7.4 is the short whip's: default to it (the spatial task: the fitted whip).
  if (kind == TaskKind::planar && !slice && !o.task.model.preset && !o.task.model.model_file && !o.task.model.nodes)
    o.task.model.preset = "short";
  studies::LandscapeStudyOptions s;
  s.task = task_setup_options(o.task);
  s.step = o.step;
  s.threads = o.threads;
  set_statistics_or_slice(o, s);
  s.dampings = landscape_dampings(o);
  s.model_for_damping = [&o](double b) {
    TaskCliOptions to = o.task;
    to.model.damping = b;
    return resolve_task_model(to);
  };
  const LandscapeGrid grid = with_flags(landscape_flag_names(), [&] { return studies::landscape_grid(s); });
  nlohmann::json out;
  if (s.statistics) {
    out["statistics"] = statistics_json(*s.statistics);
    if (!o.json) print_statistics(*s.statistics);
  }
  if (o.stats_only) {
    if (slice) throw InputError("--stats-only with --around: expected --from or --ranges (a slice has no statistics)");
    if (o.json) print_json(out);
    return;
  }
  out["grid"] = grid_json(movement_space(kind, s.task.movement, arm_dof(s.task.model.arm)).names, grid, o.step, slice, o.json);
  s.csv_path = o.out;
  s.resume = o.resume;
  s.force = o.force;
  if (o.resume && o.force) throw InputError("--resume with --force: expected at most one of them");
  if (!o.out.empty() && !o.resume && !o.force && std::filesystem::exists(o.out))
    throw InputError(fmt::format("--out {}: the file already exists: expected --resume to continue it, --force to "
                                 "overwrite it, or another file",
                                 o.out));
  std::unique_ptr<ProgressLine> progress;
  s.progress = [&](double b, std::size_t done, std::size_t total) {
    if (!progress) progress = std::make_unique<ProgressLine>(fmt::format("landscape b = {:g}: point", b), static_cast<long>(total),
                                                             !o.quiet);
    progress->update(static_cast<long>(done));
    if (done == total) progress.reset();
  };
  const studies::LandscapeStudyResult r = with_flags(landscape_flag_names(), [&] { return studies::run_landscape_study(s); });
  warn_if_fewer_threads(o.threads, r.threads);
  out["runs"] = nlohmann::json::array();
  for (const studies::LandscapeRun& run : r.runs) {
    out["runs"].push_back(run_json(r, run));
    if (!o.json) print_run(r, run);
  }
  out["threads"] = r.threads;
  out["csv"] = o.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.out);
  if (o.json) print_json(out);
  else if (!o.out.empty()) fmt::print("grid written to {}\n", o.out);
}

}  // namespace

void register_landscape(CLI::App& app) {
  auto o = std::make_shared<LandscapeCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "landscape", "Robustness analysis (thesis 7.5): table 7.4's statistics and the L* landscape over two parameters");
  add_task_options(*sub, o->task);
  sub->add_option("--from", o->from, "An optimisation's evaluations.csv (or the --out DIR holding it)")
      ->type_name("FILE");
  sub->add_option("--ranges", o->ranges,
                  "Take the statistics from 'thesis' (table 7.4, embedded) or a JSON file in its format, instead of "
                  "--from")
      ->type_name("thesis|FILE");
  sub->add_option("--around", o->around,
                  "Instead of statistics, a slice through this point (any task): the task's parameters, or 'thesis' "
                  "(spatial: table 8.2's optimum for --target-index)")
      ->type_name("LIST|thesis");
  sub->add_option("--vary", o->vary, "The slice's two parameters, e.g. phi_1f,D (with --around)")->type_name("A,B");
  add_number_option(*sub, "--half-width", o->half_width,
                    "The slice's half-width about --around [rad or s], clipped to the task's bounds " +
                        default_note(o->default_half_width))
      ->type_name("FLOAT");
  add_number_option(*sub, "--threshold", o->threshold, "With --from: keep the evaluations with L below this [m] " +
                    default_note(o->default_threshold))->type_name("FLOAT");
  add_number_option(*sub, "--step", o->step, "Grid step [rad or s] " + default_note(o->step) +
                                                       ": 41 x 82 points with table 7.4 at 0.01")
      ->type_name("FLOAT");
  sub->add_option("--threads", o->threads, "Worker threads " + default_note(o->threads) + "; 0: all cores");
  sub->add_option("--dampings", o->damping_values,
                  "Run for each joint damping b in LIST (every node; figure 7-13), e.g. 0.005,0.001,0.0005,0.0001")
      ->type_name("LIST");
  sub->add_option("--damping-values", o->damping_values)->group("");  // deprecated spelling of --dampings, hidden
  sub->add_flag("--damping-sweep", o->damping_sweep, "Same as --dampings 0.005,0.001,0.0005,0.0001");
  sub->add_option("--out", o->out, "Write the grid CSV: damping,<param_a>,<param_b>,L,t_star,ok")
      ->type_name("FILE.csv");
  sub->add_flag("--stats-only", o->stats_only, "Print the statistics only; no grid");
  sub->add_flag("--resume", o->resume,
                "Continue the --out CSV of a killed run: its complete rows are kept; its '# setting' lines (task, "
                "model, integrator, grid, dampings) must be this run's");
  sub->add_flag("--force", o->force, "Overwrite an existing --out CSV instead of refusing");
  add_json_flag(*sub, o->json, "{statistics, grid, runs, threads, csv}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_landscape(*o); });
}

}  // namespace whip::cli
