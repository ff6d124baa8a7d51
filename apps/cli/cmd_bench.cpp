// `whip bench`: the performance report. Per controlled step of the whip task
// (planar and spatial, N = 25, with the arm, at the thesis's optima), ours and
// MuJoCo's when built in, timed alternately; ABA ns/DOF over a range of N.
#include <cmath>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/bench_accuracy.hpp"
#include "apps/cli/bench_separate.hpp"
#include "apps/cli/commands.hpp"
#include "apps/cli/head_to_head.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/machine.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/progress.hpp"
#include "apps/cli/task_options.hpp"
#include "core/builders.hpp"
#include "core/error.hpp"
#include "core/size_budget.hpp"
#include "core/presets.hpp"
#include "optimize/thesis_data.hpp"
#include "apps/studies/engine_timing.hpp"

namespace whip::cli {
namespace {

struct BenchOptions {
  int repeats = 31;
  long steps = 1000;
  long aba_calls = 5000;
  std::string nodes = "5,10,25,50,100";
  bool json = false;
  bool quiet = false;
  std::string engine_alone;  // the child of the separate-process method (bench_separate.hpp)
};

nlohmann::json number_or_null(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); }

nlohmann::json step_rows(const BenchOptions& o, ProgressLine& progress, long& done) {
  nlohmann::json rows = nlohmann::json::array();
  for (const char* kind : {"planar", "spatial"}) {
    const ResolvedTask r = resolve_preset_task(TaskCliOptions{}, kind, "fitted", 1);
    const ThesisOptimum opt = thesis_optimum(kind, "fitted", 1);
    const HeadToHead h = time_task(*r.task, opt.params_vector(), o.repeats, o.steps);
    rows.push_back({{"case", fmt::format("{} fitted N=25 + arm (table {} optimum)", kind, opt.table)},
                    {"dof", r.model->nv},
                    {"step_us_ours", h.us_ours},
                    {"step_us_mujoco", number_or_null(h.us_mujoco)},
                    {"step_us_mj_step_alone", number_or_null(h.us_mj_step)},
                    {"speedup", number_or_null(h.speedup())}, {"method", "one process, engines alternating"}});
    progress.update(++done, fmt::format("{} step timed", kind));
  }
  return rows;
}

nlohmann::json aba_rows(const BenchOptions& o, const std::vector<int>& counts, ProgressLine& progress, long& done) {
  nlohmann::json rows = nlohmann::json::array();
  const WhipSpec fitted = preset("fitted").whip;
  for (const int n : counts) {
    nlohmann::json row = {{"nodes", n}};
    for (bool spatial : {false, true}) {
      WhipSpec w = fitted;  // the fitted whip's node, n times
      for (auto* per_node : {&w.length, &w.mass, &w.stiffness, &w.damping})
        per_node->assign(static_cast<std::size_t>(n), per_node->front());
      w.spatial = spatial;
      w.node_radius = spatial ? default_spatial_node_radius : 0.0;
      const Model model = build_model(w, spatial ? ArmKind::spatial : ArmKind::planar);
      const long calls = std::max(100L, o.aba_calls * 25 / n);
      row[spatial ? "spatial_dof" : "planar_dof"] = model.nv;
      row[spatial ? "spatial_ns_per_dof" : "planar_ns_per_dof"] = aba_ns_per_dof(model, o.repeats, calls);
    }
    rows.push_back(row);
    progress.update(++done, fmt::format("ABA N = {} timed", n));
  }
  return rows;
}

std::string cell(const nlohmann::json& x, const char* format_spec) {
  return x.is_null() ? std::string("n/a") : fmt::format(fmt::runtime(format_spec), x.get<double>());
}

void run_bench(const BenchOptions& o) {
  if (o.repeats < 1) throw InputError(fmt::format("--repeats {}: expected >= 1", o.repeats));
  if (o.steps < 1) throw InputError(fmt::format("--steps {}: expected >= 1", o.steps));
  // Both engines, both models (the spatial one has 54 DOF): the size budget's whole work.
  check_total_work(2.0 * 2.0 * 54.0 * static_cast<double>(o.repeats) * static_cast<double>(o.steps),
                   fmt::format("--repeats {} x --steps {}", o.repeats, o.steps));
  if (o.aba_calls < 1) throw InputError(fmt::format("--aba-calls {}: expected >= 1", o.aba_calls));
  if (!o.engine_alone.empty()) return fmt::print("{}\n", engine_alone_rows(o.engine_alone, o.repeats, o.steps).dump());
  const std::vector<int> counts = parse_node_counts(o.nodes, "--node-counts", 10000);
  ProgressLine progress("bench: row", 3 + static_cast<long>(counts.size()), !o.quiet);
  long done = 0;
  progress.update(0);
  const nlohmann::json steps = step_rows(o, progress, done);
  const nlohmann::json separate = separate_process_rows(o.repeats, o.steps);
  const nlohmann::json aba = aba_rows(o, counts, progress, done);
  const int accuracy_rounds = std::max(1, std::min(o.repeats, 5));  // whole 3 s evaluations: a few rounds
  const nlohmann::json accuracy = accuracy_cost_rows(accuracy_rounds);
  progress.update(++done, "converged task timed");
  progress.finish();
  if (o.json) {
    print_json(nlohmann::json{{"machine", cpu_model()}, {"build", build_summary()}, {"repeats", o.repeats},
                              {"steps", o.steps}, {"controlled_step", steps},
                              {"controlled_step_separate_process", separate}, {"aba", aba},
                              {"accuracy_cost", accuracy}});
    return;
  }
  fmt::print("machine: {}\nbuild:   {}\n\n", cpu_model(), build_summary());
  fmt::print("per controlled step (controller + dynamics + Euler update at h = 1e-4): median of {} rounds of {} "
             "steps along the 3 s task, engines alternating\n",
             o.repeats, o.steps);
  fmt::print("| case | DOF | whip [us] | MuJoCo [us] | mj_step alone [us] | speed-up |\n|---|---|---|---|---|---|\n");
  for (const auto& r : steps)
    fmt::print("| {} | {} | {:.2f} | {} | {} | {} |\n", r["case"].get<std::string>(), r["dof"].get<int>(),
               r["step_us_ours"].get<double>(), cell(r["step_us_mujoco"], "{:.2f}"),
               cell(r["step_us_mj_step_alone"], "{:.2f}"), cell(r["speedup"], "{:.2f}x"));
  print_separate_rows(separate);
  fmt::print("\nABA (forward dynamics) with the arm, fitted-whip nodes, ns per DOF\n");
  fmt::print("| N | planar DOF | planar ns/DOF | spatial DOF | spatial ns/DOF |\n|---|---|---|---|---|\n");
  for (const auto& r : aba)
    fmt::print("| {} | {} | {:.1f} | {} | {:.1f} |\n", r["nodes"].get<int>(), r["planar_dof"].get<int>(),
               r["planar_ns_per_dof"].get<double>(), r["spatial_dof"].get<int>(), r["spatial_ns_per_dof"].get<double>());
  print_accuracy_cost(accuracy, accuracy_rounds);
}

}  // namespace

void register_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand("bench", "Performance report: per-step cost against MuJoCo (when built in), ABA ns/DOF");
  sub->add_option("--repeats", o->repeats, "Timing rounds, engines alternating; the median is reported " + default_note(o->repeats));
  sub->add_option("--steps", o->steps, "Controlled steps per round; rounds go on along the 3 s task " + default_note(o->steps));
  sub->add_option("--aba-calls", o->aba_calls, "ABA calls per round at N = 25, scaled by 25/N " + default_note(o->aba_calls));
  sub->add_option("--node-counts", o->nodes, "Whip node counts N for the ABA table, LIST of N or A:B " + default_note(o->nodes))
      ->type_name("LIST");
  sub->add_option("--nodes-list", o->nodes)->group("");  // deprecated spelling of --node-counts, hidden
  sub->add_option("--engine-alone", o->engine_alone)->group("");  // the separate-process method's child, hidden
  add_json_flag(*sub, o->json, "{machine, build, steps, aba, ...}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_bench(*o); });
}

}  // namespace whip::cli
