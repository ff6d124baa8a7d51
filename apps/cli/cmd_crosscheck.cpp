// `whip crosscheck`: our engine against MuJoCo 2.2 on the same exported model
// (docs/mujoco-crosscheck.md). Without MuJoCo support it exits 2.
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/cli/commands.hpp"
#include "apps/cli/crosscheck_cli.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "core/error.hpp"

namespace whip::cli {

namespace {

// The task's options need --task; the release run's --angle needs its absence; the tip is compared at 1 s.
void check_mode_options(const CrosscheckOptions& o, const CLI::App& sub, bool angle_given) {
  for (const char* name : {"--target", "--target-index", "--t0", "--movement", "--stiffness-matrix", "--params"})
    if (!o.task_given && sub.get_option(name)->count() > 0)
      throw InputError(fmt::format("{} without --task: expected --task planar|spatial as well (no effect without it)",
                                   name));
  if (o.task_given && angle_given)
    throw InputError("--angle with --task: expected it only without --task (the release run's angle)");
  if (!o.task_given && o.duration_given && !(o.task.duration >= 1.0))
    throw InputError(fmt::format("--duration {} without --task: expected at least 1 s (the tip is compared at 1 s)",
                                 o.task.duration));
  if (!(o.max_cond >= 1.0)) throw InputError(fmt::format("--max-cond {}: expected a number >= 1", o.max_cond));
}

}  // namespace

void register_crosscheck(CLI::App& app) {
  auto o = std::make_shared<CrosscheckOptions>();
  CLI::App* sub = app.add_subcommand(
      "crosscheck", "Compare with MuJoCo 2.2: qacc, mass matrix, energy, release runs, the whip task, step cost");
  add_task_options(*sub, o->task);
  CLI::Option* task = sub->get_option("--task");
  CLI::Option* duration = sub->get_option("--duration");
  const char* g = "Cross-check";
  sub->add_option("--params", o->params, "Task movement parameters (default: the thesis's optimum for the preset)")
      ->type_name("LIST")
      ->group(g);
  sub->add_option("--states", o->states, "Random states for qacc, M and energy " + default_note(o->states))->group(g);
  sub->add_option_function<std::string>(
         "--seed",
         [o](const std::string& v) {
           const int seed = parse_integer(v, "--seed");
           if (seed < 0) throw InputError(fmt::format("--seed {}: expected an integer >= 0", seed));
           o->seed = static_cast<std::uint64_t>(seed);
         },
         "Seed of the random states " + default_note(o->seed))
      ->type_name("UINT")
      ->group(g);
  add_number_option(*sub, "--max-cond", o->max_cond, "Redraw states with cond(M) above this " + default_note(o->max_cond))
      ->type_name("FLOAT")
      ->group(g);
  CLI::Option* angle = add_number_option(*sub, "--angle", o->angle,
                                         "Without --task: release angle of the first joint [rad] " + default_note(o->angle));
  angle->type_name("FLOAT")->group(g);
  sub->add_option("--repeats", o->repeats, "Timing rounds, engines alternating; the median is reported " + default_note(o->repeats))->group(g);
  sub->add_option("--timing-steps", o->timing_steps, "Steps per timing round; rounds go on along the run " + default_note(o->timing_steps))->group(g);
  sub->add_flag("--no-timing{false}", o->timing, "Skip the per-step timing")->group(g);
  add_number_option(*sub, "--tolerance", o->tolerance, "Verdict: largest relative error of qacc and M " + default_note(o->tolerance))
      ->type_name("FLOAT")
      ->group(g);
  add_number_option(*sub, "--tip-tolerance", o->tip_tolerance, "Verdict: largest tip difference at 1 s [m] " + default_note(o->tip_tolerance))
      ->type_name("FLOAT")
      ->group(g);
  sub->add_flag("--suite", o->suite, "Every acceptance case (models, release study, thesis optima, timing)")->group(g);
  add_json_flag(*sub, o->json, "{verdict, sections, ...}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o, sub, task, duration, angle] {
    o->task_given = task->count() > 0;
    o->duration_given = duration->count() > 0;
    check_mode_options(*o, *sub, angle->count() > 0);
    if (!(o->tolerance > 0.0) || !(o->tip_tolerance > 0.0))
      throw InputError(fmt::format("--tolerance {} / --tip-tolerance {}: expected numbers > 0", o->tolerance,
                                   o->tip_tolerance));
#if WHIP_WITH_MUJOCO
    if (o->suite)
      run_crosscheck_suite(*o);
    else
      run_crosscheck(*o);
#else
    throw InputError(
        "MuJoCo support is not built: expected a build with MuJoCo 2.2 (Debian libmujoco-dev and libqhull-dev; "
        "cmake -DWHIP_WITH_MUJOCO=ON)");
#endif
  });
}

}  // namespace whip::cli
