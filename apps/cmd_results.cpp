// `whip results`: rerun the best known movement of every task x movement family
// (data/movements/best_known.json), print the results table (thesis, each
// family, the physical floor, the evaluations used) and, with --markdown FILE,
// write it between the <!-- results:begin --> / <!-- results:end --> markers of
// FILE (docs/results.md). --check fails (CheckNotMet: exit 5, "NOT met") when a rerun L* differs from
// the stored one by more than --tolerance (default 1e-9 m): the table is a
// regression test. --half-step also reruns each at h / 2.
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/task_options.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "optimize/best_known.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::cli {
namespace {

struct ResultsOptions {
  std::string markdown;
  bool check = false;
  bool half_step = false;
  bool json = false;
  double tolerance = 1e-9;
};

struct Row {
  BestKnown known;
  TaskEvaluation rerun, half;
  double floor = 0.0;
  double thesis = 0.0;
  bool half_done = false;
};

std::string task_label(const std::string& task, const std::string& whip, int target) {
  return task == "planar" ? fmt::format("planar {}", whip) : fmt::format("spatial T{}", target);
}

std::string tables_markdown(const std::vector<Row>& rows) {
  // Rows: tasks in the order of first appearance; columns: families.
  std::vector<std::string> tasks;
  std::map<std::string, std::map<std::string, const Row*>> cell;
  std::map<std::string, double> thesis, floor;
  for (const Row& r : rows) {
    const std::string t = task_label(r.known.task, r.known.whip, r.known.target);
    if (!cell.count(t)) tasks.push_back(t);
    cell[t][r.known.movement] = &r;
    thesis[t] = r.thesis;
    floor[t] = r.floor;
  }
  const std::vector<std::string> families = movement_family_names();
  std::ostringstream md;
  md << "| task | thesis | single | two | oscillation | floor | evaluations (single / two / oscillation) |\n";
  md << "|---|---|---|---|---|---|---|\n";
  for (const std::string& t : tasks) {
    double best = 1e300;
    for (const auto& [f, r] : cell[t]) best = std::min(best, r->rerun.L_star);
    md << fmt::format("| {} | {:.3f} |", t, thesis[t]);
    std::vector<std::string> evals;
    for (const std::string& f : families) {
      const auto it = cell[t].find(f);
      if (it == cell[t].end()) {
        md << " – |";
        evals.emplace_back("–");
        continue;
      }
      const double L = it->second->rerun.L_star;
      md << (L == best ? fmt::format(" **{:.5f}** |", L) : fmt::format(" {:.5f} |", L));
      evals.push_back(fmt::format("{}", it->second->known.evaluations));
    }
    md << fmt::format(" {:.3f} | {} |\n", floor[t], fmt::join(evals, " / "));
  }
  md << "\n| task | movement | L* [m] (step h = 1e-4 s) | L* between steps [m] | L* at h/2 [m] | found by |\n";
  md << "|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
    md << fmt::format("| {} | {} | {:.6f} | {:.6f} | {} | {} |\n", task_label(r.known.task, r.known.whip, r.known.target),
                      r.known.movement, r.rerun.L_star, r.rerun.L_star_continuous,
                      r.half_done ? fmt::format("{:.6f}", r.half.L_star) : fmt::format("{:.6f}", r.known.L_star_half_step),
                      r.known.method);
  return md.str();
}

void write_markdown(const std::string& path, const std::string& tables) {
  const std::string begin = "<!-- results:begin (written by whip results --markdown) -->", end = "<!-- results:end -->";
  std::string text;
  {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const auto a = text.find(begin), b = text.find(end);
  const std::string block = begin + "\n\n" + tables + "\n" + end;
  if (a != std::string::npos && b != std::string::npos && b > a)
    text = text.substr(0, a) + block + text.substr(b + end.size());
  else
    text += (text.empty() ? "" : "\n") + block + "\n";
  write_file(path, text);
}

void run_results(const ResultsOptions& o) {
  if (!(o.tolerance >= 0.0)) throw InputError(fmt::format("--tolerance {}: expected >= 0", o.tolerance));
  std::vector<Row> rows;
  int mismatches = 0;
  for (const BestKnown& k : best_known_results()) {
    TaskCliOptions base;
    base.movement = k.movement;
    const ResolvedTask r = resolve_preset_task(base, k.task, k.whip, k.target);
    Row row;
    row.known = k;
    row.rerun = r.task->evaluate(k.params_vector());
    const Vec3& target = r.task->options().target;
    row.floor = target.norm() - full_reach(*r.model);
    row.thesis = thesis_optimum(k.task, k.whip, k.target).L_star;
    if (o.half_step) {
      TaskOptions h = r.task->options();
      h.integrator.dt *= 0.5;
      row.half = WhipTask(*r.model, r.task->kind(), h).evaluate(k.params_vector());
      row.half_done = true;
    }
    const double diff = std::abs(row.rerun.L_star - k.L_star);
    const bool bad = !row.rerun.ok || !(diff <= o.tolerance);
    if (bad) ++mismatches;
    if (!o.json)
      fmt::print("{:<12} {:<11} L* = {:.9f} m (stored {:.9f}, diff {:.1e}){}  between steps {:.6f}{}\n",
                 task_label(k.task, k.whip, k.target), k.movement, row.rerun.L_star, k.L_star, diff, bad ? "  MISMATCH" : "",
                 row.rerun.L_star_continuous, row.half_done ? fmt::format("  h/2 {:.6f}", row.half.L_star) : "");
    rows.push_back(std::move(row));
  }
  const std::string tables = tables_markdown(rows);
  if (o.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const Row& r : rows)
      j.push_back({{"task", r.known.task},
                   {"whip", r.known.whip},
                   {"target", r.known.target},
                   {"movement", r.known.movement},
                   {"L_star", r.rerun.L_star},
                   {"L_star_stored", r.known.L_star},
                   {"L_star_continuous", r.rerun.L_star_continuous},
                   {"L_star_half_step", r.half_done ? nlohmann::json(r.half.L_star) : nlohmann::json(nullptr)},
                   {"thesis", r.thesis},
                   {"floor", r.floor},
                   {"evaluations", r.known.evaluations},
                   {"method", r.known.method}});
    fmt::print("{}\n", nlohmann::json{{"results", j}, {"mismatches", mismatches}}.dump());
  } else {
    fmt::print("\n{}", tables);
  }
  if (!o.markdown.empty()) write_markdown(o.markdown, tables);
  if (o.check && mismatches > 0)
    throw CheckNotMet(fmt::format("{} of {} best known results do not reproduce to {} m", mismatches, rows.size(),
                                  o.tolerance));
}

}  // namespace

void register_results(CLI::App& app) {
  auto o = std::make_shared<ResultsOptions>();
  CLI::App* sub =
      app.add_subcommand("results", "Rerun the best known movement of every task x movement family: the results table");
  sub->add_option("--markdown", o->markdown, "Write the tables into FILE between its results markers (docs/results.md)")
      ->type_name("FILE");
  sub->add_flag("--check", o->check, "Exit 5 (NOT met) when a rerun L* differs from data/movements/best_known.json");
  sub->add_option("--tolerance", o->tolerance, "Tolerance of --check [m] (default 1e-9)");
  sub->add_flag("--half-step", o->half_step, "Also rerun each movement at h / 2 (the step sensitivity of L*)");
  sub->add_flag("--json", o->json, "Print one JSON object {results: [...], mismatches}");
  sub->callback([o] { run_results(*o); });
}

}  // namespace whip::cli
