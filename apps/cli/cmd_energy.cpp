// `whip energy`: chapter 4's energy-conservation study (apps/studies/energy_study.hpp)
// for several N: a lossless planar chain on a fixed pivot released from an
// angle (method 1) or excited by the pivot motion of eq. 4.1 (method 2).
#include <cmath>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/flag_names.hpp"
#include "apps/cli/integrator_options.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/studies/energy_study.hpp"
#include "core/error.hpp"

namespace whip::cli {
namespace {

struct EnergyOptions {
  std::string method, node_counts;
  studies::EnergyStudyOptions study;
  IntegratorCliOptions integrator;
  bool json = false;
};

std::vector<int> node_counts(const std::string& list) {
  std::vector<int> counts;
  for (double v : parse_list(list, "--node-counts")) {
    if (v != std::floor(v) || v < 1 || v > max_nodes)
      throw InputError(fmt::format("--node-counts item {}: expected an integer 1 <= N <= {}", v, max_nodes));
    counts.push_back(static_cast<int>(v));
  }
  return counts;
}

void print_run(const studies::EnergyRun& s) {
  fmt::print("N = {:3d}: E0 {:.9f} J  drift_rel {:+.3e}  dynamic {:+.3e}  max_dev_rel {:.3e}  trend_rel {:+.3e} "
             "+- {:.1e}  {:.2f} s{}\n",
             s.nodes, s.E0, s.drift_rel, s.drift_rel_dynamic, s.max_dev_rel, s.trend_rel, s.trend_stderr_rel, s.wall_s,
             s.ok ? "" : "  " + s.message);
}

void print_json(const studies::EnergyStudyResult& r) {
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
  fmt::print("{}\n", j.dump());
}

void run_energy(EnergyOptions o) {
  studies::EnergyStudyOptions& s = o.study;
  s.method = with_flags({{"method", "--method"}}, [&] { return studies::parse_energy_method(o.method); });
  const bool excite = s.method == studies::EnergyMethod::excite;
  if (excite && s.angle) throw InputError("--angle with --method excite: expected it only for release");
  if (!excite && (s.amplitude || s.start || s.width))
    throw InputError("--amplitude/--start/--width with --method release: expected them only for excite");
  s.node_counts = node_counts(o.node_counts);
  s.integrator = resolve_integrator(o.integrator);
  const FlagNames flags = {{"duration", "--duration"}, {"pulse start", "--start"}, {"output directory", "--out"}};
  const studies::EnergyStudyResult r = with_flags(flags, [&] {
    return studies::run_energy_study(s, [&](const studies::EnergyRun& run) {
      if (!o.json) print_run(run);
    });
  });
  if (o.json) print_json(r);
  if (!r.all_ok()) throw NumericalError("a run diverged (see its message above)");
}

}  // namespace

void register_energy(CLI::App& app) {
  auto o = std::make_shared<EnergyOptions>();
  studies::EnergyStudyOptions& s = o->study;
  CLI::App* sub = app.add_subcommand("energy", "Chapter 4's energy-drift study of a lossless chain, for several N");
  sub->add_option("--method", o->method, "release (method 1) or excite (method 2, eq. 4.1)")->required();
  sub->add_option("--node-counts", o->node_counts, "Node counts N, LIST of integers")->type_name("LIST")->required();
  const auto number = [&](const char* name, auto& out, const char* help) { add_number_option(*sub, name, out, help); };
  number("--length", s.length, "Link length l [m] (default 0.1)");
  number("--mass", s.mass, "Node mass m [kg] (default 0.1 release, 0.02 excite)");
  number("--stiffness", s.stiffness, "Joint spring k [N m/rad] (default 0 release, 0.05 excite)");
  number("--damping", s.damping, "Joint damper b [N m s/rad] (default 0)");
  number("--angle", s.angle, "release: initial angle of the straight chain [rad] (default 0.3)");
  number("--amplitude", s.amplitude, "excite: A [m] (default 0.02)");
  number("--start", s.start, "excite: t0 [s] (default 1.5)");
  number("--width", s.width, "excite: w [s] (default 0.1)");
  number("--duration", s.duration, "Simulated time [s] (default 60 release, 300 excite)");
  add_integrator_options(*sub, o->integrator);
  sub->add_option("--out", s.series_dir, "Write each energy series as DIR/energy_<method>_N<N>.csv")->type_name("DIR");
  sub->add_flag("--json", o->json, "Print one JSON object {\"runs\": [{\"nodes\", \"E0\", \"drift_rel\", ...}]}");
  sub->callback([o] { run_energy(*o); });
}

}  // namespace whip::cli
