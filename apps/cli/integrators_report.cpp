#include "apps/cli/integrators_report.hpp"

#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/output_flags.hpp"

namespace whip::cli {
namespace {

std::string setting(const WorkPrecisionConfig& c) {
  return c.options.kind == IntegratorKind::cvode ? fmt::format("rtol {:.0e}", c.options.rtol)
                                                 : fmt::format("h {:.0e}", c.options.dt);
}

nlohmann::json run_json(const WorkPrecisionRun& r) {
  nlohmann::json j = {{"integrator", r.config.label},
                      {"status", r.ok ? "ok" : "failed"},
                      {"steps", r.stats.steps},
                      {"evaluations", r.stats.evaluations},
                      {"newton_iterations", r.stats.newton_iterations},
                      {"factorizations", r.stats.factorizations},
                      {"wall_s", r.wall_s},
                      {"repeats", r.repeats}};
  if (r.config.options.kind == IntegratorKind::cvode) {
    j["rtol"] = r.config.options.rtol;
    j["atol"] = r.config.options.atol;
  } else {
    j["dt"] = r.config.options.dt;
  }
  if (!r.ok) {
    j["message"] = r.message;
    return j;
  }
  j["max_energy_error"] = r.max_energy_error;
  j["max_energy_error_rel"] = r.max_energy_error_rel;
  j["max_energy_error_dynamic"] = r.max_energy_error_dynamic;
  j["tip"] = {r.tip.x(), r.tip.y(), r.tip.z()};
  j["tip_error"] = r.tip_error;
  return j;
}

nlohmann::json tip(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

void print_work_precision_header(const studies::WorkPrecisionStudyOptions& o,
                                 const studies::WorkPrecisionStudyResult& r) {
  const WorkPrecisionCase& c = o.c;
  const Vec3& ref = r.reference.tip;
  fmt::print("release case: N = {}, l = {} m, m = {} kg, k = {}, b = {}, angle {} rad, T = {} s; energy sampled at "
             "{} Hz\n",
             c.nodes, c.length, c.mass, c.stiffness, c.damping, c.angle, c.duration, c.sample_rate);
  fmt::print("reference: rk4 h {:.0e}, tip ({:.12f}, {:.12f}, {:.12f}) m; cross-check cvode-adams rtol {:.0e}: "
             "|difference| {:.2e} m\n",
             o.reference_dt, ref.x(), ref.y(), ref.z(), o.reference_rtol, r.discrepancy);
  if (r.discrepancy > 0.1 * o.target)
    fmt::print("warning: the reference and its cross-check differ by more than a tenth of the target {:.0e} m\n",
               o.target);
  fmt::print("{:<20} {:>10} {:>9} {:>10} {:>8} {:>10} {:>12} {:>12} {:>11}\n", "integrator", "h / rtol", "steps",
             "evals", "newton", "wall [ms]", "max|dE| [J]", "max|dE|/|E0|", "tip err [m]");
}

void print_work_precision_row(const WorkPrecisionRun& r) {
  if (r.ok)
    fmt::print("{:<20} {:>10} {:>9} {:>10} {:>8} {:>10.3f} {:>12.3e} {:>12.3e} {:>11.3e}\n", r.config.label,
               setting(r.config), r.stats.steps, r.stats.evaluations, r.stats.newton_iterations, 1e3 * r.wall_s,
               r.max_energy_error, r.max_energy_error_rel, r.tip_error);
  else
    fmt::print("{:<20} {:>10} failed: {}\n", r.config.label, setting(r.config), r.message);
  std::fflush(stdout);
}

void print_work_precision_summary(const studies::WorkPrecisionStudyOptions& o,
                                  const studies::WorkPrecisionStudyResult& r) {
  fmt::print("\ntip error <= {:.0e} m at T = {} s, the cheapest run of each integrator (by wall time):\n", o.target,
             o.c.duration);
  for (std::size_t l = 0; l < o.labels.size(); ++l) {
    const int i = r.cheapest[l];
    if (i < 0) {
      fmt::print("  {:<20} none of its runs\n", o.labels[l]);
      continue;
    }
    const WorkPrecisionRun& run = r.runs[static_cast<std::size_t>(i)];
    fmt::print("  {:<20} {:>10}: {:.3f} ms, {} evaluations, tip error {:.2e} m{}\n", o.labels[l], setting(run.config),
               1e3 * run.wall_s, run.stats.evaluations, run.tip_error, i == r.best ? "  <- cheapest" : "");
  }
  if (r.baseline < 0) return;
  const WorkPrecisionRun& b = r.runs[static_cast<std::size_t>(r.baseline)];
  fmt::print("baseline semi-implicit-euler h {:.0e}: {:.3f} ms, {} evaluations, tip error {:.2e} m", o.baseline_dt,
             1e3 * b.wall_s, b.stats.evaluations, b.tip_error);
  if (r.best >= 0 && b.ok)
    fmt::print(" ({:.0f}x the wall time of the cheapest run reaching the target)",
               b.wall_s / r.runs[static_cast<std::size_t>(r.best)].wall_s);
  fmt::print("\n");
}

void print_work_precision_json(const studies::WorkPrecisionStudyOptions& o,
                               const studies::WorkPrecisionStudyResult& r) {
  const WorkPrecisionCase& c = o.c;
  nlohmann::json cheapest = nlohmann::json::array();
  for (std::size_t l = 0; l < o.labels.size(); ++l) {
    const int i = r.cheapest[l];
    cheapest.push_back({{"integrator", o.labels[l]},
                        {"run", i >= 0 ? run_json(r.runs[static_cast<std::size_t>(i)]) : nlohmann::json(nullptr)}});
  }
  nlohmann::json j = {
      {"case",
       {{"nodes", c.nodes}, {"length", c.length}, {"mass", c.mass}, {"stiffness", c.stiffness},
        {"damping", c.damping}, {"angle", c.angle}, {"duration", c.duration}, {"sample_rate", c.sample_rate}}},
      {"reference",
       {{"integrator", "rk4"},
        {"dt", o.reference_dt},
        {"tip", tip(r.reference.tip)},
        {"wall_s", r.reference.wall_s},
        {"cross_check",
         {{"integrator", "cvode-adams"},
          {"rtol", o.reference_rtol},
          {"atol", 1e-2 * o.reference_rtol},
          {"tip", tip(r.cross_check.tip)},
          {"distance", r.discrepancy}}}}},
      {"target", o.target},
      {"runs", nlohmann::json::array()},
      {"cheapest", cheapest}};
  for (const WorkPrecisionRun& run : r.runs) j["runs"].push_back(run_json(run));
  j["baseline"] = r.baseline >= 0 ? run_json(r.runs[static_cast<std::size_t>(r.baseline)]) : nlohmann::json(nullptr);
  j["best"] = r.best >= 0 ? nlohmann::json(r.runs[static_cast<std::size_t>(r.best)].config.label) : nlohmann::json(nullptr);
  print_json(j);
}

}  // namespace whip::cli
