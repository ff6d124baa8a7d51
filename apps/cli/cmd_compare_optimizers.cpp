// `whip compare-optimizers`: thesis appendix C (apps/studies/optimizer_comparison.hpp).
// ESCH, DIRECT-L, AGS and ISRES (or any --algorithms), --evals evaluations
// each, on the short, medium and long whips (or any --whips); the stochastic
// algorithms over --seeds seeds, reported as mean ± sd beside table C.1.
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/cli/commands.hpp"
#include "apps/cli/compare_report.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/progress.hpp"
#include "apps/cli/task_options.hpp"
#include "core/error.hpp"

namespace whip::cli {
namespace {

struct CompareCliOptions {
  TaskCliOptions task;
  studies::ComparisonStudyOptions study;
  std::string out_dir;
  bool json = false;
  bool quiet = false;
};

void run_compare(CompareCliOptions o) {
  if (o.task.model.preset || o.task.model.model_file)
    throw InputError("--whip/--model with compare-optimizers: expected --whips LIST (presets, default short,medium,long)");
  studies::ComparisonStudyOptions& s = o.study;
  TaskCliOptions base = o.task;
  base.model.preset = "fitted";  // replaced per whip below
  s.task = task_setup_options(base);
  s.model_for_whip = [&o](const std::string& whip) {
    TaskCliOptions to = o.task;
    to.model.preset = whip;
    return resolve_task_model(to);
  };
  ProgressLine progress("compare-optimizers: evaluation", 1, !o.quiet);
  s.progress = [&](long done, long total, int runs_done, int runs) {
    if (done == 1) progress = ProgressLine("compare-optimizers: evaluation", total, !o.quiet);
    progress.update(done, fmt::format("({}/{} runs done)", runs_done, runs));
  };
  const FlagNames flags = {{"the whip list", "--whips"}, {"the algorithm list", "--algorithms"},
                           {"whip preset", "--whips item"}, {"algorithm", "--algorithms item"},
                           {"seeds", "--seeds"}, {"evaluations", "--evals"}, {"threads", "--threads"},
                           {"output directory", "--out"}};
  const studies::ComparisonStudyResult r = with_flags(flags, [&] {
    studies::ComparisonStudyResult res = with_flags(task_flag_names(), [&] { return studies::run_comparison_study(s); });
    warn_if_fewer_threads(s.threads, res.threads);
    if (!o.out_dir.empty()) studies::write_comparison_files(o.out_dir, s, res);
    return res;
  });
  progress.finish();
  if (o.json) {
    print_comparison_json(s, r, o.out_dir);
    return;
  }
  print_comparison_table(s, r);
  if (!o.out_dir.empty()) fmt::print("written: {0}/convergence.csv, {0}/runs.csv, {0}/table.md\n", o.out_dir);
}

}  // namespace

void register_compare_optimizers(CLI::App& app) {
  auto o = std::make_shared<CompareCliOptions>();
  studies::ComparisonStudyOptions& s = o->study;
  CLI::App* sub = app.add_subcommand("compare-optimizers",
                                     "Compare NLopt algorithms on the planar task (thesis appendix C, table C.1)");
  add_task_options(*sub, o->task);
  sub->add_option("--whips", s.whips, "Whip presets (default short,medium,long)")->delimiter(',')->type_name("LIST");
  sub->add_option("--algorithms", s.algorithms, "Algorithms (default esch,direct-l,ags,isres)")
      ->delimiter(',')
      ->type_name("LIST");
  sub->add_option("--evals", s.evaluations, "Evaluations per run " + default_note(s.evaluations));
  sub->add_option("--seeds", s.seeds, "Seeds per stochastic algorithm " + default_note(s.seeds));
  sub->add_option("--first-seed", s.first_seed, "First seed; the runs use first .. first + seeds - 1 " + default_note(s.first_seed));
  sub->add_option("--threads", s.threads, "Worker threads, one run each " + default_note(s.threads) + "; 0: all cores");
  sub->add_option("--out", o->out_dir, "Directory for convergence.csv, runs.csv and table.md")->type_name("DIR");
  add_json_flag(*sub, o->json, "{table, runs, wall_s, ...}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_compare(*o); });
}

}  // namespace whip::cli
