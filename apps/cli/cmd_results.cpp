// `whip results`: rerun the best known movement of every task x movement family
// (data/movements/best_known.json; the study is apps/studies/results_table.hpp),
// print the results table (thesis, each family, the physical floor, the
// evaluations used) and, with --markdown FILE, write it between the
// <!-- results:begin --> / <!-- results:end --> markers of FILE (docs/results.md).
// --check fails (CheckNotMet: exit 5, "NOT met") when a rerun L* differs from
// the stored one by more than --tolerance [m]: the table is a
// regression test. It also fails when an entry tagged converged differs from
// its stored CVODE L* by more than 0.05 mm (optimize/best_known.hpp). --half-step
// also reruns each at h / 2. Each row shows the verification columns of
// scripts/verify-best-known.py: CVODE, converged, r = 0.02, MuJoCo with contacts.
#include <cmath>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/flag_names.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/studies/results_table.hpp"
#include "core/error.hpp"
#include "optimize/result_json.hpp"

namespace whip::cli {
namespace {

struct ResultsOptions {
  std::string markdown;
  bool check = false;
  bool half_step = false;
  bool json = false;
  bool quiet = false;
  double tolerance = 1e-9;
};

std::string verification(const BestKnown& k) {
  std::string s = k.converged ? "  [converged]" : "";
  for (const auto& [name, x] : {std::pair<const char*, double>{"cvode", k.L_star_cvode},
                                {"converged", k.L_star_converged},
                                {"r=0.01", k.L_star_r001},
                                {"r=0.02", k.L_star_r002},
                                {"mujoco+contacts", k.L_star_mujoco_contacts}})
    if (!std::isnan(x)) s += fmt::format("  {} {:.6f}", name, x);
  return s;
}

void print_row(const studies::ResultsRow& r) {
  const double diff = std::abs(r.rerun.L_star - r.known.L_star);
  fmt::print("{:<12} {:<11} L* = {:.9f} m (stored {:.9f}, diff {:.1e}){}  between steps {:.6f}{}{}\n",
             studies::task_label(r.known), r.known.movement, r.rerun.L_star, r.known.L_star, diff,
             r.cvode_miss ? "  CVODE MISS" : r.mismatch ? "  MISMATCH" : "", r.rerun.L_star_continuous,
             r.half_done ? fmt::format("  h/2 {:.6f}", r.half.L_star) : "", verification(r.known));
}

nlohmann::json number_or_null(double x) { return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x); }

// The rerun's evaluation (optimize/result_json.hpp) beside the stored entry's values.
nlohmann::json row_json(const studies::ResultsRow& r) {
  nlohmann::json j = to_json(r.rerun);
  j.update({{"task", r.known.task},
            {"whip", r.known.whip},
            {"target", r.known.target},
            {"movement", r.known.movement},
            {"L_star_stored", r.known.L_star},
            {"L_star_half_step", r.half_done ? nlohmann::json(r.half.L_star) : nlohmann::json(nullptr)},
            {"thesis", r.thesis},
            {"L_star_cvode", number_or_null(r.known.L_star_cvode)},
            {"L_star_converged", number_or_null(r.known.L_star_converged)},
            {"L_star_r001", number_or_null(r.known.L_star_r001)},
            {"L_star_r002", number_or_null(r.known.L_star_r002)},
            {"L_star_mujoco_contacts", number_or_null(r.known.L_star_mujoco_contacts)},
            {"converged", r.known.converged},
            {"cvode_miss", r.cvode_miss},
            {"floor", r.floor},
            {"evaluations", r.known.evaluations},
            {"method", r.known.method}});
  return j;
}

void run_results(const ResultsOptions& o) {
  const studies::ResultsTable table =
      with_flags({{"tolerance", "--tolerance"}}, [&] { return studies::reproduce_best_known(o.half_step, o.tolerance); });
  const std::string tables = studies::results_markdown(table);
  if (o.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : table.rows) j.push_back(row_json(r));
    print_json(nlohmann::json{{"results", j}, {"mismatches", table.mismatches}});
  } else {
    for (const auto& r : table.rows) print_row(r);
    fmt::print("\n{}", tables);
  }
  if (!o.markdown.empty()) studies::write_results_markdown(o.markdown, tables);
  if (o.check && table.mismatches > 0)
    throw CheckNotMet(fmt::format("{} of {} best known results do not reproduce to {} m (or, tagged converged, "
                                  "lie more than {} m from CVODE)",
                                  table.mismatches, table.rows.size(), o.tolerance, converged_tolerance));
}

}  // namespace

void register_results(CLI::App& app) {
  auto o = std::make_shared<ResultsOptions>();
  CLI::App* sub =
      app.add_subcommand("results", "Rerun the best known movement of every task x movement family: the results table");
  sub->add_option("--markdown", o->markdown, "Write the tables into FILE between its results markers (docs/results.md)")
      ->type_name("FILE");
  sub->add_flag("--check", o->check, "Exit 5 (NOT met) when a rerun L* differs from data/movements/best_known.json");
  sub->add_option("--tolerance", o->tolerance, "Tolerance of --check [m] " + default_note(o->tolerance));
  sub->add_flag("--half-step", o->half_step, "Also rerun each movement at h / 2 (the step sensitivity of L*)");
  add_json_flag(*sub, o->json, "{results: [...], mismatches}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_results(*o); });
}

}  // namespace whip::cli
