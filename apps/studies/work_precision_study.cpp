#include "apps/studies/work_precision_study.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "core/size_budget.hpp"

namespace whip::studies {
namespace {

bool is_cvode(const std::string& label) { return label.rfind("cvode", 0) == 0; }

void check_options(const WorkPrecisionStudyOptions& o) {
  o.c.validate();
  if (o.repeats < 1) throw InputError(fmt::format("repeats {}: expected an integer >= 1", o.repeats));
  if (!(o.atol_ratio > 0.0 && o.atol_ratio <= 1.0))
    throw InputError(fmt::format("atol ratio {}: expected 0 < ratio <= 1 (atol at most rtol)", o.atol_ratio));
  if (!(o.target > 0.0 && o.target <= 1.0)) throw InputError(fmt::format("target {}: expected 0 < x <= 1 m", o.target));
  if (!(o.baseline_dt > 0.0 && o.baseline_dt <= o.c.duration))
    throw InputError(fmt::format("baseline step {}: expected a step 0 < h <= the duration {}", o.baseline_dt,
                                 o.c.duration));
  if (!(o.reference_rtol > 0.0 && o.reference_rtol < 1.0))
    throw InputError(fmt::format("reference rtol {}: expected 0 < rtol < 1", o.reference_rtol));
  if (o.labels.empty()) throw InputError("the integrator list is empty: expected a list of integrators");
  const auto& all = work_precision_labels();
  for (const std::string& l : o.labels)
    if (std::find(all.begin(), all.end(), l) == all.end())
      throw InputError(fmt::format("integrator '{}': expected one of semi-implicit-euler, symplectic, rk4, "
                                   "cvode-bdf, cvode-adams",
                                   l));
}

// A fixed step must divide T: the schemes stop on the grid k h nearest T.
void check_step(double h, const char* what, double duration) {
  const double k = duration / h;
  if (!(h > 0.0) || !std::isfinite(h) || std::abs(k - std::round(k)) > 1e-9 * std::max(1.0, k))
    throw InputError(fmt::format("{} {}: expected a step > 0 that divides the duration {}", what, h, duration));
}

std::vector<WorkPrecisionConfig> configurations(const WorkPrecisionStudyOptions& o) {
  std::vector<WorkPrecisionConfig> configs;
  for (const std::string& l : o.labels) {
    if (is_cvode(l)) {
      for (double r : o.rtols) configs.push_back(work_precision_config(l, 0.0, r, o.atol_ratio * r));
      continue;
    }
    for (double h : o.dts.empty() ? default_work_precision_steps(l) : o.dts) {
      check_step(h, o.dts.empty() ? "default step" : "step", o.c.duration);
      configs.push_back(work_precision_config(l, h, 0, 0));
    }
  }
  return configs;
}

void summarise(const WorkPrecisionStudyOptions& o, WorkPrecisionStudyResult& r) {
  for (std::size_t i = 0; i < r.runs.size(); ++i)
    if (r.runs[i].config.label == "semi-implicit-euler" &&
        std::abs(r.runs[i].config.options.dt - o.baseline_dt) <= 1e-9 * o.baseline_dt)
      r.baseline = static_cast<int>(i);
  for (const std::string& l : o.labels) {
    const int i = cheapest_reaching(r.runs, l, o.target);
    r.cheapest.push_back(i);
    if (i >= 0 && (r.best < 0 || r.runs[static_cast<std::size_t>(i)].wall_s < r.runs[static_cast<std::size_t>(r.best)].wall_s))
      r.best = i;
  }
}

}  // namespace

const std::vector<std::string>& work_precision_labels() {
  static const std::vector<std::string> labels = {"semi-implicit-euler", "symplectic", "rk4", "cvode-bdf",
                                                  "cvode-adams"};
  return labels;
}

std::vector<double> default_work_precision_steps(const std::string& label) {
  if (label == "semi-implicit-euler")
    return {1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2e-5, 1e-5, 5e-6, 2e-6, 1e-6};
  if (label == "symplectic") return {2e-2, 1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2e-5, 1e-5};
  return {2e-2, 1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4};  // rk4
}

WorkPrecisionStudyResult run_work_precision_study(const WorkPrecisionStudyOptions& o,
                                                  const std::function<void(const WorkPrecisionRun&)>& on_run,
                                                  const std::function<void(const WorkPrecisionStudyResult&)>& on_reference) {
  check_options(o);
  check_step(o.reference_dt, "reference step", o.c.duration);
  const std::vector<WorkPrecisionConfig> configs = configurations(o);
  // The whole work before it starts (the size budget): the reference and every fixed step, N x steps each.
  double steps = static_cast<double>(checked_step_count(o.c.duration, o.reference_dt));
  for (const WorkPrecisionConfig& cfg : configs)
    if (cfg.options.kind != IntegratorKind::cvode) steps += static_cast<double>(checked_step_count(o.c.duration, cfg.options.dt));
  check_total_work(steps * o.c.nodes, fmt::format("the integrators' work over {} steps and the reference", configs.size()));
  const Model model = work_precision_model(o.c);
  WorkPrecisionStudyResult r;
  r.reference = run_work_precision(model, o.c, work_precision_config("rk4", o.reference_dt, 0, 0), 1);
  r.cross_check = run_work_precision(
      model, o.c, work_precision_config("cvode-adams", 0, o.reference_rtol, 1e-2 * o.reference_rtol), 1);
  if (!r.reference.ok) throw NumericalError("the reference run failed: " + r.reference.message);
  if (!r.cross_check.ok) throw NumericalError("the reference cross-check failed: " + r.cross_check.message);
  r.discrepancy = (r.reference.tip - r.cross_check.tip).norm();
  if (on_reference) on_reference(r);
  for (const WorkPrecisionConfig& cfg : configs) {
    WorkPrecisionRun run = run_work_precision(model, o.c, cfg, o.repeats);
    if (run.ok) run.tip_error = (run.tip - r.reference.tip).norm();
    if (on_run) on_run(run);
    r.runs.push_back(std::move(run));
  }
  summarise(o, r);
  return r;
}

void write_work_precision_csv(const std::string& path, const std::vector<WorkPrecisionRun>& runs) {
  OutputFile f(path);
  f << csv_provenance_line(make_provenance(command_line()));
  f << "integrator,dt,rtol,atol,status,steps,evaluations,newton_iterations,factorizations,wall_s,max_energy_error,"
       "max_energy_error_rel,max_energy_error_dynamic,tip_x,tip_y,tip_z,tip_error\n";
  for (const WorkPrecisionRun& r : runs) {
    const bool cv = r.config.options.kind == IntegratorKind::cvode;
    const auto num = [&](double x) { return r.ok ? fmt::format("{:.17g}", x) : std::string(); };
    f << fmt::format("{},{},{},{},{},{},{},{},{},{:.9g},{},{},{},{},{},{},{}\n", r.config.label,
                     cv ? std::string() : fmt::format("{:.17g}", r.config.options.dt),
                     cv ? fmt::format("{:.17g}", r.config.options.rtol) : std::string(),
                     cv ? fmt::format("{:.17g}", r.config.options.atol) : std::string(), r.ok ? "ok" : "failed",
                     r.stats.steps, r.stats.evaluations, r.stats.newton_iterations, r.stats.factorizations, r.wall_s,
                     num(r.max_energy_error), num(r.max_energy_error_rel), num(r.max_energy_error_dynamic),
                     num(r.tip.x()), num(r.tip.y()), num(r.tip.z()), num(r.tip_error));
  }
  f.commit();
}

}  // namespace whip::studies
