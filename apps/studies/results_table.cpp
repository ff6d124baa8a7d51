#include "apps/studies/results_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "apps/studies/task_study.hpp"
#include "core/error.hpp"
#include "core/io/output_file.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::studies {

std::string task_label(const BestKnown& k) {
  return k.task == "planar" ? fmt::format("planar {}", k.whip) : fmt::format("spatial T{}", k.target);
}

namespace {

// Tables 7.3, 7.5 and 8.2 have no optimum for the authors' targets 4-6.
bool has_thesis_optimum(const BestKnown& k) {
  for (const ThesisOptimum& o : thesis_optima())
    if (o.task == k.task && o.whip == k.whip && o.target == k.target) return true;
  return false;
}

}  // namespace

ResultsTable reproduce_best_known(bool half_step, double tolerance) {
  if (!(tolerance >= 0.0)) throw InputError(fmt::format("tolerance {}: expected >= 0", tolerance));
  ResultsTable table;
  for (const BestKnown& k : best_known_results()) {
    TaskSetupOptions base;
    base.movement = parse_movement_family(k.movement);
    if (k.converged) base.accuracy = TaskAccuracy::converged;  // its L_star is the converged task's
    const TaskSetup s = make_preset_task(base, parse_task_kind(k.task), k.whip, k.target);
    ResultsRow row;
    row.known = k;
    row.rerun = s.task->evaluate(k.params_vector());
    // L* >= max(0, |target| - full reach): the authors' targets 4-6 sit at full reach (floor 0).
    row.floor = std::max(0.0, s.task->options().target.norm() - full_reach(*s.model));
    row.thesis = has_thesis_optimum(k) ? thesis_optimum(k.task, k.whip, k.target).L_star : std::nan("");
    if (half_step) {
      TaskOptions h = s.task->options();
      h.integrator.dt *= 0.5;
      row.half = WhipTask(*s.model, s.task->kind(), h).evaluate(k.params_vector());
      row.half_done = true;
    }
    // A converged entry must also agree with CVODE (its independent evidence) within converged_tolerance.
    row.cvode_miss = k.converged && !(std::abs(row.rerun.L_star - k.L_star_cvode) <= converged_tolerance);
    row.mismatch = !row.rerun.ok || !(std::abs(row.rerun.L_star - k.L_star) <= tolerance) || row.cvode_miss;
    if (row.mismatch) ++table.mismatches;
    table.rows.push_back(std::move(row));
  }
  return table;
}

namespace {

// Rows: tasks in the order of first appearance; columns: families.
std::string family_table(const ResultsTable& table) {
  std::vector<std::string> tasks;
  std::map<std::string, std::map<std::string, const ResultsRow*>> cell;
  std::map<std::string, double> thesis, floor;
  for (const ResultsRow& r : table.rows) {
    if (r.known.converged) continue;  // the thesis setting's table; converged entries are in the others
    const std::string t = task_label(r.known);
    if (!cell.count(t)) tasks.push_back(t);
    cell[t][r.known.movement] = &r;
    thesis[t] = r.thesis;
    floor[t] = r.floor;
  }
  std::ostringstream md;
  md << "| task | thesis | single | two | oscillation | floor | evaluations (single / two / oscillation) |\n";
  md << "|---|---|---|---|---|---|---|\n";
  for (const std::string& t : tasks) {
    double best = 1e300;
    for (const auto& [f, r] : cell[t]) best = std::min(best, r->rerun.L_star);
    md << (std::isnan(thesis[t]) ? fmt::format("| {} | – |", t) : fmt::format("| {} | {:.3f} |", t, thesis[t]));
    std::vector<std::string> evals;
    for (const std::string& f : movement_family_names()) {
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
  return md.str();
}

std::string cell(double x) { return std::isnan(x) ? std::string("–") : fmt::format("{:.5f}", x); }

// The verification columns (scripts/verify-best-known.py): the same movement
// under CVODE, the converged task, node spheres of r = 0.02 and MuJoCo with contacts.
std::string verification_table(const ResultsTable& table) {
  std::ostringstream md;
  md << "\n| task | movement | L* thesis setting | L* CVODE | CVODE − thesis [mm] | L* converged | L* r = 0.01 "
        "| L* r = 0.02 | L* MuJoCo, contacts | converged |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ResultsRow& r : table.rows) {
    const BestKnown& k = r.known;
    const double thesis_setting = k.converged ? std::nan("") : r.rerun.L_star;
    const double diff = std::isnan(thesis_setting) ? std::nan("") : 1e3 * (k.L_star_cvode - thesis_setting);
    md << fmt::format("| {} | {}{} | {} | {} | {} | {} | {} | {} | {} | {} |\n", task_label(k), k.movement,
                      k.converged ? " (re-optimised, converged)" : "",
                      cell(thesis_setting), cell(k.L_star_cvode),
                      std::isnan(diff) ? std::string("–") : fmt::format("{:+.2f}", diff), cell(k.L_star_converged),
                      cell(k.L_star_r001), cell(k.L_star_r002), cell(k.L_star_mujoco_contacts), k.converged ? "yes" : "no");
  }
  return md.str();
}

}  // namespace

std::string results_markdown(const ResultsTable& table) {
  std::ostringstream md;
  md << family_table(table);
  md << "\n| task | movement | L* [m] (step h = 1e-4 s) | L* between steps [m] | L* at h/2 [m] | found by |\n";
  md << "|---|---|---|---|---|---|\n";
  for (const ResultsRow& r : table.rows) {
    if (r.known.converged) continue;  // not at h = 1e-4: the third table has them
    md << fmt::format("| {} | {} | {:.6f} | {:.6f} | {:.6f} | {} |\n", task_label(r.known), r.known.movement,
                      r.rerun.L_star, r.rerun.L_star_continuous,
                      r.half_done ? r.half.L_star : r.known.L_star_half_step, r.known.method);
  }
  md << verification_table(table);
  return md.str();
}

void write_results_markdown(const std::string& path, const std::string& tables) {
  const std::string begin = "<!-- results:begin (written by whip results) -->", end = "<!-- results:end -->";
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

}  // namespace whip::studies
