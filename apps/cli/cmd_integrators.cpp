// `whip integrators`: the work-precision study (apps/studies/work_precision_study.hpp):
// chapter 4's release case (N = 10 to T = 3 s by default) integrated by every
// scheme at several step sizes (CVODE: tolerances), against a converged
// reference; a table, --json and a CSV (--out) that
// apps/plots/plot_work_precision.py draws.
#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/cli/chain_options.hpp"
#include "apps/cli/commands.hpp"
#include "apps/cli/flag_names.hpp"
#include "apps/cli/integrators_report.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/progress.hpp"
#include "core/error.hpp"

namespace whip::cli {
namespace {

struct IntegratorsOptions {
  studies::WorkPrecisionStudyOptions study;
  std::string labels = "semi-implicit-euler,symplectic,rk4,cvode-bdf,cvode-adams";
  std::string dts, rtols;
  std::string out;
  ModelOptions model;
  bool json = false;
  bool quiet = false;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

const FlagNames& flags() {
  static const FlagNames f = {{"nodes", "--nodes"},          {"angle", "--angle"},
                              {"duration", "--duration"},    {"sample rate", "--sample-rate"},
                              {"repeats", "--repeats"},      {"atol ratio", "--atol-ratio"},
                              {"target", "--tip-accuracy"}, {"baseline step", "--baseline-dt"}, {"reference rtol", "--reference-rtol"},        {"the integrator list", "--integrators"},
                              {"integrator", "--integrators item"}, {"reference step", "--reference-dt"},
                              {"step", "--dts item"},        {"output file", "--out"}};
  return f;
}

// The runs the study makes: the reference pair, then every configuration.
long run_count(const studies::WorkPrecisionStudyOptions& s) {
  long n = 2;
  for (const std::string& l : s.labels)
    n += static_cast<long>(l.rfind("cvode", 0) == 0 ? s.rtols.size()
                                                     : (s.dts.empty() ? studies::default_work_precision_steps(l) : s.dts).size());
  return n;
}

void run_integrators(IntegratorsOptions o) {
  studies::WorkPrecisionStudyOptions& s = o.study;
  const ChainValues chain = chain_values(o.model, "integrators");
  if (chain.nodes) s.c.nodes = *chain.nodes;
  if (chain.length) s.c.length = *chain.length;
  if (chain.mass) s.c.mass = *chain.mass;
  if (chain.stiffness) s.c.stiffness = *chain.stiffness;
  if (chain.damping) s.c.damping = *chain.damping;
  if (s.c.nodes > max_nodes) throw InputError(fmt::format("--nodes {}: expected at most {}", s.c.nodes, max_nodes));
  s.labels = split(o.labels);
  if (!o.dts.empty()) s.dts = parse_distinct_list(o.dts, "--dts");
  if (!o.rtols.empty()) s.rtols = parse_distinct_list(o.rtols, "--rtols");
  const auto cvode = [](const std::string& l) { return l.rfind("cvode", 0) == 0; };
  const long cvodes = std::count_if(s.labels.begin(), s.labels.end(), cvode);
  if ((!o.rtols.empty() && cvodes == 0) || (!o.dts.empty() && cvodes == static_cast<long>(s.labels.size())))
    throw InputError(fmt::format("{} with --integrators {}: expected {} in the list (it would have no effect)",
                                 cvodes == 0 ? "--rtols" : "--dts", o.labels.empty() ? "(all)" : o.labels,
                                 cvodes == 0 ? "a CVODE scheme" : "a fixed-step scheme"));
  ProgressLine progress("integrators: run", run_count(s), !o.quiet);
  progress.update(0);
  long done = 0;
  const studies::WorkPrecisionStudyResult r = with_flags(flags(), [&] {
    return studies::run_work_precision_study(
        s,
        [&](const WorkPrecisionRun& run) {
          progress.clear();
          if (!o.json) print_work_precision_row(run);
          progress.update(++done, run.config.label);
        },
        [&](const studies::WorkPrecisionStudyResult& ref) {
          progress.clear();
          if (!o.json) print_work_precision_header(s, ref);
          progress.update(done += 2, "reference");
        });
  });
  progress.finish();
  if (!o.out.empty()) with_flags(flags(), [&] { studies::write_work_precision_csv(o.out, r.runs); });
  if (o.json)
    print_work_precision_json(s, r);
  else
    print_work_precision_summary(s, r);
}

}  // namespace

void register_integrators(CLI::App& app) {
  auto o = std::make_shared<IntegratorsOptions>();
  studies::WorkPrecisionStudyOptions& s = o->study;
  CLI::App* sub = app.add_subcommand(
      "integrators", "Work-precision study: every integrator on the release case (N = 10, T = 3 s by default)");
  const auto number = [&](const char* name, double& out, const std::string& help) {
    add_number_option(*sub, name, out, help);
  };
  const auto integer = [&](const char* name, int& out, const std::string& help) {
    add_integer_option(*sub, name, out, help);
  };
  add_model_options(*sub, o->model);
  number("--angle", s.c.angle, "Initial angle of the straight chain [rad] " + default_note(s.c.angle));
  number("--duration", s.c.duration, "Simulated time T [s] " + default_note(s.c.duration));
  number("--sample-rate", s.c.sample_rate, "Energy samples per second [Hz] " + default_note(s.c.sample_rate));
  sub->add_option("--integrators", o->labels,
                  "LIST of semi-implicit-euler, symplectic, rk4, cvode-bdf, cvode-adams (default all)")
      ->type_name("LIST");
  sub->add_option("--dts", o->dts, "Steps h [s] for every fixed-step scheme, LIST (default: per scheme, 2e-2 .. 1e-6)")
      ->type_name("LIST");
  sub->add_option("--rtols", o->rtols, fmt::format("CVODE relative tolerances, LIST (default {:g} .. {:g})", s.rtols.front(), s.rtols.back()))->type_name("LIST");
  number("--atol-ratio", s.atol_ratio, "CVODE atol = this x rtol " + default_note(s.atol_ratio));
  number("--reference-dt", s.reference_dt, "The reference: RK4 at this step [s] " + default_note(s.reference_dt));
  number("--reference-rtol", s.reference_rtol, "Its cross-check: CVODE Adams at this rtol " + default_note(s.reference_rtol));
  number("--tip-accuracy", s.target, "Tip accuracy [m] the summary asks of each scheme " + default_note(s.target));
  number("--baseline-dt", s.baseline_dt, "The semi-implicit Euler step compared against " + default_note(s.baseline_dt));
  integer("--repeats", s.repeats, "Timed runs per configuration, best taken " + default_note(s.repeats) + ", fewer past 1 s");
  sub->add_option("--out", o->out, "Write one CSV row per run to FILE")->type_name("FILE.csv");
  add_json_flag(*sub, o->json, "{case, reference, runs, cheapest, baseline, best}");
  add_quiet_flag(*sub, o->quiet);
  sub->footer("The chain: a uniform planar whip on a fixed pivot; --whip/--model take node 1's l, m, k, b of a uniform "
              "whip. Defaults: N 10, l 0.1 m, m 0.1 kg, k 0, b 0.");
  sub->callback([o] { run_integrators(*o); });
}

}  // namespace whip::cli
