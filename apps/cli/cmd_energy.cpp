// `whip energy`: chapter 4's energy-conservation study (apps/studies/energy_study.hpp)
// for several N: a lossless planar chain on a fixed pivot released from an
// angle (method 1) or excited by the pivot motion of eq. 4.1 (method 2).
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/chain_options.hpp"
#include "apps/cli/commands.hpp"
#include "apps/cli/flag_names.hpp"
#include "apps/cli/integrator_options.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/progress.hpp"
#include "apps/studies/energy_study.hpp"
#include "core/error.hpp"
#include "integrators/inputs.hpp"

namespace whip::cli {
namespace {

struct EnergyOptions {
  std::string method, node_counts;
  ModelOptions model;
  studies::EnergyStudyOptions study;
  IntegratorCliOptions integrator;
  bool json = false;
  bool quiet = false;
};


void print_run(const studies::EnergyRun& s) {
  fmt::print("N = {:3d}: E0 {:.9f} J  drift_rel {:+.3e}  dynamic {:+.3e}  max_dev_rel {:.3e}  trend_rel {:+.3e} "
             "+- {:.1e}  {:.2f} s{}\n",
             s.nodes, s.E0, s.drift_rel, s.drift_rel_dynamic, s.max_dev_rel, s.trend_rel, s.trend_stderr_rel, s.wall_s,
             s.ok ? "" : "  " + s.message);
}

void print_energy_json(const studies::EnergyStudyResult& r) {
  nlohmann::json j = {{"method", studies::to_string(r.method)},
                      {"integrator", to_string(r.integrator.kind)},
                      {"dt", r.integrator.dt},
                      {"duration", r.duration}};
  j["runs"] = nlohmann::json::array();
  for (const studies::EnergyRun& s : r.runs) {
    nlohmann::json run = {{"nodes", s.nodes},       {"status", s.ok ? "ok" : "diverged"},
                          {"E0", s.E0},             {"E_end", s.E_end},
                          {"E_rest", s.E_rest},     {"drift_rel", s.drift_rel},
                          {"drift_rel_dynamic", s.drift_rel_dynamic},
                          {"max_dev_rel", s.max_dev_rel}, {"trend_rel", s.trend_rel},
                          {"trend_stderr_rel", s.trend_stderr_rel}, {"steps", s.steps},
                          {"evaluations", s.evaluations}, {"wall_s", s.wall_s}};
    if (!s.message.empty()) run["message"] = s.message;
    j["runs"].push_back(run);
  }
  print_json(j);
}

void run_energy(EnergyOptions o) {
  studies::EnergyStudyOptions& s = o.study;
  s.method = with_flags({{"method", "--method"}}, [&] { return studies::parse_energy_method(o.method); });
  const bool excite = s.method == studies::EnergyMethod::excite;
  if (excite && s.angle) throw InputError("--angle with --method excite: expected it only for release");
  if (!excite && (s.amplitude || s.start || s.width))
    throw InputError("--amplitude/--start/--width with --method release: expected them only for excite");
  const ChainValues chain = chain_values(o.model, "energy");
  s.length = chain.length;
  s.mass = chain.mass;
  s.stiffness = chain.stiffness;
  s.damping = chain.damping;
  if (!o.node_counts.empty())
    s.node_counts = parse_node_counts(o.node_counts, "--node-counts", max_nodes);
  else if (chain.nodes)
    s.node_counts = {*chain.nodes};
  else
    throw InputError("--node-counts LIST is required (or --nodes N, --whip NAME or --model FILE for one N)");
  if (!o.node_counts.empty() && o.model.nodes)
    throw InputError("--nodes with --node-counts: expected one of them (--node-counts gives every N)");
  s.integrator = resolve_integrator(o.integrator);
  if ((s.resume || s.force) && s.series_dir.empty())
    throw InputError(fmt::format("{} without --out: expected --out DIR, the folder of the study", s.resume ? "--resume" : "--force"));
  if (!s.resume && !s.force && !s.series_dir.empty() &&
      std::filesystem::exists(std::filesystem::path(s.series_dir) / "energy_settings.txt"))
    throw InputError(fmt::format("--out {}: the folder already holds an energy study: expected --resume to continue "
                                 "it, --force to replace it, or another folder", s.series_dir));
  const FlagNames flags = {{"duration", "--duration"}, {"pulse start", "--start"}, {"output directory", "--out"}};
  ProgressLine progress("energy: run", static_cast<long>(s.node_counts.size()), !o.quiet);
  progress.update(0);
  long done = 0;
  const studies::EnergyStudyResult r = with_flags(flags, [&] {
    return studies::run_energy_study(s, [&](const studies::EnergyRun& run) {
      progress.clear();
      if (!o.json) print_run(run);
      progress.update(++done, fmt::format("N = {} done", run.nodes));
    });
  });
  progress.finish();
  if (o.json) print_energy_json(r);
  if (!r.all_ok()) throw NumericalError("a run diverged (see its message above)");
}

}  // namespace

void register_energy(CLI::App& app) {
  auto o = std::make_shared<EnergyOptions>();
  studies::EnergyStudyOptions& s = o->study;
  CLI::App* sub = app.add_subcommand("energy", "Chapter 4's energy-drift study of a lossless chain, for several N");
  sub->add_option("--method", o->method, "release (method 1) or excite (method 2, eq. 4.1)")->required();
  sub->add_option("--node-counts", o->node_counts, "Node counts N, one run each: LIST of N or A:B (e.g. 1,5,10 or 1:20)")
      ->type_name("LIST");
  const auto number = [&](const char* name, auto& out, const std::string& help) {
    add_number_option(*sub, name, out, help);
  };
  add_model_options(*sub, o->model);
  number("--angle", s.angle, "release: initial angle of the straight chain [rad] " + default_note(s.default_angle));
  number("--amplitude", s.amplitude, "excite: A [m] " + default_note(ExcitationDefaults::amplitude));
  number("--start", s.start, "excite: t0 [s] " + default_note(ExcitationDefaults::start));
  number("--width", s.width, "excite: w [s] " + default_note(ExcitationDefaults::width));
  number("--duration", s.duration, fmt::format("Simulated time [s] (default {} release, {} excite)", s.default_release_duration, s.default_excite_duration));
  add_integrator_options(*sub, o->integrator);
  sub->add_option("--out", s.series_dir, "Write each energy series as DIR/energy_<method>_N<N>.csv, and its summary as "
                  "DIR/energy_<method>_N<N>.json")->type_name("DIR");
  sub->add_flag("--resume", s.resume, "Continue the --out DIR of a killed study: the N with a summary are replayed, "
                "the others run; its settings (DIR/energy_settings.txt) must be this study's");
  sub->add_flag("--force", s.force, "Replace the energy files already in --out DIR instead of refusing");
  add_json_flag(*sub, o->json, "{method, integrator, runs: [{nodes, E0, drift_rel, ...}]}");
  add_quiet_flag(*sub, o->quiet);
  sub->footer("The chain: a uniform planar whip on a fixed pivot; --whip/--model take node 1's l, m, k, b of a uniform "
              "whip. Defaults: l 0.1 m, m 0.1 kg (excite 0.02), k 0 (excite 0.05), b 0.");
  sub->callback([o] { run_energy(*o); });
}

}  // namespace whip::cli
