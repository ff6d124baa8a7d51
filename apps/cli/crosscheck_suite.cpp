// `whip crosscheck --suite`: every acceptance case of the MuJoCo cross-check in
// one run (MuJoCo builds only): dynamics on seven models (one with the ball shoulder), the release study, the
// thesis's optima and the per-step cost.
#if WHIP_WITH_MUJOCO
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/crosscheck_common.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/crosscheck_sections.hpp"
#include "apps/cli/machine.hpp"
#include "apps/cli/progress.hpp"
#include "apps/mujoco/mj_suite.hpp"
#include "apps/mujoco/mj_whip.hpp"
#include "core/builders.hpp"
#include "core/error.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::cli {
namespace {

nlohmann::json task_section(const CrosscheckOptions& o, bool& pass) {
  say(o.json, "3. whip task at the thesis's optima (semi-implicit Euler vs MuJoCo Euler, h = task dt, T = 3 s)");
  say(o.json, fmt::format("   {:<8} {:<7} {:>3} {:>10} {:>10} {:>9} {:>8} {:>8} {:>10} {:>10} {:>8}", "task", "whip", "tgt",
                          "L* ours", "L* MuJoCo", "|dL*|", "t* ours", "t* MuJ", "tip 1 s", "tip 3 s", "thesis"));
  nlohmann::json rows = nlohmann::json::array();
  for (const ThesisOptimum& opt : thesis_optima()) {
    const ResolvedTask r = resolve_preset_task(o.task, opt.task, opt.whip, opt.target);
    const mujoco::TaskCheck c = mujoco::check_task(*r.task, opt.params_vector());
    const bool accepted_case = mujoco::task_acceptance_case(opt);
    const double dL = std::abs(c.L_star_ours - c.L_star_mujoco);
    if (accepted_case) pass = pass && mujoco::task_accepted(c);
    nlohmann::json row = {{"task", opt.task}, {"whip", opt.whip}, {"target", opt.target}, {"table", opt.table},
                          {"L_star_thesis", opt.L_star}, {"acceptance_case", accepted_case}};
    add_task(row, c);
    rows.push_back(row);
    say(o.json, fmt::format("   {:<8} {:<7} {:>3} {:>10.6f} {:>10.6f} {:>9.1e} {:>8.4f} {:>8.4f} {:>10.1e} {:>10.1e} {:>8.4f}{}",
                            opt.task, opt.whip, opt.target, c.L_star_ours, c.L_star_mujoco, dL, c.t_star_ours,
                            c.t_star_mujoco, c.tip_diff_1s_m, c.tip_diff_end_m, opt.L_star, accepted_case ? " *" : ""));
  }
  say(o.json, fmt::format("   * acceptance cases: tip at 1 s within {:g} m, L* within {:g} m",
                          mujoco::suite_tolerances.tip, mujoco::suite_tolerances.L_star));
  return rows;
}

nlohmann::json timing_section(const CrosscheckOptions& o, bool& pass, double& worst) {
  say(o.json, fmt::format("4. per controlled step (impedance controller + dynamics + Euler update): median of {} "
                          "rounds of {} steps along the 3 s task, engines alternating",
                          o.repeats, o.timing_steps));
  say(o.json, fmt::format("   {:<28} {:>4} {:>10} {:>12} {:>14} {:>9}", "case", "DOF", "ours [us]", "MuJoCo [us]",
                          "mj_step [us]", "speed-up"));
  nlohmann::json rows = nlohmann::json::array();
  worst = std::numeric_limits<double>::infinity();
  for (const mujoco::TimingCase& c : mujoco::suite_timing_cases()) {
    const ResolvedTask r = resolve_preset_task(o.task, c.task, "fitted", c.target);
    const HeadToHead h = time_task(*r.task, thesis_optimum(c.task, "fitted", c.target).params_vector(), o.repeats,
                                   o.timing_steps);
    const double s = h.speedup().value_or(0.0);
    worst = std::min(worst, s);
    pass = pass && s >= mujoco::suite_tolerances.speedup_accept;
    nlohmann::json row = {{"case", c.name}, {"dof", r.model->nv}};
    add_timing(row, h);
    rows.push_back(row);
    say(o.json, fmt::format("   {:<28} {:>4} {:>10.2f} {:>12.2f} {:>14.2f} {:>8.2f}x", c.name, r.model->nv, h.us_ours,
                            h.us_mujoco.value_or(NAN), h.us_mj_step.value_or(NAN), s));
  }
  return rows;
}

}  // namespace

void run_crosscheck_suite(const CrosscheckOptions& o) {
  const double h = crosscheck_step(o.task.integrator);
  say(o.json, fmt::format("whip crosscheck --suite on {}; {}", cpu_model(), build_summary()));
  nlohmann::json j = {{"machine", cpu_model()}, {"build", build_summary()}, {"mujoco_version", mujoco::version()}};
  bool dyn = true, rel = true, task = true, speed = o.timing;
  double worst = 0.0;
  ProgressLine progress("crosscheck --suite: section", o.timing ? 4 : 3, !o.quiet);
  long done = 0;
  const auto section = [&](const char* key, const char* name, auto run) {
    progress.clear();  // redraw now, and never in the middle of the section's text
    progress.update(done, fmt::format("{} running", name));
    if (!o.json) progress.clear();
    j[key] = run();
    ++done;
  };
  section("dynamics", "dynamics", [&] { return dynamics_section(o, dyn); });
  section("release", "release study", [&] { return release_section(o, h, rel); });
  section("tasks", "thesis optima", [&] { return task_section(o, task); });
  if (o.timing) section("timing", "timing", [&] { return timing_section(o, speed, worst); });
  progress.clear();
  progress.update(done);
  progress.finish();
  j["acceptance"] = {{"dynamics_1e-9", dyn},
                     {"release_energy_1e-8", rel},
                     {"task_tip_1e-6_L_star_1e-5", task},
                     {"speedup_at_least_5", o.timing ? nlohmann::json(speed) : nlohmann::json(nullptr)},
                     {"speedup_goal_8",
                      o.timing ? nlohmann::json(worst >= mujoco::suite_tolerances.speedup_goal) : nlohmann::json(nullptr)}};
  const auto verdict = [](bool ok) { return ok ? "met" : "NOT met"; };
  std::string line = fmt::format("acceptance: qacc and M <= 1e-9 {}; release energy <= 1e-8 {}; tip <= 1e-6 m and L* <= 1e-5 m {}",
                                 verdict(dyn), verdict(rel), verdict(task));
  if (o.timing) line += fmt::format("; speed-up >= 5x {} (smallest {:.2f}x, goal 8x)", verdict(speed), worst);
  if (o.json)
    print_json(j);
  else
    fmt::print("{}\n", line);
  if (!dyn || !rel || !task || (o.timing && !speed)) throw CheckNotMet(line);  // exit code 5
}

}  // namespace whip::cli
#endif
