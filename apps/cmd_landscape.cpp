// `whip landscape`: the robustness analysis of thesis §7.5. From an
// optimisation's evaluations.csv (or table 7.4, embedded), the statistics of
// table 7.4 for the samples with L < 0.05 m; then L* on the 2-D grid over the
// two parameters with the highest standard deviation, the others at their
// mean (figure 7-12), optionally for several whip damping values (figure 7-13).
// Or (any task, e.g. the spatial one, which has no table 7.4) a slice through a
// given point: --around LIST|thesis --vary NAME,NAME --half-width W.
// The grid runs on a thread pool; its values do not depend on the thread count.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <mutex>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/list_parse.hpp"
#include "apps/progress.hpp"
#include "apps/task_options.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/provenance.hpp"
#include "optimize/landscape.hpp"
#include "optimize/parallel.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::cli {
namespace {

// Figure 7-13's sweep (the thesis does not give its values).
const std::vector<double> default_damping_sweep = {0.005, 0.001, 0.0005, 0.0001};

struct LandscapeCliOptions {
  TaskCliOptions task;
  std::string from;    // evaluations.csv or its directory
  std::string ranges;  // "thesis" or a JSON file
  std::string around;  // a slice centre: LIST or "thesis" (table 8.2)
  std::string vary;    // the slice's two parameter names
  double half_width = 0.1;
  double threshold = 0.05;
  double step = 0.01;
  int threads = 0;
  std::string damping_values;
  bool damping_sweep = false;
  std::string out;
  bool stats_only = false;
  bool json = false;
  bool quiet = false;
};

SampleStatistics load_statistics(const LandscapeCliOptions& o) {
  if (o.from.empty() == o.ranges.empty())
    throw InputError(
        "expected exactly one of --from FILE (an evaluations.csv), --ranges thesis|FILE.json and --around LIST|thesis");
  if (!o.from.empty()) {
    std::filesystem::path path = o.from;
    if (std::filesystem::is_directory(path)) path /= "evaluations.csv";
    return sample_statistics(read_evaluations_csv(path.string()), o.threshold);
  }
  if (o.ranges == "thesis") return thesis_table_7_4();
  std::ifstream in(o.ranges);
  if (!in) throw InputError(fmt::format("--ranges '{}' cannot be read: expected 'thesis' or a JSON file", o.ranges));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_statistics_json(ss.str(), fmt::format("'{}'", o.ranges));
}

nlohmann::json statistics_json(const SampleStatistics& s) {
  auto column = [&](double ParameterStatistics::*field) {
    std::vector<double> v;
    for (const auto& p : s.parameters) v.push_back(p.*field);
    return v;
  };
  auto finite_or_null = [](const std::vector<double>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
    return a;
  };
  return {{"source", s.source},
          {"samples", s.samples},
          {"threshold", s.threshold},
          {"parameters", s.names},
          {"mean", column(&ParameterStatistics::mean)},
          {"std", column(&ParameterStatistics::std)},
          {"max", column(&ParameterStatistics::max)},
          {"min", column(&ParameterStatistics::min)},
          {"cov", finite_or_null(column(&ParameterStatistics::cov))},
          {"se", finite_or_null(column(&ParameterStatistics::se))}};
}

void print_statistics(const SampleStatistics& s) {
  fmt::print("statistics ({}):\n", s.source);
  fmt::print("  {:<8}", "");
  for (const auto& n : s.names) fmt::print("{:>10}", n);
  fmt::print("\n");
  const std::pair<const char*, double ParameterStatistics::*> rows[] = {
      {"Mean", &ParameterStatistics::mean}, {"Std.", &ParameterStatistics::std}, {"Max", &ParameterStatistics::max},
      {"Min", &ParameterStatistics::min},   {"C.O.V.", &ParameterStatistics::cov}, {"S.E.", &ParameterStatistics::se}};
  for (const auto& [label, field] : rows) {
    fmt::print("  {:<8}", label);
    for (const auto& p : s.parameters) {
      const double v = p.*field;
      if (std::isfinite(v))
        fmt::print("{:>10.4f}", v);
      else
        fmt::print("{:>10}", "-");
    }
    fmt::print("\n");
  }
}

// The whip damping the resolved model has (its last node's; the handle joint is free).
double model_damping(const ModelOptions& mo) {
  ModelOptions m = mo;
  if (!m.preset && !m.model_file && !m.nodes) m.preset = "fitted";
  const ModelConfig c = resolve_model(m);
  return c.whip.damping.empty() ? 0.0 : c.whip.damping.back();
}

int parameter_index(const std::vector<std::string>& names, const std::string& name, TaskKind kind) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw InputError(fmt::format("--vary parameter '{}' is unknown: the {} task has {}", name, to_string(kind),
                                 fmt::join(names, ", ")));
  return static_cast<int>(it - names.begin());
}

// --around LIST|thesis --vary A,B --half-width W: the slice through that point.
LandscapeGrid slice_grid(const LandscapeCliOptions& o, TaskKind kind, const std::vector<std::string>& names) {
  if (!o.from.empty() || !o.ranges.empty())
    throw InputError("--around with --from or --ranges: expected exactly one of them");
  const int n = task_parameter_count(kind);
  Eigen::VectorXd centre;
  if (o.around == "thesis") {
    if (kind != TaskKind::spatial || !o.task.target.empty())
      throw InputError("--around thesis: expected --task spatial with --target-index 1|2|3 (table 8.2), not --target");
    centre = thesis_spatial_optimum(o.task.target_index).params_vector();
  } else {
    centre = parse_vector(o.around, "--around", n, fmt::format("{} task parameters", to_string(kind)));
  }
  std::vector<std::string> pair;
  std::stringstream ss(o.vary);
  for (std::string item; std::getline(ss, item, ',');) pair.push_back(item);
  if (pair.size() != 2 || pair[0] == pair[1])
    throw InputError(fmt::format("--vary '{}': expected two different parameter names, e.g. phi_1f,D", o.vary));
  int a = parameter_index(names, pair[0], kind), b = parameter_index(names, pair[1], kind);
  if (a > b) std::swap(a, b);
  Eigen::VectorXd lower, upper;
  task_bounds(kind, lower, upper);
  return make_slice_grid(centre, a, b, o.half_width, o.step, lower, upper);
}

void run_landscape(LandscapeCliOptions o) {
  const TaskKind kind = parse_task_kind(o.task.task);
  const bool slice = !o.around.empty();
  // Table 7.4 is the short whip's: default to it (the spatial task: the fitted whip).
  if (kind == TaskKind::planar && !slice && !o.task.model.preset && !o.task.model.model_file && !o.task.model.nodes)
    o.task.model.preset = "short";
  if (!o.task.model.preset && !o.task.model.model_file && !o.task.model.nodes) o.task.model.preset = "fitted";
  if (o.threads < 0) throw InputError(fmt::format("--threads {}: expected >= 1 (or 0 for all cores)", o.threads));
  const int threads = o.threads == 0 ? hardware_threads() : o.threads;
  const std::vector<std::string> names = task_parameter_names(kind);
  if (!slice && !o.vary.empty())
    throw InputError("--vary without --around: expected --around LIST|thesis for a slice");

  SampleStatistics stats;
  if (!slice) {
    stats = load_statistics(o);
    if (stats.names != names)
      throw InputError(fmt::format("the statistics' parameters are {}: the {} task has {}",
                                   fmt::join(stats.names, ", "), to_string(kind), fmt::join(names, ", ")));
  }

  std::vector<double> dampings;
  if (!o.damping_values.empty() && o.damping_sweep)
    throw InputError("--damping-values and --damping-sweep both given: expected at most one of them");
  if (o.damping_sweep) dampings = default_damping_sweep;
  if (!o.damping_values.empty()) {
    dampings = parse_list(o.damping_values, "--damping-values");
    for (double b : dampings)
      if (!(b >= 0.0)) throw InputError(fmt::format("--damping-values item {}: expected a damping >= 0", b));
  }
  if (!dampings.empty() && o.task.model.damping)
    throw InputError("--damping with --damping-values or --damping-sweep: expected only one way to set the damping");

  nlohmann::json out_json;
  if (!slice) {
    out_json["statistics"] = statistics_json(stats);
    if (!o.json) print_statistics(stats);
  }
  if (o.stats_only) {
    if (slice) throw InputError("--stats-only with --around: expected --from or --ranges (a slice has no statistics)");
    if (o.json) fmt::print("{}\n", out_json.dump());
    return;
  }

  const LandscapeGrid grid = slice ? slice_grid(o, kind, names) : make_landscape_grid(stats, o.step);
  const std::string& name_a = names[static_cast<std::size_t>(grid.axis_a)];
  const std::string& name_b = names[static_cast<std::size_t>(grid.axis_b)];
  nlohmann::json fixed = nlohmann::json::object();
  for (int i = 0; i < grid.base.size(); ++i)
    if (i != grid.axis_a && i != grid.axis_b) fixed[names[static_cast<std::size_t>(i)]] = grid.base[i];
  out_json["grid"] = {{"param_a", name_a},
                      {"param_b", name_b},
                      {"n_a", grid.a.size()},
                      {"n_b", grid.b.size()},
                      {"points", grid.size()},
                      {"step", o.step},
                      {"a_range", {grid.a.front(), grid.a.back()}},
                      {"b_range", {grid.b.front(), grid.b.back()}},
                      {"fixed", fixed}};
  if (!o.json) {
    fmt::print("grid: {} x {} = {} points, {} in [{:.4f}, {:.4f}] x {} in [{:.4f}, {:.4f}] in steps of {:g}\n",
               grid.a.size(), grid.b.size(), grid.size(), name_a, grid.a.front(), grid.a.back(), name_b,
               grid.b.front(), grid.b.back(), o.step);
    std::vector<std::string> f;
    for (const auto& [k, v] : fixed.items()) f.push_back(fmt::format("{} = {:.4f}", k, v.get<double>()));
    fmt::print("held at the {}: {}\n", slice ? "centre" : "mean", fmt::join(f, ", "));
  }

  std::optional<OutputFile> csv;
  if (!o.out.empty()) {
    const std::filesystem::path p = o.out;
    if (p.has_parent_path()) create_output_folder(p.parent_path());
    csv.emplace(p, OutputFile::Mode::log);
    csv->record(csv_provenance_line(make_provenance(command_line())) +
                fmt::format("damping,{},{},L,t_star,ok\n", name_a, name_b));
  }

  const bool sweep = !dampings.empty();
  if (!sweep) dampings.push_back(model_damping(o.task.model));
  out_json["runs"] = nlohmann::json::array();
  for (double b : dampings) {
    TaskCliOptions to = o.task;
    if (sweep) to.model.damping = b;
    const ResolvedTask r = resolve_task(to);
    ProgressLine progress(fmt::format("landscape b = {:g}: point", b), static_cast<long>(grid.size()), !o.quiet, 500);
    const LandscapeResult res = evaluate_landscape(*r.task, grid, threads,
                                                   [&](std::size_t done) { progress.update(static_cast<long>(done)); });
    progress.finish();
    double sum = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < res.L.size(); ++k) {
      if (!res.ok[k]) continue;
      sum += res.L[k];
      worst = std::max(worst, res.L[k]);
    }
    const auto ok_count = static_cast<double>(res.L.size()) - res.failed;
    const Eigen::VectorXd best = grid.point(res.argmin);
    if (csv) {
      for (std::size_t k = 0; k < res.L.size(); ++k)
        *csv << fmt::format("{:g},{:.17g},{:.17g},{:.17g},{:.6f},{}\n", b, grid.a[k / grid.b.size()],
                           grid.b[k % grid.b.size()], res.L[k], res.t_star[k], res.ok[k] ? 1 : 0);
      csv->flush();
    }
    const double per_eval = res.wall_s * threads / static_cast<double>(std::max<std::size_t>(1, res.L.size()));
    out_json["runs"].push_back({{"damping", b},
                                {"model", r.model_description},
                                {"L_min", res.L[res.argmin]},
                                {"argmin", {{name_a, best[grid.axis_a]}, {name_b, best[grid.axis_b]}}},
                                {"L_max", worst},
                                {"L_mean", ok_count > 0 ? sum / ok_count : 0.0},
                                {"failed", res.failed},
                                {"wall_s", res.wall_s},
                                {"evaluations_per_s", static_cast<double>(res.L.size()) / std::max(1e-9, res.wall_s)},
                                {"thread_seconds_per_evaluation", per_eval}});
    if (!o.json)
      fmt::print("b = {:<7g} L* min {:.6f} m at ({} = {:.4f}, {} = {:.4f}), max {:.6f}, mean {:.6f}, {} failed; "
                 "{:.1f} s wall on {} threads ({:.4f} s per evaluation per thread)\n",
                 b, res.L[res.argmin], name_a, best[grid.axis_a], name_b, best[grid.axis_b], worst,
                 ok_count > 0 ? sum / ok_count : 0.0, res.failed, res.wall_s, threads, per_eval);
  }
  if (csv) csv->commit();
  out_json["threads"] = threads;
  out_json["csv"] = o.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.out);
  if (o.json) fmt::print("{}\n", out_json.dump());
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
  sub->add_option("--half-width", o->half_width,
                  "The slice's half-width about --around [rad or s], clipped to the task's bounds (default 0.1)");
  sub->add_option("--threshold", o->threshold, "Keep the evaluations with L below this [m] (default 0.05)");
  sub->add_option("--step", o->step, "Grid step [rad or s] (default 0.01: 41 x 82 points with table 7.4)");
  sub->add_option("--threads", o->threads, "Worker threads (default 0: all cores)");
  sub->add_option("--damping-values", o->damping_values,
                  "Re-run the grid for each whip damping b in LIST (figure 7-13), e.g. 0.005,0.001,0.0005,0.0001")
      ->type_name("LIST");
  sub->add_flag("--damping-sweep", o->damping_sweep, "Same as --damping-values 0.005,0.001,0.0005,0.0001");
  sub->add_option("--out", o->out, "Write the grid CSV: damping,<param_a>,<param_b>,L,t_star,ok")
      ->type_name("FILE.csv");
  sub->add_flag("--stats-only", o->stats_only, "Print the statistics only; no grid");
  sub->add_flag("--quiet", o->quiet, "No progress line");
  sub->add_flag("--json", o->json, "Print one JSON object {statistics, grid, runs, threads, csv}");
  sub->callback([o] { run_landscape(*o); });
}

}  // namespace whip::cli
