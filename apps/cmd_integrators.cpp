// `whip integrators`: the work-precision study. Chapter 4's release case (a
// lossless N-node chain on a fixed pivot released at an angle, N = 10 to T = 3 s
// by default) integrated by every scheme at several step sizes (CVODE:
// tolerances). Reports wall time, right-hand-side evaluations, the maximum
// energy error and the tip-position error at T against a converged reference
// (RK4 at a tiny step, cross-checked against CVODE Adams at rtol 1e-13), as a
// table, --json and a CSV (--out); apps/plots/plot_work_precision.py draws it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/list_parse.hpp"
#include "apps/model_options.hpp"
#include "apps/number_option.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/provenance.hpp"
#include "integrators/work_precision.hpp"

namespace whip::cli {
namespace {

const std::vector<std::string> all_labels = {"semi-implicit-euler", "symplectic", "rk4", "cvode-bdf", "cvode-adams"};

struct IntegratorsOptions {
  WorkPrecisionCase c;
  std::string labels = "semi-implicit-euler,symplectic,rk4,cvode-bdf,cvode-adams";
  std::string dts, rtols;
  double atol_ratio = 1e-2;
  double reference_dt = 1e-5;
  double reference_rtol = 1e-13;
  double target = 1e-6;
  double baseline_dt = 1e-4;
  int repeats = 3;
  std::string out;
  bool json = false;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

// Per-scheme default steps: 1-2-5 sequences that divide T = 3 s.
std::vector<double> default_steps(const std::string& label) {
  if (label == "semi-implicit-euler")
    return {1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2e-5, 1e-5, 5e-6, 2e-6, 1e-6};
  if (label == "symplectic") return {2e-2, 1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2e-5, 1e-5};
  return {2e-2, 1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4};  // rk4
}

bool is_cvode(const std::string& label) { return label.rfind("cvode", 0) == 0; }

std::string setting(const WorkPrecisionConfig& c) {
  return c.options.kind == IntegratorKind::cvode ? fmt::format("rtol {:.0e}", c.options.rtol)
                                                 : fmt::format("h {:.0e}", c.options.dt);
}

nlohmann::json run_json(const WorkPrecisionRun& r) {
  const bool cv = r.config.options.kind == IntegratorKind::cvode;
  nlohmann::json j = {{"integrator", r.config.label},
                      {"status", r.ok ? "ok" : "failed"},
                      {"steps", r.stats.steps},
                      {"evaluations", r.stats.evaluations},
                      {"newton_iterations", r.stats.newton_iterations},
                      {"factorizations", r.stats.factorizations},
                      {"wall_s", r.wall_s},
                      {"repeats", r.repeats}};
  if (cv) {
    j["rtol"] = r.config.options.rtol;
    j["atol"] = r.config.options.atol;
  } else {
    j["dt"] = r.config.options.dt;
  }
  if (r.ok) {
    j["max_energy_error"] = r.max_energy_error;
    j["max_energy_error_rel"] = r.max_energy_error_rel;
    j["max_energy_error_dynamic"] = r.max_energy_error_dynamic;
    j["tip"] = {r.tip.x(), r.tip.y(), r.tip.z()};
    j["tip_error"] = r.tip_error;
  } else {
    j["message"] = r.message;
  }
  return j;
}

void write_csv(const std::string& path, const std::vector<WorkPrecisionRun>& runs) {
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

void run_integrators(const IntegratorsOptions& o) {
  const WorkPrecisionCase& c = o.c;
  c.validate();
  if (c.nodes > max_nodes) throw InputError(fmt::format("--nodes {}: expected at most {}", c.nodes, max_nodes));
  if (o.repeats < 1) throw InputError(fmt::format("--repeats {}: expected an integer >= 1", o.repeats));
  if (!(o.atol_ratio > 0.0)) throw InputError(fmt::format("--atol-ratio {}: expected a number > 0", o.atol_ratio));
  if (!(o.target > 0.0)) throw InputError(fmt::format("--target {}: expected a number > 0", o.target));
  const std::vector<std::string> labels = split(o.labels);
  if (labels.empty()) throw InputError("--integrators is empty: expected a comma-separated list of integrators");
  for (const std::string& l : labels)
    if (std::find(all_labels.begin(), all_labels.end(), l) == all_labels.end())
      throw InputError(fmt::format("--integrators item '{}': expected one of semi-implicit-euler, symplectic, rk4, "
                                   "cvode-bdf, cvode-adams",
                                   l));
  const std::vector<double> dts = o.dts.empty() ? std::vector<double>{} : parse_list(o.dts, "--dts");
  const std::vector<double> rtols = o.rtols.empty() ? std::vector<double>{1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9,
                                                                           1e-10, 1e-11, 1e-12}
                                                    : parse_list(o.rtols, "--rtols");
  // A fixed step must divide T: the schemes stop on the grid k h nearest T.
  const auto check_step = [&](double h, const char* what) {
    const double k = c.duration / h;
    if (!(h > 0.0) || !std::isfinite(h) || std::abs(k - std::round(k)) > 1e-9 * std::max(1.0, k))
      throw InputError(fmt::format("{} {}: expected a step > 0 that divides --duration {}", what, h, c.duration));
  };
  check_step(o.reference_dt, "--reference-dt");
  std::vector<WorkPrecisionConfig> configs;
  for (const std::string& l : labels) {
    if (is_cvode(l)) {
      for (double r : rtols) configs.push_back(work_precision_config(l, 0.0, r, o.atol_ratio * r));
    } else {
      for (double h : dts.empty() ? default_steps(l) : dts) {
        check_step(h, dts.empty() ? "default step" : "--dts item");
        configs.push_back(work_precision_config(l, h, 0, 0));
      }
    }
  }
  const Model model = work_precision_model(c);

  // The reference and its cross-check.
  const WorkPrecisionRun ref = run_work_precision(model, c, work_precision_config("rk4", o.reference_dt, 0, 0), 1);
  const WorkPrecisionRun check = run_work_precision(
      model, c, work_precision_config("cvode-adams", 0, o.reference_rtol, 1e-2 * o.reference_rtol), 1);
  if (!ref.ok) throw NumericalError("the reference run failed: " + ref.message);
  if (!check.ok) throw NumericalError("the reference cross-check failed: " + check.message);
  const double discrepancy = (ref.tip - check.tip).norm();

  if (!o.json) {
    fmt::print("release case: N = {}, l = {} m, m = {} kg, k = {}, b = {}, angle {} rad, T = {} s; energy sampled at "
               "{} Hz\n",
               c.nodes, c.length, c.mass, c.stiffness, c.damping, c.angle, c.duration, c.sample_rate);
    fmt::print("reference: rk4 h {:.0e}, tip ({:.12f}, {:.12f}, {:.12f}) m; cross-check cvode-adams rtol {:.0e}: "
               "|difference| {:.2e} m\n",
               o.reference_dt, ref.tip.x(), ref.tip.y(), ref.tip.z(), o.reference_rtol, discrepancy);
    if (discrepancy > 0.1 * o.target)
      fmt::print("warning: the reference and its cross-check differ by more than a tenth of the target {:.0e} m\n",
                 o.target);
    fmt::print("{:<20} {:>10} {:>9} {:>10} {:>8} {:>10} {:>12} {:>12} {:>11}\n", "integrator", "h / rtol", "steps",
               "evals", "newton", "wall [ms]", "max|dE| [J]", "max|dE|/|E0|", "tip err [m]");
  }
  std::vector<WorkPrecisionRun> runs;
  for (const WorkPrecisionConfig& cfg : configs) {
    WorkPrecisionRun r = run_work_precision(model, c, cfg, o.repeats);
    if (r.ok) r.tip_error = (r.tip - ref.tip).norm();
    if (!o.json) {
      if (r.ok)
        fmt::print("{:<20} {:>10} {:>9} {:>10} {:>8} {:>10.3f} {:>12.3e} {:>12.3e} {:>11.3e}\n", cfg.label,
                   setting(cfg), r.stats.steps, r.stats.evaluations, r.stats.newton_iterations, 1e3 * r.wall_s,
                   r.max_energy_error, r.max_energy_error_rel, r.tip_error);
      else
        fmt::print("{:<20} {:>10} failed: {}\n", cfg.label, setting(cfg), r.message);
      std::fflush(stdout);
    }
    runs.push_back(std::move(r));
  }
  if (!o.out.empty()) write_csv(o.out, runs);

  // The cheapest run per scheme reaching the target, and the baseline.
  int baseline = -1;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (runs[i].config.label == "semi-implicit-euler" &&
        std::abs(runs[i].config.options.dt - o.baseline_dt) <= 1e-9 * o.baseline_dt)
      baseline = static_cast<int>(i);
  nlohmann::json cheapest = nlohmann::json::array();
  int overall = -1;
  for (const std::string& l : labels) {
    const int i = cheapest_reaching(runs, l, o.target);
    nlohmann::json e = {{"integrator", l}};
    if (i >= 0) {
      e["run"] = run_json(runs[static_cast<std::size_t>(i)]);
      if (overall < 0 || runs[static_cast<std::size_t>(i)].wall_s < runs[static_cast<std::size_t>(overall)].wall_s)
        overall = i;
    } else {
      e["run"] = nullptr;
    }
    cheapest.push_back(e);
  }

  if (o.json) {
    nlohmann::json j = {
        {"case",
         {{"nodes", c.nodes}, {"length", c.length}, {"mass", c.mass}, {"stiffness", c.stiffness},
          {"damping", c.damping}, {"angle", c.angle}, {"duration", c.duration}, {"sample_rate", c.sample_rate}}},
        {"reference",
         {{"integrator", "rk4"},
          {"dt", o.reference_dt},
          {"tip", {ref.tip.x(), ref.tip.y(), ref.tip.z()}},
          {"wall_s", ref.wall_s},
          {"cross_check",
           {{"integrator", "cvode-adams"},
            {"rtol", o.reference_rtol},
            {"atol", 1e-2 * o.reference_rtol},
            {"tip", {check.tip.x(), check.tip.y(), check.tip.z()}},
            {"distance", discrepancy}}}}},
        {"target", o.target},
        {"runs", nlohmann::json::array()},
        {"cheapest", cheapest}};
    for (const WorkPrecisionRun& r : runs) j["runs"].push_back(run_json(r));
    j["baseline"] = baseline >= 0 ? run_json(runs[static_cast<std::size_t>(baseline)]) : nlohmann::json(nullptr);
    j["best"] = overall >= 0 ? nlohmann::json(runs[static_cast<std::size_t>(overall)].config.label) : nlohmann::json(nullptr);
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("\ntip error <= {:.0e} m at T = {} s, the cheapest run of each integrator (by wall time):\n", o.target,
             c.duration);
  for (const std::string& l : labels) {
    const int i = cheapest_reaching(runs, l, o.target);
    if (i < 0) {
      fmt::print("  {:<20} none of its runs\n", l);
      continue;
    }
    const WorkPrecisionRun& r = runs[static_cast<std::size_t>(i)];
    fmt::print("  {:<20} {:>10}: {:.3f} ms, {} evaluations, tip error {:.2e} m{}\n", l, setting(r.config),
               1e3 * r.wall_s, r.stats.evaluations, r.tip_error, i == overall ? "  <- cheapest" : "");
  }
  if (baseline >= 0) {
    const WorkPrecisionRun& b = runs[static_cast<std::size_t>(baseline)];
    fmt::print("baseline semi-implicit-euler h {:.0e}: {:.3f} ms, {} evaluations, tip error {:.2e} m", o.baseline_dt,
               1e3 * b.wall_s, b.stats.evaluations, b.tip_error);
    if (overall >= 0 && b.ok)
      fmt::print(" ({:.0f}x the wall time of the cheapest run reaching the target)",
                 b.wall_s / runs[static_cast<std::size_t>(overall)].wall_s);
    fmt::print("\n");
  }
}

}  // namespace

void register_integrators(CLI::App& app) {
  auto o = std::make_shared<IntegratorsOptions>();
  CLI::App* sub = app.add_subcommand(
      "integrators", "Work-precision study: every integrator on the release case (N = 10, T = 3 s by default)");
  const auto number = [&](const char* name, double& out, const char* help) {
    add_number_option(*sub, name, out, help);
  };
  const auto integer = [&](const char* name, int& out, const char* help) {
    add_integer_option(*sub, name, out, help);
  };
  integer("--nodes", o->c.nodes, "Chain nodes N (default 10)");
  number("--length", o->c.length, "Link length l [m] (default 0.1)");
  number("--mass", o->c.mass, "Node mass m [kg] (default 0.1)");
  number("--stiffness", o->c.stiffness, "Joint spring k [N m/rad] (default 0)");
  number("--damping", o->c.damping, "Joint damper b [N m s/rad] (default 0)");
  number("--angle", o->c.angle, "Initial angle of the straight chain [rad] (default 0.3)");
  number("--duration", o->c.duration, "Simulated time T [s] (default 3)");
  number("--sample-rate", o->c.sample_rate, "Energy samples per second [Hz] (default 100)");
  sub->add_option("--integrators", o->labels,
                  "LIST of semi-implicit-euler, symplectic, rk4, cvode-bdf, cvode-adams (default all)")
      ->type_name("LIST");
  sub->add_option("--dts", o->dts, "Steps h [s] for every fixed-step scheme, LIST (default: per scheme, 2e-2 .. 1e-6)")
      ->type_name("LIST");
  sub->add_option("--rtols", o->rtols, "CVODE relative tolerances, LIST (default 1e-3 .. 1e-12)")->type_name("LIST");
  number("--atol-ratio", o->atol_ratio, "CVODE atol = this x rtol (default 1e-2)");
  number("--reference-dt", o->reference_dt, "The reference: RK4 at this step [s] (default 1e-5)");
  number("--reference-rtol", o->reference_rtol, "Its cross-check: CVODE Adams at this rtol (default 1e-13)");
  number("--target", o->target, "Tip accuracy [m] for the summary (default 1e-6)");
  number("--baseline-dt", o->baseline_dt, "The semi-implicit Euler step compared against (default 1e-4)");
  integer("--repeats", o->repeats, "Timed runs per configuration, best taken (default 3, fewer past 1 s)");
  sub->add_option("--out", o->out, "Write one CSV row per run to FILE")->type_name("FILE.csv");
  sub->add_flag("--json", o->json, "Print one JSON object {case, reference, runs, cheapest, baseline, best}");
  sub->callback([o] { run_integrators(*o); });
}

}  // namespace whip::cli
